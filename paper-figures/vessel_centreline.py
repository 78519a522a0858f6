"""The microvessels of thesis chapter 6 (Fig. 6.1 is missing in the thesis;
reproductions/INTERPRETATIONS.md, "Vessel: centreline of Fig. 6.1"): the
centreline and the tube walls in the centreline plane (front view, y-z), one panel per CSV.

The CSVs come from biofsi::geometry::write_centreline_csv (solver/geometry/centreline_csv.hpp);
the geometry unit test writes the curved and straight vessels to
$TMPDIR/biofsi_vessel_centreline/{curved,straight}.csv:
    build-*/tests/biofsi_tests_geometry --gtest_filter='CentrelineCsv*'
Run with
    /usr/bin/python3 paper-figures/vessel_centreline.py CSV [CSV ...] [--out DIR]
It writes DIR/vessel_centreline.{png,pdf} (default DIR: results/figures).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_centreline(path):
    # The first line is the '# source:' comment, the second the column names.
    return np.genfromtxt(path, delimiter=",", names=True, skip_header=1)


def draw(ax, data, title):
    y, z = data["y"], data["z"]
    radius = data["radius"][0]
    for sign in (1.0, -1.0):
        ax.plot(y + sign * radius * data["ny"], z + sign * radius * data["nz"], "k-", lw=1.2)
    ax.plot(y, z, "k--", lw=0.7, label="centreline")
    bends = data["curvature"] > 0
    ax.plot(np.where(bends, y, np.nan), np.where(bends, z, np.nan), color="tab:red", lw=1.5,
            label="bends (centreline)")
    ax.plot([0.0], [0.0], "ko", ms=3)
    ax.annotate("O", (0.0, 0.0), textcoords="offset points", xytext=(-10, -10))
    length = data["s"][-1]
    ax.set_title(f"{title}: centreline length {length:.2f}, period {y[-1] - y[0]:.2f}",
                 fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel("y")
    ax.set_ylabel("z")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+", help="centreline CSV(s) from write_centreline_csv")
    parser.add_argument("--out", default="results/figures")
    args = parser.parse_args()
    fig, axes = plt.subplots(len(args.csv), 1, figsize=(7.0, 2.6 * len(args.csv)), squeeze=False)
    for ax, path in zip(axes[:, 0], args.csv):
        draw(ax, read_centreline(path), os.path.splitext(os.path.basename(path))[0])
    axes[0, 0].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    os.makedirs(args.out, exist_ok=True)
    for ext in ("png", "pdf"):
        path = os.path.join(args.out, f"vessel_centreline.{ext}")
        fig.savefig(path, dpi=200, bbox_inches="tight")
        print("wrote", path)


if __name__ == "__main__":
    main()
