"""Thesis chapter 6 (a circulating tumour cell, CTC, adhering in a curved microvessel):
figures, comparison table and report from the run folders of reproductions/chapter6/cases.txt.

usage: /usr/bin/python3 paper-figures/chapter6.py OUT REPORT
  OUT     a results folder, e.g. results/chapter6/quick, holding one folder per run named
          <case>_s<seed> (reproductions/sweep.sh with reproductions/chapter6/sweep.conf), each
          written by solver/ctc/transit_writers.cpp: series.csv, bond_events.csv, bond_histogram.csv,
          summary.csv, scene.ini, membrane.pvd
  REPORT  the markdown report to (over)write, e.g. reproductions/chapter6/REPORT.md
Writes OUT/figures/*.{png,pdf}, OUT/comparison.csv and REPORT. Any subset of the runs may be
there (the sweep is resumable): missing cases become 'n/a (not run)' rows and empty panels.
Runs OUT lacks are read from the committed archive reproductions/chapter6/runs/<profile of OUT>
(paper-figures/archive_ctc_runs.py, make archive-chapter6), marked "from archive" in the report.
This file draws the figures; ctc_runs.py reads the runs, ctc_compare.py builds the comparison
table, ctc_report.py writes the report.
"""
import os
import sys
import traceback

import numpy as np

from figure_io import save
import matplotlib.pyplot as plt  # noqa: E402  (figure_io selected the Agg backend)
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
from ctc_runs import (failed_runs, ARCHIVE_ROOT, COLOURS, HOTSPOT_BIN, LABELS, SPEED_BIN, bond_probability, case_names,
    centreline_length, draw_vessel, ended, find_runs, formation_clusters, period, segments, speed_profile,
    vessel_layout, with_series)
from ctc_compare import comparison_rows, write_comparison
from ctc_report import write_report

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
    if len(numbers) <= 15:  # every bond number labelled; more would overlap
        ax.set_xticks(numbers)
    else:
        ax.xaxis.set_major_locator(MaxNLocator(nbins=12, integer=True))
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


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    out, report = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    profile = os.path.basename(os.path.normpath(out))
    cases = case_names()
    if profile == "smoke":  # the smoke profile runs the first case only (reproduce_sweep.sh)
        cases = cases[:1]
    groups = find_runs(out, case_names(), os.path.join(ARCHIVE_ROOT, profile))
    groups = {c: runs for c, runs in groups.items() if c in cases or runs}
    rows = comparison_rows(groups, failed_runs(out))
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

