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


def read_vtk(path):
    """A biofsi VTK XML file (.vti or .vtp, appended raw binary with UInt64 headers, or ASCII;
    solver/io/vtk.hpp) as {array name: numpy array of shape (points, components)}, plus
    'extent' (the WholeExtent of a .vti). A repeated name (a .vtp's connectivity) keeps the
    first."""
    import re

    import numpy as np

    with open(path, "rb") as f:
        blob = f.read()
    marker = blob.find(b"<AppendedData")
    header = blob[: marker if marker >= 0 else len(blob)].decode()
    if 'byte_order="LittleEndian"' not in header:
        raise ValueError(f"{path}: only little-endian files are read")
    data_start = blob.find(b"_", marker) + 1 if marker >= 0 else -1
    types = {"Float64": np.float64, "Float32": np.float32, "Int64": np.int64}
    arrays = {}
    for m in re.finditer(r"<DataArray([^>]*?)(/?)>", header):
        attributes = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        name, kind = attributes["Name"], types[attributes["type"]]
        components = int(attributes.get("NumberOfComponents", "1"))
        if attributes.get("format") == "appended":
            at = data_start + int(attributes["offset"])
            size = int(np.frombuffer(blob, np.uint64, 1, at)[0])
            values = np.frombuffer(blob, kind, size // np.dtype(kind).itemsize, at + 8)
        else:
            text = header[m.end(): header.find("</DataArray>", m.end())]
            values = np.array(text.split(), dtype=kind)
        arrays.setdefault(name, values.reshape(-1, components))
    extent = re.search(r'WholeExtent="([^"]*)"', header)
    if extent:
        arrays["extent"] = [int(v) for v in extent.group(1).split()]
    return arrays
