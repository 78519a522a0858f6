"""What every paper-figures script shares: reading a CSV into columns and saving a
figure as PNG and PDF. Scripts import it as a sibling module (run them as
/usr/bin/python3 paper-figures/<script>.py)."""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_columns(path):
    """A CSV with a header line as {column: [float, ...]} ({} for a file without rows)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def save(fig, out_dir, name, dpi=200):
    """Writes out_dir/name.png and .pdf and closes the figure."""
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    print("wrote", os.path.join(out_dir, name + ".{png,pdf}"))
