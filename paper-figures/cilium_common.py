"""Shared code of paper-figures/chapter4.py and chapter5.py (thesis chapters 4 and 5).

Reads the case folders that `biofsi cilium` writes through reproductions/sweep.sh
(series.csv, profiles.csv, osi.csv, summary.csv, scene.ini, run.json), measures on the
recorded (last) cycle what the thesis text reports, keeps the comparison table
(comparison.csv) and draws the recurring figure kinds: profile superpositions, time
series per case, OSI maps and scalar-versus-parameter plots.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure_io  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
THESIS_CELLS_PER_LENGTH = 60


def save(fig, out_dir, name):
    figure_io.save(fig, out_dir, name, dpi=150)


# ---------------------------------------------------------------- reading a case


def read_cases_list(chapter):
    """Case names of reproductions/<chapter>/cases.txt in file order ('name|scene|sets')."""
    path = os.path.join(ROOT, "reproductions", chapter, "cases.txt")
    names = []
    if not os.path.exists(path):
        return names
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                names.append(line.split("|")[0])
    return names


def read_summary(path):
    """summary.csv: one named value per row, 'quantity,value' (read by column name)."""
    values = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            try:
                values[row["quantity"]] = float(row["value"])
            except (TypeError, ValueError):
                values[row["quantity"]] = float("nan")
    return values


def read_scene(path):
    """The resolved scene.ini as {'section.key': value}; numbers as float where they parse."""
    return figure_io.read_scene(path, numbers=True)


def existing(path):
    """path, or its gzipped copy PATH.gz where only that exists (an archived run)."""
    return path if os.path.exists(path) or not os.path.exists(path + ".gz") else path + ".gz"


def read_table(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


class Case:
    """One finished case folder; `cycle` holds the recorded (last) cycle, phase in [0, 1)."""

    def __init__(self, name, folder):
        self.name, self.folder = name, folder
        self.summary = read_summary(os.path.join(folder, "summary.csv"))
        self.scene = read_scene(os.path.join(folder, "scene.ini"))
        self.run = self._read_json(os.path.join(folder, "run.json"))
        self.series = read_table(existing(os.path.join(folder, "series.csv")))
        last = self.series["cycle"] == self.series["cycle"].max()
        self.cycle = {k: v[last] for k, v in self.series.items()}
        self.cycle["phase"] = self.cycle["t_over_T"] - self.series["cycle"].max()
        # TAS per second: comparable across Wo (the period changes with Wo, Fig. 4.21a)
        self.cycle["tip_angular_speed_rad_per_s"] = self.cycle["tip_angular_speed_rad_per_T"] * self.frequency
        self.profiles = self._read_profiles(os.path.join(folder, "profiles.csv"))
        self.osi = self._read_osi(os.path.join(folder, "osi.csv"))

    @staticmethod
    def _read_json(path):
        if not os.path.exists(path):
            return {}
        with open(path) as f:
            return json.load(f)

    def _read_profiles(self, path):
        """[(phase, x, y, z)] per snapshot, sorted by s; phase in [0, 1)."""
        if not os.path.exists(path):
            return []
        data = read_table(path)
        offset = self.series["cycle"].max()
        shots = []
        for t in np.unique(data["t_over_T"]):
            rows = data["t_over_T"] == t
            order = np.argsort(data["s_over_L"][rows])
            shots.append((t - offset, *(data[k][rows][order] for k in ("x_over_L", "y_over_L", "z_over_L"))))
        return shots

    def _read_osi(self, path):
        """OSI on the bottom wall as 2-D arrays [y, x], plus the cell size in units of L."""
        if not os.path.exists(path):
            return None
        data = read_table(path)
        nx, ny = int(data["x"].max()) + 1, int(data["y"].max()) + 1
        grid = {}
        for key in ("osi", "mean_wss_x_Pa", "mean_wss_magnitude_Pa"):
            field = np.full((ny, nx), np.nan)
            field[data["y"].astype(int), data["x"].astype(int)] = data[key]
            grid[key] = field
        grid["nx"], grid["ny"] = nx, ny
        grid["cell_over_L"] = 1.0 / self.value("cells_per_length", 10.0)
        return grid

    def value(self, quantity, default=float("nan")):
        return self.summary.get(quantity, default)

    def param(self, key, default=float("nan")):
        value = self.scene.get(key, default)
        return value if isinstance(value, float) else default

    @property
    def frequency(self):
        """Drive frequency f = Wo^2 nu / (2 pi D^2) [Hz] (eq. 100) from the resolved scene."""
        wo, nu, d = self.param("flow.womersley"), self.param("fluid.viscosity", 1.2e-6), self.param("geometry.plate_distance", 24e-6)
        return wo * wo * nu / (2 * np.pi * d * d)

    @property
    def wall_seconds(self):
        return self.value("wall_seconds", self.run.get("wall_time_s", float("nan")))


def periodicity_text(cases):
    """One line naming the cases that stopped at max_periods before reaching the periodic tolerance."""
    late = [f"{c.name} (change {c.value('cycle_to_cycle_change'):.3f} after {c.value('periods'):.0f} periods)"
            for c in cases.values() if c.value("periodic", 1.0) != 1.0]
    if not late:
        return "Every finished case reached the periodic tolerance.\n"
    return ("Not periodic when they stopped (the recorded cycle still drifts; their rows say so): "
            + ", ".join(late) + ". A run of one period (smoke profile) is never periodic; the others hit "
            "run.max_periods, and more periods would settle them.\n")


def transient_note(case):
    """A note suffix for a case whose run stopped before it was periodic."""
    return "" if case.value("periodic", 1.0) == 1.0 else " (NOT periodic: the recorded cycle still carries the start-up transient)"


def start(argv, chapter):
    """The shared opening of chapterN.py RESULTS_DIR REPORT_PATH: the finished cases, the
    missing ones and an empty comparison for the results folder's profile."""
    if len(argv) != 3:
        sys.exit(f"usage: {chapter}.py RESULTS_DIR REPORT_PATH")
    results_dir, report_path = argv[1], argv[2]
    cases, missing = load_cases(results_dir, chapter)
    print(f"{chapter}: {len(cases)} finished cases, missing: {', '.join(missing) or 'none'}")
    return results_dir, report_path, cases, missing, Comparison(os.path.basename(os.path.normpath(results_dir)))


