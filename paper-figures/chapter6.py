"""Thesis chapter 6 (a circulating tumour cell, CTC, adhering in a curved microvessel):
figures, comparison table and report from the run folders of reproductions/chapter6/cases.txt.

usage: /usr/bin/python3 paper-figures/chapter6.py OUT REPORT
  OUT     a results folder, e.g. results/chapter6/quick, holding one folder per run named
          <case>_s<seed> (reproductions/sweep.sh with reproductions/chapter6/sweep.conf), each
          written by solver/ctc/transit.cpp: series.csv, bond_events.csv, bond_histogram.csv,
          summary.csv, scene.ini, membrane.pvd
  REPORT  the markdown report to (over)write, e.g. reproductions/chapter6/REPORT.md
Writes OUT/figures/*.{png,pdf}, OUT/comparison.csv and REPORT. Any subset of the runs may be
there (the sweep is resumable): missing cases become 'n/a (not run)' rows and empty panels.
"""
import csv
import math
import os
import re
import sys
import traceback
import warnings
from dataclasses import dataclass

import numpy as np

from figure_io import read_scene, save
import matplotlib.pyplot as plt  # noqa: E402  (figure_io selected the Agg backend)
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASES_FILE = os.path.join(ROOT, "reproductions", "chapter6", "cases.txt")
SWEEP_CONF = os.path.join(ROOT, "reproductions", "chapter6", "sweep.conf")
PARAMETERS_HPP = os.path.join(ROOT, "solver", "ctc", "parameters.hpp")
VESSEL_HPP = os.path.join(ROOT, "solver", "geometry", "vessel.hpp")

DEFAULT_CASES = ["curved_f30", "straight_f30", "curved_f15", "curved_f45", "curved_f15_kb500"]
LABELS = {"curved_f30": "curved, f = 30", "straight_f30": "straight, f = 30", "curved_f15": "curved, f = 15",
          "curved_f45": "curved, f = 45", "curved_f15_kb500": "curved, f = 15, K_b = 500"}
COLOURS = {"curved_f30": "tab:red", "straight_f30": "tab:blue", "curved_f15": "tab:green",
           "curved_f45": "tab:purple", "curved_f15_kb500": "tab:orange"}
SITE_GAP = 9.0  # as solver/ctc/transit.cpp: formations further apart along the centreline (one d_c) are separate sites
HOTSPOT_BIN = 5.0  # bin width of the formation histogram along the centreline
SPEED_BIN = 2.0    # y-bins of the speed profiles compared in 6.4 (averages out the DPD noise of the centre velocity)

# Chapter 6's numbers (one realisation per case in the thesis).
THESIS_MEAN_BONDS = {"curved_f15": 0.0658, "curved_f30": 0.159, "curved_f45": 0.191, "curved_f15_kb500": 0.134}
THESIS_MAX_BONDS = {"curved_f15": 3, "curved_f30": 7}
THESIS_SITES = {"curved_f15": 2, "curved_f30": 3, "curved_f45": 4, "curved_f15_kb500": 4}
# "left half of the second bend" = its upstream half (the flow runs left to right in Fig. 6.1).
THESIS_HOTSPOT = {"curved_f15": ("bend 1",), "curved_f30": ("bend 2, upstream half",),
                  "curved_f45": ("bend 2, upstream half", "bend 2, downstream half", "bend 3"),
                  "curved_f15_kb500": ("bend 2, upstream half",)}
WHERE = {"curved_f15": "6.3, 6.4", "curved_f30": "6.2, 6.3", "curved_f45": "6.3", "curved_f15_kb500": "6.4"}

AGREES, DIFFERS, NOT_RUN = "agrees", "differs", "n/a (not run)"
MEAN_BOND_FACTOR = 2.0   # tolerance rules: see RULES (written into the report)
SITES_TOLERANCE = 1
TRANSIT_RATIO_RANGE = (0.4, 0.6)
SPEED_OVERLAP = 0.10
RULES = f"""* mean and maximum bond number, and the K_b bond ratio: agrees if the thesis value lies in the
  seed mean +- ci95, or within a factor of {MEAN_BOND_FACTOR:g} of the seed mean (the thesis has ONE
  realisation of a rare random process);
* number of formation sites: the thesis value in the CI or within +-{SITES_TOLERANCE} site;
* hotspot: the same centreline segment (inlet straight, bend 1, bend 2 upstream/downstream half,
  bend 3, outlet straight; boundaries from each run's scene.ini) as the thesis names; the reproduced
  hotspot is the largest cluster of the seed-pooled formation events (clusters as solver/ctc/transit.cpp:
  events closer than {SITE_GAP:g} along the centreline join);
* "no bonds formed" (straight vessel), leaks and unfinished transits: exact (0 in every seed);
* max area expansion: below 6 % in every seed;
* transit time ratio straight/curved ("nearly gets halved"): in [{TRANSIT_RATIO_RANGE[0]}, {TRANSIT_RATIO_RANGE[1]}],
  finished transits only;
* speed curves of K_b = 500 and 841.12 "nearly overlapped": the largest difference of the seed-mean speeds
  in {SPEED_BIN:g}-wide y-bins, divided by the mean speed of the K_b = 841.12 case, below {SPEED_OVERLAP:.0%};
* trends (increasing with f, curved offset > straight offset): the seed means are ordered as the thesis says."""


# ----------------------------------------------------------------------------------------------
# Reading the run folders


def read_table(path):
    """A CSV with a header line as {column: np.array}, or None when the file is missing or empty.
    Rows that do not parse (a line being written while a run goes) are skipped."""
    if not os.path.isfile(path):
        return None
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            return None
        rows = []
        for row in reader:
            try:
                if len(row) == len(header):
                    rows.append([float(v) for v in row])
            except ValueError:
                continue
    data = np.array(rows, float).reshape(-1, len(header))
    return {name: data[:, k] for k, name in enumerate(header)}


