#!/usr/bin/env python3
"""Error against wall time for the validation rows that have both
(results/validation/summary.csv -> results/validation/error_vs_time.png/.pdf), one panel per
case family: a case's rows in one unit (relative errors; errors in degrees on a panel of their
own), so no panel puts quantities side by side that cannot be compared. Within a panel a series
is one quantity over its resolution series (the quantity with its " H=", " N=", " D=" tag
removed); series differ in colour or marker, and the legend sits beside the axes."""
import csv
import math
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RESOLUTION_TAG = re.compile(r"\s+(H|N|D|n|dx)\s*=\s*[0-9.]+")
COLOURS = plt.get_cmap("tab10").colors
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]


def family(case, quantity):
    """(panel, series): the panel is the case, split by unit; the series drops the resolution."""
    panel = f"{case}: errors in degrees" if "deg" in quantity else case
    return panel, RESOLUTION_TAG.sub("", quantity).strip()


def read_series(path):
    panels = defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            try:
                err, wall = float(row["error"]), float(row["wall_seconds"])
            except (ValueError, TypeError, KeyError):
                continue
            if not (err > 0 and wall > 0 and math.isfinite(err)):
                continue
            panel, series = family(row["case"], row["quantity"])
            panels[panel][series].append((wall, err))
    return panels


def style(index):
    """A distinct (colour, marker) pair for every series of a panel."""
    return COLOURS[index % len(COLOURS)], MARKERS[(index // len(COLOURS)) % len(MARKERS)]


def main(path):
    panels = read_series(path)
    if not panels:
        print("no rows with error and wall time")
        return
    names = sorted(panels)
    cols = 2
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(15, 3.2 * rows), squeeze=False)
    for axis, name in zip(axes.flat, names):
        for i, (series, pts) in enumerate(sorted(panels[name].items())):
            pts.sort()
            colour, marker = style(i)
            axis.loglog([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=colour, ms=4,
                        lw=1, label=series)
        axis.set_title(name, fontsize=9)
        axis.set_xlabel("wall time [s]", fontsize=8)
        axis.set_ylabel("error [deg]" if name.endswith("degrees") else "error (as tabled)", fontsize=8)
        axis.tick_params(labelsize=7)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=5.5, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    for axis in list(axes.flat)[len(names):]:
        axis.set_visible(False)
    fig.suptitle("biofsi validation: error against run time, one panel per case family", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    fig.subplots_adjust(wspace=1.1)
    out = os.path.join(os.path.dirname(path), "error_vs_time")
    fig.savefig(out + ".png", dpi=130)
    fig.savefig(out + ".pdf")
    print(f"figure: {out}.png")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/validation/summary.csv")