def load_cases(results_dir, chapter):
    """Every finished case (summary.csv present) in results_dir: ({name: Case}, missing names).

    Expected names come from reproductions/<chapter>/cases.txt; folders not in the list
    but finished are read as well. A case that cannot be read is reported as missing."""
    expected = read_cases_list(chapter)
    found = sorted(d for d in os.listdir(results_dir) if os.path.exists(os.path.join(results_dir, d, "summary.csv"))) \
        if os.path.isdir(results_dir) else []
    order = expected + [d for d in found if d not in expected]
    failed_dir = os.path.join(results_dir, "failed")
    failed = sorted(os.listdir(failed_dir)) if os.path.isdir(failed_dir) else []
    cases, missing = {}, []
    for name in order:
        folder = os.path.join(results_dir, name)
        if name not in found:
            missing.append(f"{name} (FAILED: see {name}.log)" if name in failed else name)
            continue
        try:
            cases[name] = Case(name, folder)
        except Exception as error:  # a half-written folder must not stop the report
            print(f"{chapter}: cannot read case {name}: {error}")
            missing.append(f"{name} (unreadable: {error})")
    return cases, missing


# ---------------------------------------------------------------- measures on one cycle


def fourier_lag_deg(phase, signal):
    """Lag of the first harmonic of `signal` behind the drive sin(2 pi t/T), degrees in (-180, 180]
    (the same Fourier fit as solver/cilium/measures.cpp)."""
    w = 2 * np.pi * phase
    return float(-np.degrees(np.arctan2(np.dot(signal, np.cos(w)), np.dot(signal, np.sin(w)))))


def magnitude_peak_lag_deg(phase, signal, drive):
    """Lag of |signal| behind |drive| by circular cross-correlation, degrees of the drive period
    folded into (-90, 90]: for a curvature whose sign convention is arbitrary this says when its
    magnitude peaks relative to the pressure-gradient peaks."""
    a = np.abs(signal) - np.mean(np.abs(signal))
    b = np.abs(drive) - np.mean(np.abs(drive))
    corr = [np.dot(np.roll(a, -j), b) for j in range(len(a))]
    lag = 360.0 * int(np.argmax(corr)) / len(a)
    lag = (lag + 90.0) % 180.0 - 90.0
    return float(lag if lag > -90 else lag + 180)


def fall_over_rise(signal):
    """Time from the maximum down to the next zero crossing over the time from the previous upward
    zero crossing up to the maximum (periodic samples): < 1 means a rapid decrease after the peak."""
    n = len(signal)
    top = int(np.argmax(signal))
    fall = next((k for k in range(1, n) if signal[(top + k) % n] <= 0), n)
    rise = next((k for k in range(1, n) if signal[(top - k) % n] <= 0), n)
    return fall / rise


def stroke_asymmetry(signal):
    """max |s(t) + s(t + T/2)| / max |s| (0 = the two strokes mirror each other)."""
    half = len(signal) // 2
    peak = np.max(np.abs(signal))
    return float(np.max(np.abs(signal + np.roll(signal, -half))) / peak) if peak > 0 else 0.0


def shift_asymmetry(signal):
    """max |s(t) - s(t + T/2)| / max |s| for an even signal (MTS location, height)."""
    half = len(signal) // 2
    peak = np.max(np.abs(signal))
    return float(np.max(np.abs(signal - np.roll(signal, -half))) / peak) if peak > 0 else 0.0