class Run:
    """One run folder <case>_s<seed>."""

    def __init__(self, folder, case, seed):
        self.folder, self.case, self.seed = folder, case, seed
        self.name = os.path.basename(folder)
        self.series = self._table("series.csv")
        self.events = self._table("bond_events.csv")
        self.histogram = self._table("bond_histogram.csv")
        summary = self._table("summary.csv")
        self.summary = {k: float(v[0]) for k, v in summary.items()} if summary else None
        self.scene = read_scene(os.path.join(folder, "scene.ini"))

    def _table(self, name):
        table = read_table(os.path.join(self.folder, name))
        return table if table and len(next(iter(table.values()))) else None

    @property
    def ended(self):
        return self.summary is not None

    @property
    def finished(self):
        return self.ended and self.summary.get("finished", 0.0) == 1.0

    def value(self, key):
        return self.summary.get(key, math.nan) if self.ended else math.nan

    def param(self, key, default):
        try:
            return float(self.scene.get(key, default))
        except ValueError:
            return default

    def formation_arclengths(self):
        if self.events is None:
            return np.zeros(0)
        return self.events["ligand_arclength"][self.events["formed"] == 1]

    def formation_points(self):
        if self.events is None:
            return np.zeros(0), np.zeros(0)
        formed = self.events["formed"] == 1
        return self.events["ligand_y"][formed], self.events["ligand_z"][formed]


def case_names():
    """Case names in the order of cases.txt (the built-in list where it cannot be read)."""
    if not os.path.isfile(CASES_FILE):
        return list(DEFAULT_CASES)
    with open(CASES_FILE) as f:
        names = [line.split("|", 1)[0].strip() for line in f if line.strip() and not line.startswith("#")]
    return names or list(DEFAULT_CASES)


def profile_seeds(profile):
    """The seeds sweep.conf runs for a profile ([] where it cannot be read)."""
    if not os.path.isfile(SWEEP_CONF):
        return []
    text = open(SWEEP_CONF).read()
    block = text.split("profile_seeds()", 1)[-1]
    match = re.search(rf"^\s*{re.escape(profile)}\)\s*echo\s+([0-9 ]+);;", block, re.M)
    return [int(s) for s in match.group(1).split()] if match else []


def find_runs(out, cases):
    """{case: [Run sorted by seed]} for the folders <case>_s<seed> of OUT."""
    groups = {c: [] for c in cases}
    if not os.path.isdir(out):
        return groups
    for entry in sorted(os.listdir(out)):
        match = re.fullmatch(r"(.+)_s(\d+)", entry)
        folder = os.path.join(out, entry)
        if match and match.group(1) in groups and os.path.isdir(folder):
            groups[match.group(1)].append(Run(folder, match.group(1), int(match.group(2))))
    for runs in groups.values():
        runs.sort(key=lambda r: r.seed)
    return groups


def failed_runs(out):
    folder = os.path.join(out, "failed")
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else []


# ----------------------------------------------------------------------------------------------
# The vessel (solver/geometry/vessel.hpp), from a run's scene.ini


def vessel_layout(run):
    kind = run.scene.get("vessel.kind") or ("straight" if run.case.startswith("straight") else "curved")
    return {"kind": kind, "D": run.param("vessel.diameter", 14.0),
            "R1": run.param("vessel.outer_bend_radius", 28.0), "R2": run.param("vessel.middle_bend_radius", 42.0),
            "theta": math.radians(run.param("vessel.bend_angle", 90.0)),  # scene.ini has degrees
            "Ls": run.param("vessel.straight_length", 30.0)}


def centreline_length(layout):
    """L_c = 2 L_s + 2 theta (R1 + R2): the same for the curved vessel and its straight control."""
    return 2.0 * layout["Ls"] + 2.0 * layout["theta"] * (layout["R1"] + layout["R2"])


def period(layout):
    if layout["kind"] == "straight":
        return centreline_length(layout)
    return 2.0 * layout["Ls"] + 2.0 * (layout["R1"] + layout["R2"]) * math.sin(layout["theta"])


def segments(layout):
    """[(name, s_start, s_end)] along the centreline arclength of one period."""
    if layout["kind"] == "straight":
        return [("straight vessel", 0.0, centreline_length(layout))]
    bend1 = layout["R1"] * layout["theta"]
    half2 = layout["R2"] * layout["theta"]  # half of the second bend (2 theta R2 long)
    edges = np.cumsum([0.0, layout["Ls"], bend1, half2, half2, bend1, layout["Ls"]])
    names = ["inlet straight", "bend 1", "bend 2, upstream half", "bend 2, downstream half", "bend 3",
             "outlet straight"]
    return list(zip(names, edges[:-1], edges[1:]))


def segment_of(s, layout):
    if not np.isfinite(s):
        return "none"
    s = s % centreline_length(layout)
    for name, start, end in segments(layout):
        if start <= s < end:
            return name
    return segments(layout)[-1][0]


def centreline_yz(layout, samples_per_piece=200):
    """Centreline y, z and in-plane unit normal (ny, nz) over one period, thesis frame (the inlet
    axis at z = D/2 above O). Pieces (length, curvature): straight, R1 up, R2 down, R1 up, straight."""
    z0 = 0.5 * layout["D"]
    if layout["kind"] == "straight":
        y = np.linspace(0.0, centreline_length(layout), samples_per_piece)
        return y, np.full_like(y, z0), np.zeros_like(y), np.ones_like(y)
    th, r1, r2, ls = layout["theta"], layout["R1"], layout["R2"], layout["Ls"]
    pieces = [(ls, 0.0), (r1 * th, 1.0 / r1), (2.0 * r2 * th, -1.0 / r2), (r1 * th, 1.0 / r1), (ls, 0.0)]
    y0, zc, phi0 = 0.0, z0, 0.0
    ys, zs, phis = [], [], []
    for length, kappa in pieces:
        u = np.linspace(0.0, length, samples_per_piece)
        phi = phi0 + kappa * u
        if kappa == 0.0:
            y, z = y0 + u * math.cos(phi0), zc + u * math.sin(phi0)
        else:
            y = y0 + (np.sin(phi) - math.sin(phi0)) / kappa
            z = zc - (np.cos(phi) - math.cos(phi0)) / kappa
        ys.append(y), zs.append(z), phis.append(phi)
        y0, zc, phi0 = y[-1], z[-1], phi[-1]
    y, z, phi = np.concatenate(ys), np.concatenate(zs), np.concatenate(phis)
    return y, z, -np.sin(phi), np.cos(phi)


def draw_vessel(ax, layout, y_range=None):
    """The tube walls and centreline in the y-z plane, repeated over the periods that y_range spans."""
    y, z, ny, nz = centreline_yz(layout)
    p, r = period(layout), 0.5 * layout["D"]
    lo, hi = y_range if y_range else (0.0, p)
    first = int(math.floor(lo / p))
    for k in range(first, max(first + 1, int(math.ceil(hi / p)))):
        for sign in (1.0, -1.0):
            ax.plot(y + k * p + sign * r * ny, z + sign * r * nz, color="0.3", lw=0.8)
        ax.plot(y + k * p, z, color="0.6", lw=0.5, ls="--")


