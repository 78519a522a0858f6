"""Demo figure (like thesis Fig. 5.1): power-law channel profiles u/u0 for
n = 0.5, 1.0, 1.5 from `biofsi run` against the analytic profile (eq. 115)

    U(z) = (f/m)^(1/n) n/(n+1) [ (D/2)^((n+1)/n) - |D/2 - z'|^((n+1)/n) ],

z' = z + 1/2 (half-way bounce-back walls at z' = 0 and D), f the force per
unit mass (reproductions/INTERPRETATIONS.md, "Power-law: channel profile (eq. 115)").
n, m and f are read from each run's resolved scene.ini, so the curve is the one
the run was set up for.

usage: /usr/bin/python3 paper-figures/demo_power_law.py RESULTS_DIR
(RESULTS_DIR holds power_law_channel/n0.5, n1.0, n1.5 as reproductions/demo.sh makes them)
"""
import configparser
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUNS = ("0.5", "1.0", "1.5")


def read_scene(path):
    scene = configparser.ConfigParser(inline_comment_prefixes=("#",))
    scene.read(path)
    return {
        "n": scene.getfloat("fluid", "power_law_n"),
        "m": scene.getfloat("fluid", "power_law_m"),
        "f": float(scene.get("forcing", "force").split(",")[0]) / scene.getfloat("fluid", "density"),
        "D": scene.getint("domain", "nz"),
    }


def read_profile(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["z"]) for r in rows], [float(r["ux"]) for r in rows], [float(r["tau"]) for r in rows]


def analytic(z_prime, n, m, f, D):
    e = (n + 1) / n
    return (f / m) ** (1 / n) * n / (n + 1) * ((D / 2) ** e - abs(D / 2 - z_prime) ** e)


def main(results):
    fig, ax = plt.subplots(figsize=(5.2, 4.0))
    colours = {"0.5": "tab:blue", "1.0": "tab:green", "1.5": "tab:red"}
    print("n     L2(u) vs eq. 115   tau range")
    for tag in RUNS:
        run = Path(results) / "power_law_channel" / f"n{tag}"
        p = read_scene(run / "scene.ini")
        z, u, tau = read_profile(run / "profile.csv")
        zp = [k + 0.5 for k in z]
        u0 = analytic(p["D"] / 2, p["n"], p["m"], p["f"], p["D"])
        exact = [analytic(k, p["n"], p["m"], p["f"], p["D"]) for k in zp]
        l2 = math.sqrt(sum((a - b) ** 2 for a, b in zip(u, exact)) / sum(b * b for b in exact))
        print(f"{p['n']:<5g} {l2:<18.3e} [{min(tau):.3f}, {max(tau):.3f}]")
        fine = [p["D"] * k / 200 for k in range(201)]
        c = colours[tag]
        ax.plot([k / p["D"] for k in fine], [analytic(k, p["n"], p["m"], p["f"], p["D"]) / u0 for k in fine],
                "-", color=c, lw=1.2, label=f"eq. 115, n = {p['n']:g}")
        ax.plot([k / p["D"] for k in zp], [v / u0 for v in u], "o", color=c, ms=3.5, mfc="none",
                label=f"LBM, n = {p['n']:g} (L2 {l2:.1e})")
    ax.set_xlabel("z / D")
    ax.set_ylabel("u / u0")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.08)
    ax.set_title("Power-law channel, Re$_{PL}$ = 0.3, D = 32 cells (cf. thesis Fig. 5.1)", fontsize=9)
    ax.legend(fontsize=7, loc="lower center")
    fig.tight_layout()
    out = Path(results)
    for ext in ("png", "pdf"):
        fig.savefig(out / f"power_law_profiles.{ext}", dpi=150)
    print(f"figure: {out / 'power_law_profiles.png'} (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