def forward_stroke(c):
    """Samples of the forward stroke: tip deflection increasing (thesis: clockwise deflection)."""
    return np.gradient(c["tip_deflection_over_L"]) > 0


def deflection_amplitude(c):
    """Maximal tip deflection / L as half the peak-to-peak deflection of the recorded cycle: equal to
    max |d| when the strokes mirror each other, and free of the slowly decaying start-up offset of a
    run that stopped before it was periodic (max |d| would count that offset)."""
    d = c["tip_deflection_over_L"]
    return float(0.5 * (np.max(d) - np.min(d)))


def mts_time_at_base(c):
    return float(np.mean(c["mts_location_over_L"] <= 1e-9))


def mts_relocation_while_tas_rises(c):
    """Fraction of the samples with the MTS away from the base during which |TAS| increases."""
    away = c["mts_location_over_L"] > 1e-9
    rising = np.gradient(np.abs(c["tip_angular_speed_rad_per_T"])) > 0
    return float(np.mean(rising[away])) if away.any() else float("nan")


def deflection_at_tas_peak(c):
    """|tip deflection| / max |tip deflection| when |TAS| peaks (thesis: ~0, tip over the base)."""
    k = int(np.argmax(np.abs(c["tip_angular_speed_rad_per_T"])))
    return float(abs(c["tip_deflection_over_L"][k]) / np.max(np.abs(c["tip_deflection_over_L"])))


def stroke_heights(c):
    """Mean height over L in the forward and in the backward stroke."""
    fwd = forward_stroke(c)
    return float(np.mean(c["height_over_L"][fwd])), float(np.mean(c["height_over_L"][~fwd]))


def profile_curvature(x, z):
    """Signed curvature kappa L of a planar profile (x, z) sampled uniformly in s (units of L)."""
    ds = 1.0 / (len(x) - 1)
    dx, dz = np.gradient(x, ds), np.gradient(z, ds)
    ddx, ddz = np.gradient(dx, ds), np.gradient(dz, ds)
    return (dx * ddz - dz * ddx) / np.maximum((dx * dx + dz * dz) ** 1.5, 1e-12)


def stretch_state_of(kappa):
    """1 + sign changes of the curvature ignoring values below 5 % of its maximum (as the solver)."""
    peak = np.max(np.abs(kappa))
    signs = [np.sign(k) for k in kappa[:-1] if abs(k) >= 0.05 * peak]
    return 1 + sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def section_lag_deg(case, s_fraction):
    """Phase lag (degrees) of the x-position of node s = s_fraction L behind the drive, from the
    profile snapshots (profiles_per_period of them: coarse)."""
    if len(case.profiles) < 4:
        return float("nan")
    phases = np.array([p[0] for p in case.profiles])
    xs = np.array([p[1][int(round(s_fraction * (len(p[1]) - 1)))] for p in case.profiles])
    return fourier_lag_deg(phases, xs)


def max_out_of_plane(case):
    return float(max((np.max(np.abs(p[2])) for p in case.profiles), default=float("nan")))


def trajectory_opening(c):
    """Largest height difference between the forward and backward strokes at the same tip
    deflection, over L (0 = the two tip trajectories overlap). Uses the series' height
    (the highest node) as the vertical coordinate: the series has no tip z."""
    x, z = c["tip_deflection_over_L"], c["height_over_L"]
    fwd = forward_stroke(c)
    if fwd.sum() < 3 or (~fwd).sum() < 3:
        return float("nan")
    lo, hi = max(x[fwd].min(), x[~fwd].min()), min(x[fwd].max(), x[~fwd].max())
    grid = np.linspace(lo, hi, 50)
    zf = np.interp(grid, *sort_xy(x[fwd], z[fwd]))
    zb = np.interp(grid, *sort_xy(x[~fwd], z[~fwd]))
    return float(np.max(np.abs(zf - zb)))


def sort_xy(x, y):
    order = np.argsort(x)
    return x[order], y[order]


def osi_anchor_cells(osi):
    """The cilium base sits at lattice position (nx/2, ny/2) (solver/cilium/parameters.cpp), the
    cells of osi.csv at integer positions."""
    return osi["nx"] / 2.0, osi["ny"] / 2.0


def osi_front_vs_side(osi):
    """Mean OSI deficit (0.5 - OSI) in the cells in front of / behind the anchor (|dx| > |dy|)
    over that in the cells beside it (|dy| > |dx|): > 1 means the 'front and behind' regions
    are the more affected ones (thesis Fig. 4.12)."""
    cx, cy = osi_anchor_cells(osi)
    yy, xx = np.mgrid[0:osi["ny"], 0:osi["nx"]]
    dx, dy = np.abs(xx - cx), np.abs(yy - cy)
    deficit = 0.5 - osi["osi"]
    front, side = deficit[dx > dy], deficit[dy > dx]
    return float(np.mean(front) / np.mean(side)) if side.size and np.mean(side) > 0 else float("nan")


