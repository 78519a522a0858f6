"""make demo's figure: the recorded (last) cycle of a `biofsi cilium` run.
Left: the cilium profiles over the cycle, forward stroke (drive rising) and
backward stroke coloured apart, with the tip trajectory (thesis Fig. 4.2).
Right: the tip deflection and the normalised pressure-gradient signal against
t/T (Fig. 4.5a). usage: /usr/bin/python3 paper-figures/demo_cilium.py RUN_DIR
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import read_columns as columns  # noqa: E402


def scene_values(run):
    """key = value pairs of the run's resolved scene.ini (section.key), comments dropped."""
    values, section = {}, ""
    with open(os.path.join(run, "scene.ini")) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("[") and line.endswith("]"):
                section = line[1:-1] + "."
            elif "=" in line:
                key, value = (part.strip() for part in line.split("=", 1))
                values[section + key] = value
    return values


def main(run):
    prof = columns(os.path.join(run, "profiles.csv"))
    series = columns(os.path.join(run, "series.csv"))
    last = max(series["cycle"])
    keep = [i for i, c in enumerate(series["cycle"]) if c == last]
    t = [series["t_over_T"][i] - last for i in keep]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5), layout="constrained")
    times = sorted(set(prof["t_over_T"]))
    shapes = []
    for tt in times:
        idx = [i for i, v in enumerate(prof["t_over_T"]) if v == tt]
        shapes.append(([prof["x_over_L"][i] for i in idx], [prof["z_over_L"][i] for i in idx]))
    tips = ([s[0][-1] for s in shapes], [s[1][-1] for s in shapes])
    for k, (x, z) in enumerate(shapes):
        # Forward stroke: the tip moves downstream (+x) towards the next snapshot.
        forward = tips[0][(k + 1) % len(shapes)] > x[-1]
        a.plot(x, z, color="tab:red" if forward else "tab:blue", lw=1)
    a.plot(tips[0], tips[1], "k.", ms=4, label="tip positions")
    a.plot([], [], color="tab:red", label="forward stroke (tip moving +x)")
    a.plot([], [], color="tab:blue", label="backward stroke")
    a.set_aspect("equal")
    a.set_xlabel("x / L")
    a.set_ylabel("z / L")
    a.set_title("profiles over one cycle (cf. Fig. 4.2)")
    # Below the axes: inside, it would cover the base where every profile starts.
    a.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, frameon=False)
    b.plot(t, [series["tip_deflection_over_L"][i] for i in keep], label="tip deflection / L")
    b.plot(t, [series["drive_over_A"][i] for i in keep], "k--", label="dp/dx / A (drive)")
    b.set_xlabel("t / T")
    b.set_ylabel("tip deflection / L, dp/dx / A")
    b.set_title("tip deflection and pressure gradient (cf. Fig. 4.5a)")
    b.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, frameon=False)
    v = scene_values(run)
    fig.suptitle("baseline cilium: Re_peak = {}, Wo = {}, N = {} cells per L, tau = {}".format(
        v.get("flow.reynolds_peak", "?"), v.get("flow.womersley", "?"),
        v.get("resolution.cells_per_length", "?"), v.get("fluid.tau", "?")))
    out = os.path.join(run, "demo_cilium.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print("demo: wrote", out)


if __name__ == "__main__":
    main(sys.argv[1])