# ----------------------------------------------------------------------------------------------
# Measures


def mean_ci(values):
    """(mean, 1.96 std / sqrt(n) or nan for one value, n) over the finite values."""
    v = np.array([x for x in values if np.isfinite(x)], float)
    if v.size == 0:
        return math.nan, math.nan, 0
    ci = 1.96 * v.std(ddof=1) / math.sqrt(v.size) if v.size > 1 else math.nan
    return float(v.mean()), ci, int(v.size)


def ratio_ci(a, ca, b, cb):
    """a / b with its CI from first-order error propagation (nan where a CI is missing)."""
    if not (np.isfinite(a) and np.isfinite(b)) or b == 0:
        return math.nan, math.nan
    r = a / b
    if not (np.isfinite(ca) and np.isfinite(cb)) or a == 0:
        return r, math.nan
    return r, abs(r) * math.hypot(ca / a, cb / b)


def ended(runs):
    return [r for r in runs if r.ended]


def with_series(runs):
    return [r for r in runs if r.series is not None]


def bond_probability(run):
    """{bond number: fraction of steps} from bond_histogram.csv (series.csv samples if it is missing)."""
    if run.histogram is not None:
        return dict(zip(run.histogram["bonds"].astype(int), run.histogram["fraction"]))
    if run.series is not None:
        numbers, counts = np.unique(run.series["bonds"].astype(int), return_counts=True)
        return dict(zip(numbers, counts / counts.sum()))
    return {}


def formation_clusters(arclengths, length):
    """(number of sites, hotspot arclength) of formation events as solver/ctc/transit.cpp clusters
    them: sorted, a gap > SITE_GAP starts a new site, periodic over the centreline length."""
    s = np.sort(np.asarray(arclengths, float))
    if s.size == 0:
        return 0, math.nan
    sites = [[s[0]]]
    for a, b in zip(s[:-1], s[1:]):
        if b - a > SITE_GAP:
            sites.append([])
        sites[-1].append(b)
    if len(sites) > 1 and s[0] + length - s[-1] <= SITE_GAP:  # the seam joins the first and last site
        sites[-1].extend(v + length for v in sites[0])
        sites.pop(0)
    hot = max(sites, key=len)
    return len(sites), float(np.mean(hot)) % length


def binned_speed(run, edges):
    """Mean speed of one run in the y-bins `edges` (nan for an empty bin)."""
    k = np.digitize(run.series["y"], edges) - 1
    inside = (k >= 0) & (k < len(edges) - 1)
    sums = np.bincount(k[inside], run.series["speed"][inside], minlength=len(edges) - 1)
    counts = np.bincount(k[inside], minlength=len(edges) - 1)
    return np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)