def osi_mirror_asymmetry(osi):
    """max |OSI(x) - OSI(mirrored x)| / max(0.5 - OSI): 0 for a map symmetric about the anchor."""
    field = osi["osi"]
    mirrored = np.roll(field[:, ::-1], 1, axis=1)  # x -> nx - x (periodic), about the base at nx/2
    scale = np.nanmax(0.5 - field)
    return float(np.nanmax(np.abs(field - mirrored)) / scale) if scale > 0 else 0.0


def osi_unevenness(osi):
    return float(np.nanstd(osi["osi"]))


def setup_rows(cmp, case, section, expected):
    """The case's resolved scene against the thesis's setup numbers: [(quantity, scene key, thesis, note)]."""
    for quantity, key, thesis, note in expected:
        value = case.param(key)
        # Inputs are listed for the record but not counted as agreement (no verdict).
        cmp.add(quantity, case.name, thesis, value, f"input ({key}); {note}".rstrip("; "), section, None)


# ---------------------------------------------------------------- fits


def fit_saturating_exponential(x, y):
    """y = a - b c^x (eq. 106) by least squares: a, b linear for fixed c; c by a scan of
    log c then a golden-section refinement. Returns (a, b, c, rms)."""
    x, y = np.asarray(x, float), np.asarray(y, float)

    def solve(log_c):
        basis = np.column_stack([np.ones_like(x), -np.exp(log_c * x)])
        coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
        return coef, float(np.sqrt(np.mean((basis @ coef - y) ** 2)))

    grid = np.linspace(-40.0, -0.01, 4000)
    errors = [solve(g)[1] for g in grid]
    k = int(np.argmin(errors))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    ratio = (math.sqrt(5) - 1) / 2
    for _ in range(80):
        m1, m2 = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        if solve(m1)[1] < solve(m2)[1]:
            hi = m2
        else:
            lo = m1
    log_c = 0.5 * (lo + hi)
    (a, b), rms = solve(log_c)
    return float(a), float(b), float(math.exp(log_c)), rms


def fit_polynomial(x, y, degree):
    """Least-squares polynomial, coefficients lowest power first (as eq. 107 is printed),
    and the rms residual; the degree is lowered when there are too few points."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    degree = min(degree, len(x) - 1)
    basis = np.vander(x, degree + 1, increasing=True)
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return coef, float(np.sqrt(np.mean((basis @ coef - y) ** 2)))


def ratio(a, b):
    """a / b, NaN where b is zero or not finite (a degenerate sweep must not stop the report)."""
    a, b = float(a), float(b)
    return a / b if math.isfinite(b) and b != 0 else float("nan")


def trend(values):
    """The direction of a sweep's values in parameter order."""
    d = np.diff(values)
    if np.all(d > 0):
        return "increasing"
    if np.all(d < 0):
        return "decreasing"
    if np.all(d == 0):
        return "constant"
    return "non-decreasing" if np.all(d >= 0) else "non-increasing" if np.all(d <= 0) else "non-monotonic"


def linearity_r2(x, y):
    if len(x) < 3:
        return float("nan")
    coef = np.polyfit(x, y, 1)
    residual = np.asarray(y) - np.polyval(coef, x)
    total = np.sum((np.asarray(y) - np.mean(y)) ** 2)
    return float(1 - np.sum(residual ** 2) / total) if total > 0 else float("nan")


# ---------------------------------------------------------------- the comparison table


class Comparison:
    """Rows quantity,case,thesis_value,reproduced_value,rel_diff,profile,note."""

    COLUMNS = ["quantity", "case", "thesis_value", "reproduced_value", "rel_diff", "profile", "note"]

    def __init__(self, profile):
        self.profile, self.rows = profile, []

    def add(self, quantity, case, thesis, reproduced, note="", section="", check=None):
        """check: how the verdict is made when a relative difference does not apply:
        ("lower",) reproduced >= thesis (a 'more than' bound), ("abs", tol) |reproduced - thesis| <= tol,
        ("<", x) / (">", x) a qualitative claim turned into a threshold, ("==", word) a trend word."""
        rel = ""
        if _finite(thesis) and _finite(reproduced) and thesis != 0:
            rel = (reproduced - thesis) / abs(thesis)
        if check:
            note = f"{note} [verdict: {_check_text(check)}]"
        self.rows.append({"quantity": quantity, "case": case, "thesis_value": _fmt(thesis),
                          "reproduced_value": _fmt(reproduced), "rel_diff": _fmt(rel),
                          "profile": self.profile, "note": note, "section": section,
                          "check": check, "raw": reproduced, "thesis": thesis})

    def write(self, path):
        with open(path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=self.COLUMNS, extrasaction="ignore")
            writer.writeheader()
            writer.writerows(self.rows)
        print("wrote", path, f"({len(self.rows)} rows)")


