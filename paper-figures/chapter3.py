"""Thesis Fig. 3.1, 3.3b and 3.4b from what the chapter-3 validations wrote
(Fig. 3.2b/c: paper-figures/pendulum.py).

  poiseuille_profile.csv  validate_poiseuille: BGK and MRT (thesis rates) at Re = 10
                          against eq. 95                                   -> Fig. 3.1
  sphere_cd.csv           validate_sphere: C_D(t) over the last period per
                          resolution, with the unsteady-Stokes reference    -> Fig. 3.3b
  cilium_grid_tip.csv,    validate_cilium_grid: tip deflection vs time per
  cilium_grid_profile.csv grid and the profiles at the window's end (inset),
  cilium_grid_equilibrium the equilibrium profiles per grid                -> Fig. 3.4b

usage: /usr/bin/python3 paper-figures/chapter3.py [--results DIR] [--out DIR]
A missing input skips its figure with a message.
"""
import argparse
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figure_io import read_columns as read, save  # noqa: E402


def grouped(table, key):
    groups = defaultdict(lambda: defaultdict(list))
    for i, k in enumerate(table[key]):
        for col, values in table.items():
            groups[k][col].append(values[i])
    return groups


def poiseuille(results, out):
    t = read(os.path.join(results, "poiseuille_profile.csv"))
    fig, ax = plt.subplots(figsize=(4, 4))
    ax.plot(t["u_over_umax_exact"], t["z_over_H"], "k-", label="analytic (eq. 95)")
    ax.plot(t["u_over_umax_bgk"], t["z_over_H"], "o", mfc="none", label="LBM, BGK")
    ax.plot(t["u_over_umax_mrt"], t["z_over_H"], "x", label="LBM, MRT")
    ax.set_xlabel("$u / u_{max}$")
    ax.set_ylabel("$z / H$")
    ax.set_title("Fig. 3.1: planar Poiseuille flow, Re = 10")
    ax.legend()
    save(fig, out, "fig3_1_poiseuille")


def sphere(results, out):
    """Left: the thesis method (points on the nominal radius R); right: the points retracted
    by the steady-array hydrodynamic-radius excess (validate_sphere)."""
    t = read(os.path.join(results, "sphere_cd.csv"))
    retraction = t.get("retraction", [0.0] * len(t["radius"]))
    keys = list(zip(t["radius"], t["half_width"], t["reynolds"], retraction))
    runs = defaultdict(lambda: defaultdict(list))
    for i, k in enumerate(keys):
        for col in ("t_over_T", "cd", "reference"):
            runs[k][col].append(t[col][i])
    panels = 2 if any(r > 0 for r in retraction) else 1
    fig, axes = plt.subplots(1, panels, figsize=(5.5 * panels, 4), sharey=True, squeeze=False)
    for (radius, half_width, reynolds, retract), g in sorted(runs.items()):
        label = f"R = {radius:g}"
        if half_width != 4:
            label += f", walls at {half_width:g}R"
        if reynolds != 40:
            label += f", Re = {reynolds:g}"
        order = sorted(range(len(g["t_over_T"])), key=g["t_over_T"].__getitem__)  # the window wraps
        g = {col: [v[i] for i in order] for col, v in g.items()}
        axes[0][1 if retract > 0 else 0].plot(g["t_over_T"], g["cd"], lw=0.8, label=label)
        ref = g
    # The jitter is the internal-mass term of eq. 97: nodes entering and leaving |x - X_c| <= R.
    titles = ["points on R (thesis method)", "points retracted by $R_h - R$ (steady array)"]
    for k in range(panels):
        ax = axes[0][k]
        ax.plot(ref["t_over_T"], ref["reference"], "k--", label="unsteady Stokes (reference-data)")
        ax.set_xlabel("$t / T$")
        ax.set_title(titles[k], fontsize=9)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("$C_D$")
    fig.suptitle("Fig. 3.3b: oscillating sphere, Re = 40, $\\varepsilon$ = 4 (IB-LBM, R in cells)")
    save(fig, out, "fig3_3b_sphere_cd")


def cilium_grid(results, out):
    tip = read(os.path.join(results, "cilium_grid_tip.csv"))
    prof = read(os.path.join(results, "cilium_grid_profile.csv"))
    equilibrium_file = os.path.join(results, "cilium_grid_equilibrium.csv")
    equilibrium = read(equilibrium_file) if os.path.exists(equilibrium_file) else None
    fig, (ax, right) = plt.subplots(1, 2, figsize=(10, 4))
    for n, g in sorted(grouped(tip, "N").items()):
        ax.plot(g["t_viscous"], g["tip_deflection_over_L"], label=f"$\\Delta x = L/{n:g}$")
    ax.set_xlabel("$t \\, \\nu / H^2$")
    ax.set_ylabel("tip deflection $\\delta / L$")
    ax.set_title("(a) transient, delta width h = L/10 on every grid", fontsize=9)
    ax.legend(loc="upper left")
    inset = ax.inset_axes([0.62, 0.1, 0.35, 0.45])
    for n, g in sorted(grouped(prof, "N").items()):
        inset.plot(g["x_over_L"], g["z_over_L"], lw=1)
    inset.set_xlabel("x / L", fontsize=6)
    inset.set_ylabel("z / L", fontsize=6)
    inset.set_title("profiles at t_end (x stretched)", fontsize=7)
    inset.tick_params(labelsize=6)
    if equilibrium is not None:
        for n, g in sorted(grouped(equilibrium, "N").items()):
            delta = g["x_over_L"][-1]
            right.plot(g["x_over_L"], g["z_over_L"], marker=".", ms=3, label=f"$\\Delta x = L/{n:g}$: tip x = {delta:.4f} L")
        right.plot([0, 0], [0, 1], "k:", lw=1, label="initial (vertical)")
        right.set_aspect("equal")
        right.set_xlabel("x / L")
        right.set_ylabel("z / L")
        right.legend(fontsize=7, loc="upper right")
    right.set_title("(b) equilibrium profiles (steady coupled solve)", fontsize=9)
    fig.suptitle("Fig. 3.4b: cilium in steady flow, Re = 0.02")
    save(fig, out, "fig3_4b_cilium_grid")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", default="results/validation")
    p.add_argument("--out", default="results/figures")
    a = p.parse_args()
    for name, draw in (("Fig. 3.1", poiseuille), ("Fig. 3.3b", sphere), ("Fig. 3.4b", cilium_grid)):
        try:
            draw(a.results, a.out)
        except (FileNotFoundError, KeyError) as e:
            print(f"chapter3.py: {name} skipped: {e}")


if __name__ == "__main__":
    main()