def speed_profile(runs, edges):
    """Seed-mean speed in the y-bins `edges` (nan where no run has a sample)."""
    profiles = [binned_speed(r, edges) for r in with_series(runs)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a bin that no seed reached
        return np.nanmean(np.array(profiles), axis=0)


def max_speed_difference(runs_a, runs_b):
    """max over y-bins |v_a - v_b| / mean v_b of the seed-mean speed profiles (nan without data)."""
    runs_a, runs_b = with_series(runs_a), with_series(runs_b)
    if not runs_a or not runs_b:
        return math.nan
    top = min(max(r.series["y"].max() for r in runs) for runs in (runs_a, runs_b))
    edges = np.arange(0.0, top + SPEED_BIN, SPEED_BIN)
    if edges.size < 2:
        return math.nan
    a, b = speed_profile(runs_a, edges), speed_profile(runs_b, edges)
    both = np.isfinite(a) & np.isfinite(b)
    if not both.any() or np.mean(b[both]) <= 0:
        return math.nan
    return float(np.max(np.abs(a[both] - b[both])) / np.mean(b[both]))


# ----------------------------------------------------------------------------------------------
# The comparison table


@dataclass
class Row:
    quantity: str
    case: str
    where: str  # thesis section (report only)
    thesis: str
    reproduced: str = ""
    ci95: str = ""
    seeds: str = "0"
    agreement: str = NOT_RUN
    kind: str = ""  # groups the 'what differs and why' reasons


def fmt(v):
    return "" if v is None or not np.isfinite(v) else f"{v:.4g}"


def verdict(ok):
    return AGREES if ok else DIFFERS


def close_to(thesis, mean, ci, factor=None, absolute=None):
    in_ci = np.isfinite(ci) and abs(mean - thesis) <= ci
    in_factor = factor is not None and mean > 0 and thesis > 0 and 1.0 / factor <= mean / thesis <= factor
    in_absolute = absolute is not None and abs(mean - thesis) <= absolute
    return in_ci or in_factor or in_absolute


def numeric_row(quantity, case, where, thesis, values, kind, **tolerance):
    mean, ci, n = mean_ci(values)
    row = Row(quantity, case, where, fmt(thesis), fmt(mean), fmt(ci), str(n), NOT_RUN, kind)
    if n:
        row.agreement = verdict(close_to(thesis, mean, ci, **tolerance))
    return row


def bond_rows(groups):
    rows = []
    for case, thesis in THESIS_MEAN_BONDS.items():
        values = [r.value("mean_bonds") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("mean bond number", case, WHERE[case], thesis, values, "bonds",
                                factor=MEAN_BOND_FACTOR))
    for case, thesis in THESIS_MAX_BONDS.items():
        values = [r.value("max_bonds") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("max bond number", case, WHERE[case], thesis, values, "bonds", factor=MEAN_BOND_FACTOR))
    runs = ended(groups.get("straight_f30", []))
    formed = [r.value("bonds_formed") for r in runs]
    row = Row("bonds formed (straight vessel)", "straight_f30", "6.2", "0", kind="straight")
    if runs:
        mean, ci, n = mean_ci(formed)
        row.reproduced, row.ci95, row.seeds, row.agreement = fmt(mean), fmt(ci), str(n), verdict(max(formed) == 0)
    rows.append(row)
    runs = ended(groups.get("curved_f30", []))
    p_bonded = [1.0 - bond_probability(r).get(0, 1.0) for r in runs]
    row = Row("fraction of time with >= 1 bond", "curved_f30", "6.2", "< 0.1", kind="bonds")
    if runs:
        mean, ci, n = mean_ci(p_bonded)
        row.reproduced, row.ci95, row.seeds, row.agreement = fmt(mean), fmt(ci), str(n), verdict(mean < 0.1)
    rows.append(row)
    return rows


def site_rows(groups):
    rows = []
    for case, thesis in THESIS_SITES.items():
        values = [r.value("formation_sites") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("number of formation sites", case, WHERE[case], thesis, values, "sites",
                                absolute=SITES_TOLERANCE))
    for case, accepted in THESIS_HOTSPOT.items():
        runs = ended(groups.get(case, []))
        row = Row("hotspot (segment of the most formations)", case, WHERE[case], " / ".join(accepted), kind="hotspot")
        if runs:
            layout = vessel_layout(runs[0])
            pooled = np.concatenate([r.formation_arclengths() for r in runs])
            _, hotspot = formation_clusters(pooled, centreline_length(layout))
            row.reproduced = segment_of(hotspot, layout) + (f" (s = {hotspot:.1f})" if np.isfinite(hotspot) else "")
            row.seeds = str(len(runs))
            row.agreement = verdict(segment_of(hotspot, layout) in accepted)
        rows.append(row)
    return rows


def membrane_rows(groups):
    rows = []
    for case in ("curved_f30", "straight_f30"):
        runs = ended(groups.get(case, []))
        values = [100.0 * r.value("max_area_expansion") for r in runs]
        row = Row("max area expansion (%)", case, "6.2", "< 6", kind="area")
        if runs:
            mean, ci, n = mean_ci(values)
            row.reproduced, row.ci95, row.seeds, row.agreement = fmt(mean), fmt(ci), str(n), verdict(max(values) < 6.0)
        rows.append(row)
    return rows


def transit_rows(groups):
    curved = [r.value("transit_time") for r in groups.get("curved_f30", []) if r.finished]
    straight = [r.value("transit_time") for r in groups.get("straight_f30", []) if r.finished]
    row = Row("transit time ratio straight / curved", "straight_f30 / curved_f30", "6.2", "~0.5 (nearly halved)",
              kind="transit")
    if ended(groups.get("curved_f30", [])) and ended(groups.get("straight_f30", [])):
        row.agreement = "n/a (no finished transit)"
    if curved and straight:
        (mc, cc, nc), (ms, cs, ns) = mean_ci(curved), mean_ci(straight)
        ratio, ci = ratio_ci(ms, cs, mc, cc)
        row.reproduced, row.ci95, row.seeds = fmt(ratio), fmt(ci), f"{ns} + {nc}"
        row.agreement = verdict(TRANSIT_RATIO_RANGE[0] <= ratio <= TRANSIT_RATIO_RANGE[1])
    return [row]


def bending_rows(groups):
    soft, stiff = ended(groups.get("curved_f15_kb500", [])), ended(groups.get("curved_f15", []))
    ratio_row = Row("mean bonds ratio K_b=500 / K_b=841.12", "curved_f15_kb500 / curved_f15", "6.4", "2.04 (+104 %)",
                    kind="bonds")
    speed_row = Row("max relative speed difference vs y, K_b=500 vs 841.12", "curved_f15_kb500 / curved_f15", "6.4",
                    "~0 (nearly overlapped)", kind="speed")
    if soft and stiff:
        (ms, cs, ns), (mk, ck, nk) = (mean_ci([r.value("mean_bonds") for r in runs]) for runs in (soft, stiff))
        ratio, ci = ratio_ci(ms, cs, mk, ck)
        seeds = f"{ns} + {nk}"
        ratio_row.reproduced, ratio_row.ci95, ratio_row.seeds = fmt(ratio) or ("inf" if ms > 0 else ""), fmt(ci), seeds
        ratio_row.agreement = verdict(np.isfinite(ratio) and close_to(2.04, ratio, ci, factor=MEAN_BOND_FACTOR))
        difference = max_speed_difference(soft, stiff)
        speed_row.reproduced, speed_row.seeds = fmt(difference), seeds
        speed_row.agreement = verdict(np.isfinite(difference) and difference < SPEED_OVERLAP)
    return [ratio_row, speed_row]


def ordered_row(quantity, where, cases, key, groups, kind):
    """The thesis says `key` increases along `cases` (seed means)."""
    means = [mean_ci([r.value(key) for r in ended(groups.get(c, []))])[0] for c in cases]
    row = Row(quantity, " < ".join(cases), where, "increasing", kind=kind)
    if all(np.isfinite(means)):
        row.reproduced = " < ".join(fmt(m) for m in means) if np.all(np.diff(means) > 0) else \
            "not increasing: " + ", ".join(fmt(m) for m in means)
        row.seeds = " + ".join(str(len(ended(groups.get(c, [])))) for c in cases)
        row.agreement = verdict(bool(np.all(np.diff(means) > 0)))
    return row


def trend_rows(groups):
    forces = ["curved_f15", "curved_f30", "curved_f45"]
    return [ordered_row("mean bond number with f", "6.3", forces, "mean_bonds", groups, "bonds"),
            ordered_row("mean speed with f (Fig. 6.6e)", "6.3", forces, "mean_speed", groups, "speed"),
            ordered_row("max axis offset, straight < curved", "6.2", ["straight_f30", "curved_f30"], "max_axis_offset",
                        groups, "offset")]


def health_rows(groups):
    rows = []
    for case, runs in groups.items():
        done = ended(runs)
        leaks = Row("max membrane leaks", case, "model check", "0", kind="leaks")
        unfinished = Row("unfinished transits (run.max_time reached)", case, "run check", "0", kind="unfinished")
        if done:
            worst = max(r.value("max_leaks") for r in done)
            leaks.reproduced, leaks.seeds = fmt(worst), str(len(done))
            leaks.agreement = verdict(worst == 0) if np.isfinite(worst) else "n/a (not in summary.csv)"
            count = sum(not r.finished for r in done)
            unfinished.reproduced, unfinished.seeds = str(count), str(len(done))
            unfinished.agreement = verdict(count == 0)
        rows += [leaks, unfinished]
    return rows


def comparison_rows(groups):
    return (bond_rows(groups) + site_rows(groups) + membrane_rows(groups) + transit_rows(groups)
            + bending_rows(groups) + trend_rows(groups) + health_rows(groups))


def write_comparison(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["quantity", "case", "thesis", "reproduced", "ci95", "seeds", "agreement"])
        for r in rows:
            writer.writerow([r.quantity, r.case, r.thesis, r.reproduced, r.ci95, r.seeds, r.agreement])
    print("wrote", path)


# ----------------------------------------------------------------------------------------------
# Figures (one function per thesis figure; each returns [(file name, caption)] of what it drew)


def label(case):
    return LABELS.get(case, case)


def colour(case):
    return COLOURS.get(case, "k")


def shade(case, k):
    """The case colour, lighter for each further seed."""
    c = np.array(to_rgb(colour(case)))
    return tuple(c + (1.0 - c) * min(0.6, 0.22 * k))


def equal_or_tube(ax, layout):
    """Equal axes for the curved vessel; the straight one (280 x 14) is stretched across."""
    if layout["kind"] == "straight":
        ax.set_ylim(-0.5 * layout["D"], 1.5 * layout["D"])
    else:
        ax.set_aspect("equal", adjustable="datalim")


def legend(ax, **style):
    """A legend where the axes have labelled artists (an empty panel has none)."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, **style)


def not_run(ax, text):
    ax.text(0.5, 0.5, f"{text}: not run", transform=ax.transAxes, ha="center", va="center", color="0.5")


def plot_runs(ax, runs, x, y, case, name=None, **style):
    """One line per seed; the legend names the case and its seed count."""
    runs = with_series(runs)
    for k, run in enumerate(runs):
        tag = f"{name or label(case)} ({len(runs)} seed{'s' if len(runs) > 1 else ''})" if k == 0 else None
        ax.plot(run.series[x], run.series[y], color=shade(case, k), lw=0.9, label=tag, **style)
    return bool(runs)


def height_axis(ax, runs, linestyle):
    """The centre height z on a right axis (the thesis's dash-dot / dashed line)."""
    twin = ax.twinx()
    for k, run in enumerate(with_series(runs)):
        twin.plot(run.series["time"], run.series["z"], color="0.35", ls=linestyle, lw=0.7,
                  label="height z" if k == 0 else None)
    twin.set_ylabel("centre height z")
    return twin


def bonds_panel(ax, runs, case, title, linestyle="-."):
    if not plot_runs(ax, runs, "time", "bonds", case, drawstyle="steps-post"):
        not_run(ax, label(case))
    else:
        height_axis(ax, runs, linestyle)
        top = max(r.series["bonds"].max() for r in with_series(runs))
        ax.set_ylim(-0.3, max(1.0, top) + 0.5)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("t")
    ax.set_ylabel("bond number")
    ax.set_title(title, fontsize=9)
    legend(ax, loc="upper left")


def probability_panel(ax, groups, cases, names, title):
    """Bars: fraction of steps with each bond number >= 1, mean over seeds with min-max whiskers;
    P(0) in the legend (it dwarfs the rest)."""
    probs = {c: [bond_probability(r) for r in groups.get(c, []) if bond_probability(r)] for c in cases}
    top = max([max(p) for ps in probs.values() for p in ps] + [1])
    numbers, width = np.arange(1, top + 1), 0.8 / len(cases)
    for k, case in enumerate(cases):
        if not probs[case]:
            ax.bar([], [], color=colour(case), label=f"{names[k]}: not run")
            continue
        table = np.array([[p.get(n, 0.0) for n in numbers] for p in probs[case]])
        mean = table.mean(axis=0)
        whiskers = [mean - table.min(axis=0), table.max(axis=0) - mean] if len(table) > 1 else None
        p0 = np.mean([p.get(0, 0.0) for p in probs[case]])
        ax.bar(numbers + (k - 0.5 * (len(cases) - 1)) * width, mean, width, yerr=whiskers, capsize=2,
               color=colour(case), label=f"{names[k]} ({len(table)} seeds, P(0) = {p0:.3f})")
    if not any(p.get(n, 0.0) > 0 for ps in probs.values() for p in ps for n in numbers):
        ax.text(0.5, 0.5, "no bond formed in any run shown", transform=ax.transAxes, ha="center", color="0.5")
    ax.set_ylim(bottom=0.0)
    ax.set_xticks(numbers)
    ax.set_xlabel("bond number")
    ax.set_ylabel("probability (fraction of steps)")
    ax.set_title(title, fontsize=9)
    legend(ax)


def speed_vs_y_panel(ax, groups, cases, names, title):
    drawn = [plot_runs(ax, groups.get(c, []), "y", "speed", c, name=n) for c, n in zip(cases, names)]
    for case, name, ok in zip(cases, names, drawn):
        if ok:  # the seed mean in SPEED_BIN-wide bins: what the overlap row of the comparison compares
            runs = with_series(groups[case])
            edges = np.arange(0.0, max(r.series["y"].max() for r in runs) + SPEED_BIN, SPEED_BIN)
            ax.plot(0.5 * (edges[1:] + edges[:-1]), speed_profile(runs, edges), lw=1.8,
                    color=tuple(0.6 * np.array(to_rgb(colour(case)))),
                    label=f"{name}: seed mean, bins of {SPEED_BIN:g}")
    if not any(drawn):
        not_run(ax, ", ".join(names))
    ax.set_xlabel("y of the cell centre")
    ax.set_ylabel("speed |v|")
    ax.set_title(title, fontsize=9)
    legend(ax)


def has_series(groups, cases):
    return any(with_series(groups.get(c, [])) for c in cases)


def fig_6_3_trajectories(groups, out):
    cases = ["curved_f30", "straight_f30"]
    if not has_series(groups, cases):
        return []
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), gridspec_kw={"width_ratios": [1.6, 1]})
    for row, case in enumerate(cases):
        runs = with_series(groups.get(case, []))
        yz, xy = axes[row]
        if not runs:
            not_run(yz, label(case)), not_run(xy, label(case))
            continue
        y_all = np.concatenate([r.series["y"] for r in runs])
        draw_vessel(yz, vessel_layout(runs[0]), (y_all.min(), y_all.max()))
        plot_runs(yz, runs, "y", "z", case)
        yz.set_xlim(y_all.min() - 5, y_all.max() + 5)
        equal_or_tube(yz, vessel_layout(runs[0]))
        yz.set_xlabel("y"), yz.set_ylabel("z")
        yz.set_title(f"({'ab'[row]}) {label(case)}: centre trajectory, front view (y-z)", fontsize=9)
        plot_runs(xy, runs, "y", "x", case)
        r = 0.5 * vessel_layout(runs[0])["D"]
        for x in (r, -r):
            xy.axhline(x, color="0.3", lw=0.8)
        xy.set_xlabel("y"), xy.set_ylabel("x")
        xy.set_title(f"{label(case)}: top view (x-y, walls at x = +-D/2)", fontsize=9)
        legend(yz, loc="upper right")
    fig.tight_layout()
    save(fig, out, "fig6_3_trajectories")
    return [("fig6_3_trajectories", "Fig. 6.3: trajectories of the cell centre, curved (a) and straight (b) vessel, "
                                    "f = 30, one line per seed (lighter: later seeds)")]