def _finite(v):
    return isinstance(v, (int, float, np.floating)) and math.isfinite(v)


def _fmt(v):
    if isinstance(v, str):
        return v
    if v is None or not _finite(v):
        return "" if v is None or (isinstance(v, float) and math.isnan(v)) else str(v)
    return f"{float(v):.6g}"


def verdict(row, tolerance=0.25):
    """'agrees' / 'differs' by the row's check, else within `tolerance` relative difference;
    '-' when there is nothing to compare with."""
    check, value, thesis = row.get("check"), row.get("raw"), row.get("thesis")
    if check and (_finite(value) or isinstance(value, str)):
        kind = check[0]
        if kind == "lower":
            ok = value >= thesis
        elif kind == "rel":
            ok = row["rel_diff"] != "" and abs(float(row["rel_diff"])) <= check[1]
        elif kind == "abs":
            ok = abs(value - (thesis or 0.0)) <= check[1]
        elif kind == "<":
            ok = value < check[1]
        elif kind == ">":
            ok = value > check[1]
        else:
            ok = value == check[1]
        return "agrees" if ok else "differs"
    if row["rel_diff"] == "":
        return "-"
    return "agrees" if abs(float(row["rel_diff"])) <= tolerance else "differs"


def _check_text(check):
    kind = check[0]
    if kind == "lower":
        return ">= the thesis bound"
    if kind == "abs":
        return f"within {check[1]} of the thesis (or 0)"
    if kind == "rel":
        return f"relative difference within {check[1]:g}"
    return f"{kind} {check[1]}"


# ---------------------------------------------------------------- the report


def markdown_table(rows):
    """rows: the in-memory rows of Comparison (the same values comparison.csv holds)."""
    head = "| quantity | case | thesis | reproduced | rel. diff | verdict | note |\n|---|---|---|---|---|---|---|\n"
    body = "".join(f"| {r['quantity']} | {r['case']} | {r['thesis_value']} | {r['reproduced_value']} | "
                   f"{_pct(r['rel_diff'])} | {verdict(r)} | {r['note'].replace('|', chr(92) + '|')} |\n" for r in rows)
    return head + body


def _pct(rel):
    return "" if rel == "" else f"{100 * float(rel):+.0f} %"


def cost_section(cases):
    """Wall time of each case, of the sweep, and the cost of the thesis profile (60 cells per L):
    cells ~ N^3 and steps per period ~ N^2 at fixed tau, so a period costs (60/N)^5 more."""
    lines = ["| case | cells | steps/period | periods | periodic | cell updates | threads | wall s | updates/s/thread |",
             "|---|---|---|---|---|---|---|---|---|"]
    total_wall, total_thesis_updates, rates = 0.0, 0.0, []
    for case in cases.values():
        cells, steps, periods = case.value("cells"), case.value("steps_per_period"), case.value("periods")
        threads = float(case.run.get("threads", 1) or 1)
        updates = cells * steps * periods
        wall = case.wall_seconds
        rate = updates / (wall * threads) if wall > 0 else float("nan")
        if math.isfinite(wall):
            total_wall += wall
        if math.isfinite(rate):
            rates.append(rate)
        n = case.value("cells_per_length", 10)
        scale = THESIS_CELLS_PER_LENGTH / n
        total_thesis_updates += cells * scale ** 3 * steps * scale ** 2 * max(periods, 3)
        lines.append(f"| {case.name} | {cells:.0f} | {steps:.0f} | {periods:.0f} | {case.value('periodic'):.0f} | "
                     f"{updates:.3g} | {threads:.0f} | {wall:.0f} | {rate:.3g} |")
    rate = float(np.median(rates)) if rates else float("nan")
    thesis_seconds = total_thesis_updates / rate if rate > 0 else float("nan")
    n = float(np.median([c.value("cells_per_length", 10) for c in cases.values()])) if cases else 10.0
    text = "\n".join(lines) + "\n\n"
    text += (f"Sum of wall_seconds over the {len(cases)} finished cases: **{total_wall:.0f} s = {total_wall / 3600:.2f} h** "
             f"(the sweep runs every case on one thread, JOBS cases at a time){elapsed_text(cases)}.\n\n")
    text += (f"Thesis profile (60 cells per L): cells scale as N^3 and steps per period as N^2 at fixed tau, "
             f"so one period costs (60/N)^5 = {(THESIS_CELLS_PER_LENGTH / n) ** 5:.0f} times the N = {n:.0f} one. With the "
             f"same number of periods (at least 3) the finished cases need {total_thesis_updates:.3g} cell updates; at "
             f"the measured median {rate:.3g} cell updates per second per thread that is {thesis_seconds:.3g} s = "
             f"{thesis_seconds / 86400:.1f} core-days, about {thesis_seconds / 86400 / max(len(cases), 1):.1f} core-days per "
             f"case (the IB part grows only ~N^2 per period, so this is dominated by the fluid; the cells-per-second "
             f"rate of a 60-cell box may differ from the tiny N = {n:.0f} boxes).\n")
    return text


