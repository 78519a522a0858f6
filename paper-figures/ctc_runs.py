"""Chapter 6 (paper-figures/chapter6.py): the run folders of the CTC sweep (reproductions/chapter6),
read into Run objects, the vessel layout from a run's scene.ini, and the seed statistics."""
import csv
import gzip
import json
import math
import os
import re
import warnings

import numpy as np

from figure_io import read_scene

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASES_FILE = os.path.join(ROOT, "reproductions", "chapter6", "cases.txt")
SWEEP_CONF = os.path.join(ROOT, "reproductions", "chapter6", "sweep.conf")
PARAMETERS_HPP = os.path.join(ROOT, "solver", "ctc", "parameters.hpp")
VESSEL_HPP = os.path.join(ROOT, "solver", "geometry", "vessel.hpp")
# Committed copies of finished runs' tables, one folder per profile (reproductions/chapter6/runs/README.md):
# a report regenerated on a fresh clone still has them; a run in the results folder replaces its copy.
ARCHIVE_ROOT = os.path.join(ROOT, "reproductions", "chapter6", "runs")
ARCHIVED_TABLES = ["summary.csv", "series.csv", "bond_events.csv", "bond_histogram.csv"]
ARCHIVED_FILES = ["scene.ini", "run.json"]

DEFAULT_CASES = ["curved_f30", "straight_f30", "curved_f15", "curved_f45", "curved_f15_kb500"]
LABELS = {"curved_f30": "curved, f = 30", "straight_f30": "straight, f = 30", "curved_f15": "curved, f = 15",
          "curved_f45": "curved, f = 45", "curved_f15_kb500": "curved, f = 15, K_b = 500"}
COLOURS = {"curved_f30": "tab:red", "straight_f30": "tab:blue", "curved_f15": "tab:green",
           "curved_f45": "tab:purple", "curved_f15_kb500": "tab:orange"}
SITE_GAP = 9.0  # as solver/ctc/transit_samplers.cpp: formations further apart along the centreline (one d_c) are separate sites
HOTSPOT_BIN = 5.0  # bin width of the formation histogram along the centreline
SPEED_BIN = 2.0    # y-bins of the speed profiles compared in 6.4 (averages out the DPD noise of the centre velocity)


# ----------------------------------------------------------------------------------------------
# Reading the run folders


def read_table(path):
    """A CSV with a header line as {column: np.array}, or None when the file is missing or empty.
    Rows that do not parse (a line being written while a run goes) are skipped."""
    if not os.path.isfile(path):
        if not os.path.isfile(path + ".gz"):
            return None
        path += ".gz"  # an archived table (ARCHIVE_ROOT)
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", newline="") as f:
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

    def __init__(self, folder, case, seed, archived=False):
        self.folder, self.case, self.seed, self.archived = folder, case, seed, archived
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

    def run_json(self, key, default):
        """A field of the run's run.json (default where the file or the field is missing)."""
        try:
            with open(os.path.join(self.folder, "run.json")) as f:
                return json.load(f).get(key, default)
        except (OSError, ValueError):
            return default

    @property
    def revision(self):
        """The git revision of the program that made the run, '?' where unknown."""
        return self.run_json("git_revision", "?")

    @property
    def cpu(self):
        """The CPU the run started on ('' for runs from before run.json recorded it)."""
        return self.run_json("cpu", "")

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


def case_names(cases_file=CASES_FILE, default=DEFAULT_CASES):
    """Case names in the order of a case list (the default list where it cannot be read)."""
    if not os.path.isfile(cases_file):
        return list(default)
    with open(cases_file) as f:
        names = [line.split("|", 1)[0].strip() for line in f if line.strip() and not line.startswith("#")]
    return names or list(default)


def profile_seeds(profile):
    """The seeds sweep.conf runs for a profile ([] where it cannot be read)."""
    if not os.path.isfile(SWEEP_CONF):
        return []
    text = open(SWEEP_CONF).read()
    block = text.split("profile_seeds()", 1)[-1]
    match = re.search(rf"^\s*{re.escape(profile)}\)\s*echo\s+([0-9 ]+);;", block, re.M)
    return [int(s) for s in match.group(1).split()] if match else []


def run_folders(folder):
    """{name: (case, seed, path)} of the folders <case>_s<seed> in a folder."""
    found = {}
    if os.path.isdir(folder):
        for entry in sorted(os.listdir(folder)):
            match = re.fullmatch(r"(.+)_s(\d+)", entry)
            path = os.path.join(folder, entry)
            if match and os.path.isdir(path):
                found[entry] = (match.group(1), int(match.group(2)), path)
    return found


def study_archive(study, out):
    """The committed copies of a side study's runs (reproductions/chapter6/<study>/runs/<profile>)
    for the results folder OUT (results/chapter6/<study>/<profile>): archive_ctc_runs.py writes them,
    find_runs reads them where OUT lacks a run."""
    return os.path.join(study, "runs", os.path.basename(os.path.normpath(out)))


def archive_of(out):
    """Where the runs of the results folder OUT are archived: ARCHIVE_ROOT/<profile> for the main sweep
    (results/chapter6/<profile>), study_archive for a side study's (results/chapter6/<study>/<profile>,
    <study> a folder of reproductions/chapter6)."""
    parent = os.path.basename(os.path.dirname(os.path.abspath(out)))
    study = os.path.join(ROOT, "reproductions", "chapter6", parent)
    if parent != "chapter6" and os.path.isdir(study):
        return study_archive(study, out)
    return os.path.join(ARCHIVE_ROOT, os.path.basename(os.path.normpath(out)))


def find_runs(out, cases, archive=None):
    """{case: [Run sorted by seed]} for the folders <case>_s<seed> of OUT, and of ARCHIVE (committed
    copies, ARCHIVE_ROOT/<profile>) for the runs OUT does not have."""
    groups = {c: [] for c in cases}
    fresh = run_folders(out)
    kept = {name: where for name, where in run_folders(archive).items() if name not in fresh} if archive else {}
    for runs, archived in ((fresh, False), (kept, True)):
        for case, seed, path in runs.values():
            if case in groups:
                groups[case].append(Run(path, case, seed, archived))
    for runs in groups.values():
        runs.sort(key=lambda r: r.seed)
    return groups


def runs_in(out, folder):
    """The run folders in OUT/<folder>/ (failed/ or stopped/), not the logs kept beside them."""
    path = os.path.join(out, folder)
    return sorted(e for e in os.listdir(path) if os.path.isdir(os.path.join(path, e))) if os.path.isdir(path) else []


def failed_runs(out):
    return runs_in(out, "failed")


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


# Student's t quantile t_{0.975} for 1-10 degrees of freedom (few seeds: the normal 1.96 would
# understate the interval 6.5-fold at two seeds); beyond, the Cornish-Fisher expansion in 1/dof
# (within 0.003 of the exact quantile at 10 degrees of freedom).
T_975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228]


def t_975(dof):
    if dof <= len(T_975):
        return T_975[dof - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * dof) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * dof ** 2)


def mean_ci(values):
    """(mean, half-width of its 95 % confidence interval, t_975(n-1) std / sqrt(n), or nan for
    one value, n) over the finite values."""
    v = np.array([x for x in values if np.isfinite(x)], float)
    if v.size == 0:
        return math.nan, math.nan, 0
    ci = t_975(v.size - 1) * v.std(ddof=1) / math.sqrt(v.size) if v.size > 1 else math.nan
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
    """(number of sites, hotspot arclength) of formation events as solver/ctc/transit_samplers.cpp clusters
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