def fig_6_4_speed_bonds(groups, out):
    cases = ["curved_f30", "straight_f30"]
    if not has_series(groups, cases):
        return []
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    a, b, c, d = axes.flat
    drawn = [plot_runs(a, groups.get(case, []), "time", "speed", case) for case in cases]
    if drawn[0]:
        legend(height_axis(a, groups["curved_f30"], "-."), loc="lower right")
    a.set_xlabel("t"), a.set_ylabel("speed |v|")
    a.set_title("(a) speed of the cell; dash-dot: height z of the curved-vessel cell (right axis)", fontsize=9)
    legend(a, loc="upper left")
    probability_panel(b, groups, cases, [label(c) for c in cases], "(b) probability of each bond number")
    bonds_panel(c, groups.get("curved_f30", []), "curved_f30", "(c) bond number, curved vessel")
    bonds_panel(d, groups.get("straight_f30", []), "straight_f30", "(d) bond number, straight vessel")
    fig.tight_layout()
    save(fig, out, "fig6_4_speed_bonds")
    return [("fig6_4_speed_bonds", "Fig. 6.4: speed (a), bond-number probability (b; mean over seeds, whiskers "
                                   "min-max) and bond number vs time, curved (c) and straight (d), f = 30")]


def fig_6_5_volume_area(groups, out):
    cases = ["curved_f30", "straight_f30"]
    if not has_series(groups, cases):
        return []
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    for ax, column, name in zip(axes, ("volume_ratio", "area_ratio"), ("(a) volume V/V0", "(b) surface area A/A0")):
        for case in cases:
            plot_runs(ax, groups.get(case, []), "time", column, case)
        ax.set_xlabel("t"), ax.set_ylabel(name[4:])
        ax.set_title(name, fontsize=9)
        legend(ax)
    fig.tight_layout()
    save(fig, out, "fig6_5_volume_area")
    return [("fig6_5_volume_area", "Fig. 6.5: volume (a) and surface area (b) of the cell relative to the "
                                   "initial sphere, curved and straight vessel, f = 30")]