def elapsed_text(cases):
    """First start to last end of the finished cases (run.json), when they have the times."""
    from datetime import datetime
    starts, ends = [], []
    for case in cases.values():
        try:
            starts.append(datetime.strptime(case.run["start_time"], "%Y-%m-%dT%H:%M:%S%z"))
            ends.append(datetime.strptime(case.run["end_time"], "%Y-%m-%dT%H:%M:%S%z"))
        except (KeyError, ValueError, TypeError):
            continue
    if not starts:
        return ""
    span = (max(ends) - min(starts)).total_seconds()
    return f"; from the first start to the last end of these cases (run.json): {span:.0f} s = {span / 3600:.2f} h elapsed"


def write_report(cmp, csv_path, report_path, cases, missing, results_dir, script, title, facts, extra=""):
    """The markdown report, regenerated from comparison.csv (the verdict checks of each row come
    from the in-memory table that wrote it, row by row)."""
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(cmp.rows):
        raise RuntimeError(f"{csv_path}: {len(rows)} rows, the table has {len(cmp.rows)}")
    for row, mem in zip(rows, cmp.rows):
        row.update({k: mem[k] for k in ("section", "check", "raw", "thesis")})
    inputs = [r for r in rows if r["section"].startswith("Setup") and verdict(r) != "-"]
    judged = [r for r in rows if verdict(r) != "-" and not r["section"].startswith("Setup")]
    agree = [r for r in judged if verdict(r) == "agrees"]
    differ = [r for r in judged if verdict(r) == "differs"]
    input_text = (f"Inputs (the Setup table): {sum(verdict(r) == 'agrees' for r in inputs)} of {len(inputs)} match the thesis; "
                  "different: " + (", ".join(f"{r['quantity']} ({r['case']}: {r['reproduced_value']} vs {r['thesis_value']})"
                                           for r in inputs if verdict(r) == "differs") or "none") + ".\n")
    # Paths as seen from the repository root, where `make` runs.
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    shown_results, shown_report = (os.path.relpath(os.path.abspath(p), root) for p in (results_dir, report_path))
    text = [f"# {title}\n",
            f"Regenerated by `/usr/bin/python3 paper-figures/{script} {shown_results} {shown_report}` from "
            f"`{os.path.join(shown_results, 'comparison.csv')}` (profile **{cmp.profile}**, {len(cases)} finished cases). "
            f"Figures (PNG and PDF): `{os.path.join(shown_results, 'figures')}/`.\n",
            missing_section(missing), periodicity_text(cases), facts,
            f"## Overview\n\n{len(rows)} rows. Results: {len(judged)} can be judged (a thesis number within 25 %, a bound, "
            f"or a qualitative claim turned into a threshold): **{len(agree)} agree, {len(differ)} differ**; the rest "
            f"are measured numbers the thesis states no number or claim for.\n",
            input_text,
            "Agreeing results: " + (", ".join(f"{r['quantity']} ({r['case']})" for r in agree) or "none") + ".\n",
            "Differing results: " + (", ".join(f"{r['quantity']} ({r['case']}: {r['reproduced_value']} vs thesis "
                                       f"{r['thesis_value'] or r['note'].split('[verdict: ')[-1].rstrip(']')})" for r in differ) or "none") + ".\n",
            extra]
    for section in dict.fromkeys(r["section"] for r in rows):
        text.append(f"## {section}\n\n" + markdown_table([r for r in rows if r["section"] == section]))
    text.append("## Wall time and cost\n\n" + cost_section(cases))
    text.append(figure_index(os.path.join(results_dir, "figures"), os.path.join(shown_results, "figures")))
    os.makedirs(os.path.dirname(os.path.abspath(report_path)), exist_ok=True)
    with open(report_path, "w") as f:
        f.write("\n".join(text))
    print("wrote", report_path)


def figure_index(folder, shown=None):
    """The figure list of a report; `shown`: the folder's name in the text (default: folder)."""
    names = sorted(f[:-4] for f in os.listdir(folder) if f.endswith(".png")) if os.path.isdir(folder) else []
    if not names:
        return "## Figures\n\nNone (no finished case).\n"
    return ("## Figures\n\nIn `" + (shown or folder) + "/` (PNG and PDF; the name starts with the thesis figure number): "
            + ", ".join(f"`{n}`" for n in names) + ".\n")


def missing_section(missing):
    if not missing:
        return "All cases of the case list are finished.\n"
    return "Missing (not finished or unreadable, skipped): " + ", ".join(missing) + ".\n"


# ---------------------------------------------------------------- figures


