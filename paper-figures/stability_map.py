"""Stability map of `make stress`: where biofsi's lattice
Boltzmann fluid stays stable over tau, Mach number and collision model, and how
accurate it is there.

Usage: /usr/bin/python3 paper-figures/stability_map.py results/stress/stability.csv
Reads the CSV written by validation/stress/biofsi_stress (columns flow,
collision, tau, mach, status, failed_step, error, wall_seconds, ...) and writes
stability_map.png and stability_map.pdf next to it: one panel per flow x
collision model, tau - 1/2 (log) against Mach (log), stable points coloured by
log10(error) (framed red where the error is >= 0.1),
unstable points as red crosses.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FLOW_TITLES = {
    "channel": "forced channel, H = 16\nerror: L2(u - parabola) / L2(parabola)",
    "shear_wave": "shear wave, N = 32\nerror: |A - U exp(-nu k^2 t)| / (U exp(-nu k^2 t))",
}
MODEL_TITLES = {"bgk": "BGK", "mrt": "MRT, thesis rates", "mrt_magic": "MRT, magic $\\Lambda$ = 3/16"}
ERROR_FLOOR = 1e-12  # a round-off-exact point still gets a colour
# Stable points with an error of 10 % or more get a red frame: bounded (so
# find_instability finds nothing) but not usable - a saturated instability
# (magic MRT next to tau = 1/2) or a large discretisation error (the BGK
# bounce-back slip at large tau). The colour alone does not make them stand out.
WRONG_ERROR = 0.1


def read_rows(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def ordered(values, preferred):
    return [v for v in preferred if v in values] + sorted(v for v in values if v not in preferred)


def log_error(row):
    return math.log10(max(float(row["error"]), ERROR_FLOOR))


def draw_panel(axis, rows, norm, colour_map):
    stable = [r for r in rows if r["status"] == "stable" and math.isfinite(float(r["error"]))]
    unstable = [r for r in rows if r["status"] == "unstable"]
    broken = [r for r in rows if r["status"] not in ("stable", "unstable")]
    if stable:
        axis.scatter([float(r["tau"]) - 0.5 for r in stable], [float(r["mach"]) for r in stable],
                     c=[log_error(r) for r in stable], cmap=colour_map, norm=norm,
                     marker="s", s=50, edgecolors=["red" if float(r["error"]) >= WRONG_ERROR
                                                   else "k" for r in stable],
                     linewidths=[1.5 if float(r["error"]) >= WRONG_ERROR else 0.3
                                 for r in stable], zorder=3)
    if unstable:
        axis.scatter([float(r["tau"]) - 0.5 for r in unstable],
                     [float(r["mach"]) for r in unstable],
                     marker="x", s=50, color="red", linewidths=1.8, zorder=3)
    if broken:
        axis.scatter([float(r["tau"]) - 0.5 for r in broken], [float(r["mach"]) for r in broken],
                     marker="o", s=60, facecolors="none", edgecolors="grey", zorder=3)
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.grid(True, which="major", linewidth=0.3, alpha=0.5)
    taus = sorted({float(r["tau"]) for r in rows})
    machs = sorted({float(r["mach"]) for r in rows})
    axis.set_xticks([t - 0.5 for t in taus], minor=False)
    axis.set_xticklabels([f"{t:g}" for t in taus], rotation=60, fontsize=7)
    axis.set_yticks(machs, minor=False)
    axis.set_yticklabels([f"{m:g}" for m in machs], fontsize=7)
    axis.minorticks_off()
    pad_axis(axis.set_xlim, [t - 0.5 for t in taus])
    pad_axis(axis.set_ylim, machs)
    return f"{len(stable)} stable, {len(unstable)} unstable"


def pad_axis(set_limits, values, fraction=0.08):
    """Log-axis limits a little outside the data, so no marker sits on the frame."""
    low, high = math.log10(min(values)), math.log10(max(values))
    margin = fraction * max(high - low, 1.0)
    set_limits(10 ** (low - margin), 10 ** (high + margin))


def main(csv_path):
    rows = read_rows(csv_path)
    if not rows:
        sys.exit(f"stability_map.py: {csv_path} has no rows")
    flows = ordered({r["flow"] for r in rows}, ["channel", "shear_wave"])
    models = ordered({r["collision"] for r in rows}, ["bgk", "mrt", "mrt_magic"])
    errors = [log_error(r) for r in rows
              if r["status"] == "stable" and math.isfinite(float(r["error"]))]
    norm = Normalize(vmin=math.floor(min(errors, default=-6)), vmax=math.ceil(max(errors, default=0)))
    colour_map = plt.get_cmap("viridis")

    figure, axes = plt.subplots(len(flows), len(models), figsize=(4.2 * len(models), 3.9 * len(flows)),
                                squeeze=False, sharex=True, sharey=True)
    for i, flow in enumerate(flows):
        for j, model in enumerate(models):
            axis = axes[i][j]
            counts = draw_panel(axis, [r for r in rows
                                       if r["flow"] == flow and r["collision"] == model],
                                norm, colour_map)
            axis.set_title(f"{MODEL_TITLES.get(model, model)}  ({counts})", fontsize=9)
            if j == 0:
                axis.set_ylabel(f"{FLOW_TITLES.get(flow, flow)}\n\nMach  u$_{{max}}$ / c$_s$",
                                fontsize=8)
            if i == len(flows) - 1:
                axis.set_xlabel("tau  (axis: tau - 1/2, log)", fontsize=8)
            axis.tick_params(labelbottom=True)
    figure.subplots_adjust(left=0.12, right=0.86, bottom=0.1, top=0.87, wspace=0.12, hspace=0.35)
    colour_axis = figure.add_axes([0.88, 0.1, 0.018, 0.77])
    bar = figure.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=colour_map), cax=colour_axis)
    bar.set_label("log10(relative error), stable points")
    legend = [Line2D([], [], marker="s", linestyle="", markerfacecolor=colour_map(0.6),
                     markeredgecolor="k", label="stable (colour: error)"),
              Line2D([], [], marker="s", linestyle="", markerfacecolor=colour_map(0.95),
                     markeredgecolor="red", markeredgewidth=1.5,
                     label=f"stable, error >= {WRONG_ERROR:g}"),
              Line2D([], [], marker="x", linestyle="", color="red", markeredgewidth=1.8,
                     label="unstable (find_instability)")]
    figure.legend(handles=legend, loc="upper center", bbox_to_anchor=(0.5, 0.955), ncol=3,
                  fontsize=8, frameon=False)
    figure.suptitle("biofsi D3Q19 stability map (make stress)", y=0.99, fontsize=10)
    out_dir = os.path.dirname(os.path.abspath(csv_path))
    for extension in ("png", "pdf"):
        figure.savefig(os.path.join(out_dir, f"stability_map.{extension}"), dpi=150)
    unstable = sum(r["status"] == "unstable" for r in rows)
    print(f"stability_map.py: wrote {out_dir}/stability_map.png and .pdf "
          f"({len(rows)} points, {unstable} unstable)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: stability_map.py results/stress/stability.csv")
    main(sys.argv[1])