def fig_6_6_force_density(groups, out):
    cases = ["curved_f15", "curved_f30", "curved_f45"]
    if not has_series(groups, cases):
        return []
    fig, axes = plt.subplot_mosaic([["a", "d"], ["b", "e"], ["c", "."]], figsize=(11, 9))
    for key, case in zip("abc", cases):
        bonds_panel(axes[key], groups.get(case, []), case, f"({key}) bond number, {label(case)}; "
                                                             "dashed: height z (right axis)", linestyle="--")
    probability_panel(axes["d"], groups, cases, [label(c) for c in cases], "(d) probability of each bond number")
    speed_vs_y_panel(axes["e"], groups, cases, [label(c) for c in cases], "(e) speed vs y of the cell centre")
    fig.tight_layout()
    save(fig, out, "fig6_6_force_density")
    return [("fig6_6_force_density", "Fig. 6.6: bond number vs time at f = 15, 30, 45 (a-c), bond-number "
                                     "probability (d) and speed vs y (e)")]


def fig_6_7_bending(groups, out):
    cases, names = ["curved_f15_kb500", "curved_f15"], ["K_b = 500", "K_b = 841.12"]
    if not has_series(groups, cases):
        return []
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    a, b, c, d = axes.flat
    speed_vs_y_panel(a, groups, cases, names, "(a) speed vs y, f = 15")
    for case, name in zip(cases, names):
        plot_runs(b, groups.get(case, []), "time", "area_ratio", case, name=name)
    b.set_xlabel("t"), b.set_ylabel("A/A0")
    b.set_title("(b) surface area A/A0, f = 15", fontsize=9)
    legend(b)
    bonds_panel(c, groups.get(cases[0], []), cases[0], "(c) bond number, K_b = 500; dashed: height z", "--")
    bonds_panel(d, groups.get(cases[1], []), cases[1], "(d) bond number, K_b = 841.12; dashed: height z", "--")
    fig.tight_layout()
    save(fig, out, "fig6_7_bending")
    return [("fig6_7_bending", "Fig. 6.7: K_b = 500 vs 841.12 at f = 15: speed vs y (a), surface area (b), "
                               "bond number vs time (c, d)")]


def fig_6_8_bending_probability(groups, out):
    cases, names = ["curved_f15_kb500", "curved_f15"], ["K_b = 500", "K_b = 841.12"]
    if not any(ended(groups.get(c, [])) or with_series(groups.get(c, [])) for c in cases):
        return []
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    probability_panel(ax, groups, cases, names, "(a) probability of each bond number, f = 15")
    fig.tight_layout()
    save(fig, out, "fig6_8_bending_probability")
    return [("fig6_8_bending_probability", "Fig. 6.8a: bond-number probability, K_b = 500 vs 841.12 at f = 15 "
                                           "(Fig. 6.8b, the contact snapshots, is in the membrane VTK files)")]


def mark_segments(ax, layout):
    for name, start, end in segments(layout):
        ax.axvline(start, color="0.5", lw=0.6, ls=":")
        ax.text(0.5 * (start + end), 1.0, name.replace(", ", "\n"), transform=ax.get_xaxis_transform(),
                ha="center", va="bottom", fontsize=6)


def fig_hotspots(groups, out):
    cases = [c for c, runs in groups.items() if ended(runs)]
    if not cases:
        return []
    fig, axes = plt.subplots(len(cases), 1, figsize=(10, 2.0 * len(cases) + 0.6), squeeze=False)
    for ax, case in zip(axes[:, 0], cases):
        runs = ended(groups[case])
        layout = vessel_layout(runs[0])
        length = centreline_length(layout)
        bins = np.linspace(0.0, length, max(1, int(round(length / HOTSPOT_BIN))) + 1)
        data = [r.formation_arclengths() for r in runs]
        ax.hist(data, bins=bins, stacked=True, color=[shade(case, k) for k in range(len(runs))],
                label=[f"seed {r.seed}" for r in runs])
        sites, hotspot = formation_clusters(np.concatenate(data), length)
        if not np.isfinite(hotspot):
            ax.text(0.5, 0.5, "no bond formed", transform=ax.transAxes, ha="center", color="0.5")
        else:
            ax.plot([hotspot], [0], marker="^", color="k", ms=8, clip_on=False, label=f"hotspot ({sites} pooled sites)")
        mark_segments(ax, layout)
        ax.set_xlim(0.0, length)
        ax.set_ylabel("formations")
        ax.text(0.01, 0.85, label(case), transform=ax.transAxes, fontsize=8)
        legend(ax, loc="upper right")
    axes[-1, 0].set_xlabel(f"centreline arclength s of the ligand (bins of {HOTSPOT_BIN:g})")
    fig.tight_layout()
    save(fig, out, "hotspots_arclength")
    return [("hotspots_arclength", "Bond formations along the centreline arclength (all seeds stacked), segment "
                                   "boundaries dotted, triangle: hotspot of the seed-pooled events (6.3, 6.4)")]