def clear_figures(folder, prefix):
    """Remove this script's earlier figures (prefix*.png/pdf) so that a renamed or no longer drawn
    figure does not linger beside the new ones."""
    if os.path.isdir(folder):
        for f in os.listdir(folder):
            if f.startswith(prefix) and f.endswith((".png", ".pdf")):
                os.remove(os.path.join(folder, f))


def draw_superposition(ax, case, title=None, scale=1.0):
    """Profiles of the recorded cycle: forward stroke (tip deflection increasing) red, backward
    blue, and the tip trajectory of the snapshots (black)."""
    c = case.cycle
    shots = case.profiles
    if not shots:
        ax.text(0.5, 0.5, "no profiles", transform=ax.transAxes, ha="center")
        return
    for phase, x, _, z in shots:
        rising = np.interp(phase, c["phase"], np.gradient(c["tip_deflection_over_L"]), period=1.0) > 0
        ax.plot(x * scale, z * scale, color="tab:red" if rising else "tab:blue", lw=1.0)
    order = np.argsort([p[0] for p in shots])
    tips = np.array([(shots[k][1][-1], shots[k][3][-1]) for k in order]) * scale
    closed = np.vstack([tips, tips[:1]])
    ax.plot(closed[:, 0], closed[:, 1], "k.--", lw=0.8, ms=4)
    ax.plot([], [], color="tab:red", label="forward stroke")
    ax.plot([], [], color="tab:blue", label="backward stroke")
    ax.plot([], [], "k.--", label="tip trajectory")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x / L")
    ax.set_ylabel("z / L")
    if title:
        ax.set_title(title, fontsize=9)


def superposition_grid(cases, labels, out_dir, name, suptitle):
    if not cases:
        return
    n = len(cases)
    fig, axes = plt.subplots(1, n, figsize=(3.0 * n, 2.3), squeeze=False)
    for ax, case, label in zip(axes[0], cases, labels):
        draw_superposition(ax, case, label)
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-0.05, 1.05)
    handles, names = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, names, fontsize=7, loc="lower center", ncol=3, bbox_to_anchor=(0.5, -0.12))
    fig.suptitle(suptitle, fontsize=10)
    save(fig, out_dir, name)


def time_series(ax, cases, labels, column, ylabel, drive=False):
    for case, label in zip(cases, labels):
        c = case.cycle
        ax.plot(c["phase"], c[column], label=label, lw=1.2)
    if drive and cases:
        c = cases[0].cycle
        ax.plot(c["phase"], c["drive_over_A"], "k--", lw=0.9, label="dp/dx / A")
    ax.set_xlabel("t / T (recorded cycle)")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0, 1)
    ax.legend(fontsize=7)


def family_figure(cases, labels, panels, out_dir, name, suptitle):
    """panels: [(column, ylabel, with_drive, panel_title)] -> one subplot per panel."""
    if not cases:
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(4.3 * len(panels), 3.2), squeeze=False)
    for ax, (column, ylabel, drive, title) in zip(axes[0], panels):
        time_series(ax, cases, labels, column, ylabel, drive)
        ax.set_title(title, fontsize=9)
    fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout()
    save(fig, out_dir, name)


def wss_axes(ax, cases, labels):
    for k, (case, label) in enumerate(zip(cases, labels)):
        c = case.cycle
        colour = f"C{k}"
        ax.plot(c["phase"], c["wss_mean_Pa"], color=colour, lw=1.2, label=f"{label} with cilia")
        if np.isfinite(c["wss_mean_reference_Pa"]).any():
            ax.plot(c["phase"], c["wss_mean_reference_Pa"], color=colour, lw=0.9, ls="--",
                    label=f"{label} without cilia")
    ax.set_xlabel("t / T (recorded cycle)")
    ax.set_ylabel("average WSS [Pa]")
    ax.set_xlim(0, 1)
    ax.legend(fontsize=6)


def osi_axes(ax, case, title, vmin=None, field="osi"):
    """A bottom-wall map of osi.csv (field = osi, or mean_wss_magnitude_Pa / mean_wss_x_Pa), base at 0."""
    osi = case.osi
    if osi is None:
        ax.text(0.5, 0.5, "no osi.csv", transform=ax.transAxes, ha="center")
        return None
    h = osi["cell_over_L"]
    cx, cy = osi_anchor_cells(osi)
    extent = [(-0.5 - cx) * h, (osi["nx"] - 0.5 - cx) * h, (-0.5 - cy) * h, (osi["ny"] - 0.5 - cy) * h]
    values = osi[field]
    vmax = 0.5 if field == "osi" else np.nanmax(values)
    image = ax.imshow(values, origin="lower", extent=extent, cmap="viridis",
                      vmin=vmin if vmin is not None else np.nanmin(values), vmax=vmax)
    ax.plot(0, 0, "r+", ms=6)
    ax.set_xlabel("x / L (flow: x)")
    ax.set_ylabel("y / L")
    ax.set_title(title, fontsize=9)
    return image


