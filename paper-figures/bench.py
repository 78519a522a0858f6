"""Bar chart of `make bench`: MLUPS per LBM kernel, biofsi against Palabos, with
the memory roofline (the performance model that validation/bench/run.sh prints).

Usage: /usr/bin/python3 paper-figures/bench.py OUT_DIR
Reads OUT_DIR/lbm.csv (code,kernel,precision,cells,threads,mlups,roofline_fraction)
and OUT_DIR/stream.csv (kernel,threads,gbs) written by validation/bench/run.sh;
writes OUT_DIR/lbm.png and OUT_DIR/lbm.pdf, one panel per box size.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BYTES_PER_UPDATE = 304  # D3Q19 double, in place: 19 doubles read + 19 written


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def roofline_bandwidths(stream_rows):
    """threads -> in-place update GB/s, the roofline of the AA kernels (validation/bench/run.sh)."""
    return {int(r["threads"]): float(r["gbs"]) for r in stream_rows if r["kernel"] == "update"}


def series_label(code, threads):
    unit = "MPI rank" if code == "palabos" else "thread"
    return f"{code}, {threads} {unit}{'s' if threads != 1 else ''}"


def draw_panel(axis, rows, cells, bandwidths):
    # The kernels Palabos also runs first, so the compared bars stand side by side.
    shared = {r["kernel"] for r in rows if r["code"] == "palabos"}
    kernels = sorted({r["kernel"] for r in rows}, key=lambda k: (k not in shared, k))
    series = sorted({(r["code"], int(r["threads"])) for r in rows})
    width = 0.8 / max(len(series), 1)
    for index, (code, threads) in enumerate(series):
        values = {r["kernel"]: float(r["mlups"]) for r in rows
                  if r["code"] == code and int(r["threads"]) == threads}
        positions = [k + (index - (len(series) - 1) / 2) * width for k in range(len(kernels))]
        heights = [values.get(kernel, 0.0) for kernel in kernels]
        hatch = "//" if code == "palabos" else None
        bars = axis.bar(positions, heights, width, label=series_label(code, threads), hatch=hatch)
        # A kernel the code does not have gets no bar and no label.
        axis.bar_label(bars, labels=[f"{h:.1f}" if h else "" for h in heights], fontsize=7)
    top = max(float(r["mlups"]) for r in rows)
    for threads, style in ((2, "-"), (1, ":")):
        if threads in bandwidths:
            roofline = bandwidths[threads] * 1e3 / BYTES_PER_UPDATE
            top = max(top, roofline)
            axis.axhline(roofline, color="k", linestyle=style, linewidth=1,
                         label=f"roofline, {threads}-thread in-place update: {bandwidths[threads]:.1f} GB/s"
                               f" / {BYTES_PER_UPDATE} B = {roofline:.0f} MLUPS")
    axis.set_ylim(0, 1.45 * top)  # room for the legend above the bars
    axis.set_xticks(range(len(kernels)))
    axis.set_xticklabels(kernels, rotation=30, ha="right")
    axis.set_title(f"{cells / 1e6:.2f} M cells (D3Q19, double)")
    axis.set_ylabel("MLUPS")
    axis.legend(fontsize="x-small", ncol=2, loc="upper left")


def main(out_dir):
    rows = read_rows(os.path.join(out_dir, "lbm.csv"))
    bandwidths = roofline_bandwidths(read_rows(os.path.join(out_dir, "stream.csv")))
    sizes = sorted({int(r["cells"]) for r in rows}, reverse=True) or [0]
    width = max(6.0, 0.8 * len({r["kernel"] for r in rows}))
    figure, axes = plt.subplots(len(sizes), 1, figsize=(width, 4.5 * len(sizes)), squeeze=False)
    for axis, cells in zip(axes[:, 0], sizes):
        panel_rows = [r for r in rows if int(r["cells"]) == cells]
        if panel_rows:
            draw_panel(axis, panel_rows, cells, bandwidths)
        else:
            axis.text(0.5, 0.5, "no LBM rows in lbm.csv", ha="center", transform=axis.transAxes)
    figure.tight_layout()
    for extension in ("png", "pdf"):
        figure.savefig(os.path.join(out_dir, f"lbm.{extension}"), dpi=150)
    print(f"bench.py: wrote {out_dir}/lbm.png and lbm.pdf ({len(rows)} rows)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: bench.py OUT_DIR")
    main(sys.argv[1])