def fig_formation_map(groups, out):
    by_kind = {}
    for case, runs in groups.items():
        for run in ended(runs):
            by_kind.setdefault(vessel_layout(run)["kind"], {}).setdefault(case, []).append(run)
    kinds = sorted(by_kind)
    if not kinds:
        return []
    fig, axes = plt.subplots(len(kinds), 1, figsize=(10, 4.2 * len(kinds)), squeeze=False)
    markers = "ovs^Dpx"
    for ax, kind in zip(axes[:, 0], kinds):
        layout = vessel_layout(next(iter(by_kind[kind].values()))[0])
        draw_vessel(ax, layout)
        for k, (case, runs) in enumerate(by_kind[kind].items()):
            points = [r.formation_points() for r in runs]
            y = np.concatenate([p[0] for p in points]) % period(layout)
            z = np.concatenate([p[1] for p in points])
            ax.scatter(y, z, s=14, marker=markers[k % len(markers)], color=colour(case), alpha=0.7,
                       label=f"{label(case)}: {y.size} formations, {len(runs)} seeds")
        equal_or_tube(ax, layout)
        ax.set_xlabel("y"), ax.set_ylabel("z")
        ax.set_title(f"{kind} vessel: ligands where bonds formed (front view, one period)", fontsize=9)
        legend(ax, loc="upper right")
    fig.tight_layout()
    save(fig, out, "formation_sites_map")
    return [("formation_sites_map", "Formation sites (ligand positions of the formed bonds, all seeds) on the "
                                    "centreline plane of one period")]


FIGURES = [fig_6_3_trajectories, fig_6_4_speed_bonds, fig_6_5_volume_area, fig_6_6_force_density,
           fig_6_7_bending, fig_6_8_bending_probability, fig_hotspots, fig_formation_map]


# ----------------------------------------------------------------------------------------------
# The report


def comment_lines(path, start, stop, prefix):
    """The comment text of `path` from the line containing `start` up to the one containing `stop`,
    comment prefix removed (None if the file or the markers are missing)."""
    if not os.path.isfile(path):
        return None
    lines, inside = [], False
    for line in open(path):
        inside = inside or start in line
        if inside and stop in line and lines:
            break
        if inside:
            if not line.lstrip().startswith(prefix):
                break
            lines.append(line.lstrip()[len(prefix):].rstrip())
    return lines or None


def as_markdown(lines):
    """Comment lines with ' * ' bullets as a markdown list; other lines as paragraphs."""
    out = []
    for line in lines:
        text = line.strip()
        if text.startswith("* "):
            out.append("* " + text[2:])
        elif out and out[-1].startswith("* ") and line.startswith("    "):
            out[-1] += " " + text
        else:
            out.append(("" if not out or not out[-1].startswith("* ") else "\n") + text)
    return "\n".join(out)


def choices_section():
    parts = ["## Choices where the thesis is silent", ""]
    choices = comment_lines(PARAMETERS_HPP, "Choices where the thesis is silent", "#include", "//")
    parts.append(as_markdown(choices) if choices else "See the header comment of solver/ctc/parameters.hpp.")
    quick = comment_lines(SWEEP_CONF, "quick ", "thesis ", "#")
    note = " ".join(line.strip() for line in quick).removeprefix("quick").strip() if quick else "see the file."
    parts += ["", f"Time step of the quick profile (reproductions/chapter6/sweep.conf): {note}"]
    vessel = comment_lines(VESSEL_HPP, "Our choice of the curved centreline", "signed_distance =", "//")
    parts += ["", "The centreline (solver/geometry/vessel.hpp; Fig. 6.1 is missing from the thesis):", "",
              as_markdown(vessel) if vessel else "See the header comment of solver/geometry/vessel.hpp."]
    return parts


