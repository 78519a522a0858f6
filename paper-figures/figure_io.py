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


def read_scene(path, numbers=False):
    """A resolved scene.ini as {'section.key': value} ('#' comments dropped); with numbers=True
    the values that parse as numbers become floats. {} when the file is missing."""
    scene, section = {}, ""
    if not os.path.isfile(path):
        return scene
    with open(path) as f:
        for raw in f:
            line = raw.split("#", 1)[0].strip()
            if line.startswith("[") and line.endswith("]"):
                section = line[1:-1].strip()
            elif "=" in line:
                key, value = (part.strip() for part in line.split("=", 1))
                scene[f"{section}.{key}" if section else key] = _number_or_text(value) if numbers else value
    return scene


def _number_or_text(value):
    try:
        return float(value)
    except ValueError:
        return value
