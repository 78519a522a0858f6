"""Thesis Fig. 3.2b/c: the flexible rope pendulum (validation/pendulum).

Reads what `validate_pendulum` wrote (default results/validation):
  pendulum_swing.csv  profiles over one cycle, K_b = 1e-3, theta = 0.15 pi  -> Fig. 3.2b
  pendulum_tip.csv    tip x-displacement, K_b = 0, theta = 0.01, numeric for each N_b
                      and the eq. 96 series (its time factor restored:
                      INTERPRETATIONS.md, Pendulum: eq. 96 time factor)    -> Fig. 3.2c
and writes results/figures/pendulum_swing.{png,pdf} and pendulum_tip.{png,pdf}.

Run with /usr/bin/python3 paper-figures/pendulum.py [--results DIR] [--out DIR].
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_io import save  # noqa: E402


def swing_figure(results, out_dir):
    data = np.genfromtxt(os.path.join(results, "pendulum_swing.csv"), delimiter=",", names=True)
    times = np.unique(data["t"])
    fig, ax = plt.subplots(figsize=(4.2, 4.2))
    colours = plt.cm.viridis(np.linspace(0.0, 1.0, len(times)))
    for t, colour in zip(times, colours):
        profile = data[data["t"] == t]
        profile = profile[np.argsort(profile["point"])]
        ax.plot(profile["x"], profile["z"], color=colour, lw=0.9)
    ax.plot([0.0], [0.0], "ko", ms=4)  # the hinge
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("z")
    ax.set_title(r"one cycle, $K_b = 10^{-3}$, $\theta = 0.15\pi$")
    mappable = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(times[0], times[-1]))
    fig.colorbar(mappable, ax=ax, label="t", shrink=0.8)
    save(fig, out_dir, "pendulum_swing")


def tip_figure(results, out_dir):
    path = os.path.join(results, "pendulum_tip.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    t, analytic = data[:, 0], data[:, 1]
    numeric = header[2:]
    fig, (ax, err) = plt.subplots(2, 1, figsize=(6.0, 4.8), sharex=True,
                                  gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(t, analytic, "k-", lw=1.6, label="eq. 96 (series)")
    styles = ["--", "-.", ":", (0, (5, 1)), (0, (1, 1))]
    amplitude = analytic[0]  # theta L: released straight at rest
    for k, name in enumerate(numeric):
        finest = k == len(numeric) - 1
        style = dict(linestyle=styles[(len(numeric) - 1 - k) % len(styles)],
                     lw=1.2 if finest else 0.8, alpha=1.0 if finest else 0.6,
                     label=name.replace("N_b=", r"$N_b$ = "))
        ax.plot(t, data[:, 2 + k], **style)
        err.plot(t, (data[:, 2 + k] - analytic) / amplitude, **style)
    ax.set_ylabel(r"tip $x$-displacement")
    ax.set_title(r"$K_b = 0$, $\theta = 0.01$")
    ax.legend(fontsize=7, ncol=2)
    err.set_xlabel("t")
    err.set_ylabel(r"error / $\theta L$")
    save(fig, out_dir, "pendulum_tip")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results/validation")
    parser.add_argument("--out", default="results/figures")
    args = parser.parse_args()
    swing_figure(args.results, args.out)
    tip_figure(args.results, args.out)


if __name__ == "__main__":
    main()