def runs_section(groups, expected_seeds, failed):
    parts = ["## Runs found", "",
             "| case | seed | finished | transit time | steps | particles | wall s | dt | f | K_b | vessel |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for case, runs in groups.items():
        for r in runs:
            state = ("yes" if r.finished else "no (run.max_time reached)") if r.ended else "no summary.csv (not ended)"
            parts.append(f"| {case} | {r.seed} | {state} | {fmt(r.value('transit_time'))} | {fmt(r.value('steps'))} | "
                         f"{fmt(r.value('particles'))} | {fmt(r.value('seconds'))} | {r.scene.get('fluid.dt', '?')} | "
                         f"{r.scene.get('flow.force_density', '?')} | {r.scene.get('cell.bending', '?')} | "
                         f"{r.scene.get('vessel.kind', '?')} |")
    if not any(groups.values()):
        parts.append("| (none) | | | | | | | | | | |")
    missing = [f"{c}_s{s}" for c in groups for s in expected_seeds if s not in {r.seed for r in groups[c]}]
    parts.append("")
    if missing:
        parts.append(f"Not (yet) there: {', '.join(missing)}.")
    if failed:
        parts.append(f"Failed runs (OUT/failed/, see OUT/<run>.log): {', '.join(failed)}.")
    parts += ["", "Each run folder also holds membrane.pvd with membrane_NNNN.vtp (the membrane with its receptors "
              "and bonded vertices): open membrane.pvd in ParaView for the snapshots of Fig. 6.2 and 6.8b, which "
              "this script does not draw."]
    return parts


def table_section(rows):
    parts = ["## Comparison with chapter 6", "", "Agreement rules:", "", RULES, "",
             "| quantity | case | thesis (section) | reproduced | ci95 | seeds | agreement |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        agreement = f"**{r.agreement}**" if r.agreement == DIFFERS else r.agreement
        parts.append(f"| {r.quantity} | {r.case} | {r.thesis} ({r.where}) | {r.reproduced} | {r.ci95} | {r.seeds} | "
                     f"{agreement} |")
    agree, differ = (sum(r.agreement == a for r in rows) for a in (AGREES, DIFFERS))
    parts += ["", f"{len(rows)} rows: {agree} agree, {differ} differ, {len(rows) - agree - differ} not judged (n/a)."]
    return parts


REASONS = {
    "bonds": "Bond formation is rare and random (the on rate falls off with the receptor-ligand gap, eq. 91): "
             "a transit forms bonds at a few cell-wall contacts only, so the thesis's single realisation and a "
             "seed mean can differ by more than the seed-to-seed CI. The contacts depend on what the thesis does not "
             "give: the straight lengths and bend angle of our Fig. 6.1 centreline, the membrane shear modulus "
             "(mu0 = 1472, ours), the initial flow (at rest, ours), and the time step (the quick profile runs 4x "
             "the Table 6.1 step).",
    "sites": "The number of sites counts clusters of formations closer than one cell diameter along the centreline; "
             "it follows the number of cell-wall contacts, which depends on the centreline and flow choices above.",
    "hotspot": "Where the cell touches the wall is set by the centrifugal drift in the bends and thus by the bend "
               "geometry (our choice of straight lengths and bend angle) and the cell speed there; the thesis names "
               "the segment from one realisation.",
    "straight": "Bonds formed in the straight vessel: the cell came within d_on = 0.1 of the wall (see the max axis "
                "offset in summary.csv against the clearance (D - d_c)/2 = 2.5); the thesis saw one contact and no "
                "bonds.",
    "area": "The area expansion is bounded by the global area constraint (K_area^tot, eq. 87); a larger value "
            "points to harder wall contacts or a time step too large for the membrane forces.",
    "transit": "The transit time includes the spin-up of the flow from rest (our choice; spin-up time ~18 is longer "
               "than a transit), which the thesis does not state; the straight-to-curved ratio depends on it.",
    "speed": "The centre speed carries DPD thermal noise and differs between seeds; with few seeds the difference of "
             "two seed means is dominated by that noise and by the different wall contacts of each realisation.",
    "offset": "The deviation from the axis in the bends (centrifugal drift) was not larger than in the straight "
              "vessel: check the trajectories (Fig. 6.3) and the flow development.",
    "leaks": "Plasma or cytoplasm particles crossed the membrane (counted by the solver): a defect of the model's "
             "bounce-back at this time step, not a thesis difference; it changes the cell volume and the results of "
             "this case should be read with care.",
    "unfinished": "The cell did not travel one period before run.max_time: raise run.max_time in "
                  "reproductions/chapter6/sweep.conf; the case's numbers cover part of the transit only.",
}


def differs_section(rows):
    parts = ["## What differs and why", ""]
    differing = [r for r in rows if r.agreement == DIFFERS]
    if not differing:
        return parts + ["Nothing differs among the rows that could be judged."]
    for kind in dict.fromkeys(r.kind for r in differing):
        items = "; ".join(f"{r.quantity} ({r.case}): {r.reproduced} vs thesis {r.thesis}"
                          for r in differing if r.kind == kind)
        parts.append(f"* **{items}.** {REASONS.get(kind, '')}")
    parts += ["", "These reasons are the likely causes to check first, not measured attributions."]
    return parts


def figures_section(figures, out, report):
    parts = ["## Figures", ""]
    if not figures:
        return parts + ["No figures: no run had data."]
    folder = os.path.relpath(os.path.join(out, "figures"), os.path.dirname(os.path.abspath(report)))
    for name, caption in figures:
        parts += [f"![{caption}]({folder}/{name}.png)", "", f"*{caption}* (also {name}.pdf)", ""]
    return parts


def shown(path):
    path = os.path.abspath(path)
    return os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path


def write_report(report, out, groups, rows, figures, profile, failures=()):
    seeds = profile_seeds(profile)
    n_runs = sum(len(r) for r in groups.values())
    parts = ["# Chapter 6 reproduction: a circulating tumour cell adhering in a curved microvessel", "",
             f"Made by `make reproduce-chapter6 PROFILE={profile}` (redraw only: `make figures-chapter6 "
             f"PROFILE={profile}`), i.e. `/usr/bin/python3 paper-figures/chapter6.py {shown(out)} {shown(report)}`. "
             f"Comparison table: `{shown(os.path.join(out, 'comparison.csv'))}`; figures (PNG and PDF): "
             f"`{shown(os.path.join(out, 'figures'))}/`.", "",
             f"The thesis ran one realisation per case; this reproduction runs every case once per seed "
             f"({', '.join(map(str, seeds)) or 'seeds of the profile'}; the seed sets the DPD noise, the receptor and "
             "ligand placement and the bond draws). 'reproduced' is the mean over the seeds whose run ended "
             "(summary.csv written, finished or not), ci95 = 1.96 std / sqrt(n) (blank for one seed).", ""]
    if n_runs == 0:
        parts += ["**Nothing ran**: no run folder <case>_s<seed> was found in "
                  f"`{shown(out)}`. Every row below is 'n/a (not run)'.", ""]
    parts += runs_section(groups, seeds, failed_runs(out)) + [""]
    parts += table_section(rows) + [""] + differs_section(rows) + [""]
    parts += figures_section(figures, out, report)
    if failures:
        parts += [f"**Figures that failed** (see the script's error output): {', '.join(failures)}.", ""]
    parts += choices_section() + [""]
    os.makedirs(os.path.dirname(os.path.abspath(report)), exist_ok=True)
    with open(report, "w") as f:
        f.write("\n".join(parts))
    print("wrote", report)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    out, report = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    profile = os.path.basename(os.path.normpath(out))
    cases = case_names()
    if profile == "smoke":  # the smoke profile runs the first case only (reproduce_sweep.sh)
        cases = cases[:1]
    groups = find_runs(out, case_names())
    groups = {c: runs for c, runs in groups.items() if c in cases or runs}
    rows = comparison_rows(groups)
    write_comparison(rows, os.path.join(out, "comparison.csv"))
    figures, failures = [], []
    for draw in FIGURES:
        try:
            figures += draw(groups, os.path.join(out, "figures"))
        except Exception:  # one broken figure must not cost the table and the report
            traceback.print_exc()
            failures.append(draw.__name__)
            plt.close("all")
    write_report(report, out, groups, rows, figures, profile, failures)
    if failures:
        sys.exit(f"chapter6.py: figures failed: {', '.join(failures)} (traceback above)")


if __name__ == "__main__":
    main(sys.argv)