def osi_grid(cases, labels, out_dir, name, suptitle):
    """OSI maps side by side on one colour scale, each panel as wide as its box (same x/L scale)."""
    cases_labels = [(c, l) for c, l in zip(cases, labels) if c.osi is not None]
    if not cases_labels:
        return
    vmin = min(np.nanmin(c.osi["osi"]) for c, _ in cases_labels)
    widths = [c.osi["nx"] * c.osi["cell_over_L"] for c, _ in cases_labels]
    height = max(c.osi["ny"] * c.osi["cell_over_L"] for c, _ in cases_labels)
    fig, axes = plt.subplots(1, len(cases_labels), figsize=(1.6 * sum(widths) + 1.5, 1.6 * height + 1.2), squeeze=False,
                             gridspec_kw={"width_ratios": widths})
    image = None
    for k, (ax, (case, label)) in enumerate(zip(axes[0], cases_labels)):
        image = osi_axes(ax, case, label, vmin) or image
        if k:
            ax.set_ylabel("")
    fig.colorbar(image, ax=list(axes[0]), label="OSI", shrink=0.8)
    fig.suptitle(suptitle, fontsize=10)
    save(fig, out_dir, name)


def scalar_axes(ax, x, y, xlabel, ylabel, label="reproduced (this work)"):
    ax.plot(x, y, "o-", label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)


def flow_slices(case):
    """The recorded cycle's flow snapshots (fields/flow_<j>.vti and cilium_<j>.vtp, written by
    the study) cut on the x-z plane through the cilium's base (y = ny/2):
    [{'phase', 'u' (nz, nx, 3), 'q' (nz, nx), 'cilium' (points, 3)}], [] without them."""
    import glob

    files = glob.glob(os.path.join(case.folder, "fields", "flow_*.vti"))
    files.sort(key=lambda f: int(f.rsplit("_", 1)[1].split(".")[0]))
    slices = []
    for j, path in enumerate(files):
        field = figure_io.read_vtk(path)
        nx, ny, nz = (field["extent"][2 * a + 1] + 1 for a in range(3))
        cilium = figure_io.read_vtk(path.replace("flow_", "cilium_").replace(".vti", ".vtp"))["Points"]
        slices.append({"phase": j / len(files), "u": field["velocity"].reshape(nz, ny, nx, 3)[:, ny // 2],
                       "q": field["Q"].reshape(nz, ny, nx)[:, ny // 2], "cilium": cilium})
    return slices


def flow_grid(members, labels, background, out, name, title):
    """One row per case, one column per recorded phase: streamlines of (u_x, u_z) over
    `background` ('Q': the Q-criterion on one colour scale for the whole figure; 'u': u_x
    scaled by its largest magnitude in that snapshot, as the thesis's Fig. 5.6), and the
    cilium. Draws nothing when no case has snapshots."""
    rows = [(m, lab, flow_slices(m)) for m, lab in zip(members, labels)]
    rows = [r for r in rows if r[2]]
    if not rows:
        return
    columns = max(len(r[2]) for r in rows)
    limit = max(np.abs(s["q"]).max() for r in rows for s in r[2]) if background == "Q" else 1.0
    fig, axes = plt.subplots(len(rows), columns, figsize=(3.0 * columns, 2.9 * len(rows)), squeeze=False)
    for axes_row, (_, lab, slices) in zip(axes, rows):
        for ax, s in zip(axes_row, slices):
            nz, nx = s["q"].shape
            if background == "Q":
                values, cmap, low = s["q"], "RdBu_r", -limit
            else:
                values, cmap, low = s["u"][:, :, 0] / (np.abs(s["u"][:, :, 0]).max() or 1.0), "viridis", -1.0
            image = ax.imshow(values, origin="lower", cmap=cmap, vmin=low, vmax=limit, extent=(0, nx - 1, 0, nz - 1))
            ax.streamplot(np.arange(nx), np.arange(nz), s["u"][:, :, 0], s["u"][:, :, 2], color="k",
                          linewidth=0.5, density=0.8, arrowsize=0.6)
            ax.plot(s["cilium"][:, 0], s["cilium"][:, 2], "g", lw=2.5)
            ax.set_xlim(0, nx - 1)
            ax.set_title(f"{lab}, t/T = {s['phase']:g}", fontsize=8)
            ax.set_aspect("equal")
        axes_row[0].set_ylabel("z [cells]")
    for ax in axes[-1]:
        ax.set_xlabel("x [cells]")
    label = "Q [1/step^2] (red: rotation dominates)" if background == "Q" else "u_x / max |u_x|"
    fig.colorbar(image, ax=axes.ravel().tolist(), label=label, shrink=0.8)
    fig.suptitle(title, fontsize=10)
    save(fig, out, name)
