"""The accuracy-cost benchmark's figures and tables (validation/bench/accuracy.sh).

Usage: /usr/bin/python3 paper-figures/accuracy_cost.py OUT_DIR
Reads OUT_DIR/accuracy_cost.csv (code, problem, model, tau, N, error, wall_seconds,
cell_updates, threads) and writes
  accuracy_<problem>.png/.pdf  error against wall time, one panel per thread count: a line per
                               code, model and tau (points along it = resolutions), each code's
                               Pareto front (the lowest error reached within a wall time);
  accuracy_ratios.csv          per problem, thread count and biofsi model set (all; bgk and
                               mrt_thesis only, like for like), at Palabos's best point (the lowest
                               error within its fastest quarter of runs): biofsi's wall time to the
                               same error and its error in the same wall time (both from biofsi's
                               front), and whether biofsi's front lies below Palabos's at every
                               wall time both cover (from the later of the two fastest runs on);
  accuracy_orders.csv          the observed order in N (least-squares slope) per code, problem,
                               model, tau and thread count: Palabos's own correctness check.
"""
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

PROBLEMS = {
    "poiseuille": "planar Poiseuille: relative L2 of u(z)",
    "duct": "square duct: relative L2 of u(y, z)",
    "womersley": "Womersley channel, Wo = 1.5: WSS first-harmonic error",
}
# One colour per code and model (no two alike), one marker per tau.
COLOURS = {
    ("biofsi", "bgk"): "#1f77b4",
    ("biofsi", "mrt_thesis"): "#2ca02c",
    ("biofsi", "mrt_magic"): "#9467bd",
    ("palabos", "bgk"): "#ff7f0e",
    ("palabos", "mrt"): "#d62728",
}
FRONT_COLOURS = {"biofsi": "#08306b", "palabos": "#7f0000"}
MARKERS = ["o", "s", "^", "D", "v", "P", "X"]
FASTEST_SHARE = 0.25  # "Palabos's best point": the lowest error within its fastest quarter
TARGET = 10.0         # >= 10x faster to the same error, or >= 10x more accurate in the same time


def read_rows(path):
    rows = []
    with open(path, newline="") as handle:
        for r in csv.DictReader(handle):
            try:
                point = dict(r, tau=float(r["tau"]), N=int(r["N"]), error=float(r["error"]),
                             wall=float(r["wall_seconds"]), threads=int(r["threads"]))
            except (KeyError, ValueError):
                continue
            if point["error"] > 0 and point["wall"] > 0 and math.isfinite(point["error"]):
                rows.append(point)
    return rows


def pareto_front(points):
    """The points no faster point beats in error: (wall, error) sorted by wall."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p["wall"], p["error"])):
        if p["error"] < best:
            front.append((p["wall"], p["error"]))
            best = p["error"]
    return front


def front_error(front, wall):
    """The lowest error the front reaches within `wall` (inf before its first point)."""
    errors = [e for w, e in front if w <= wall]
    return min(errors) if errors else math.inf


def front_time(front, error):
    """The shortest wall time at which the front reaches `error` (inf if never)."""
    walls = [w for w, e in front if e <= error]
    return min(walls) if walls else math.inf


def best_point(points):
    ordered = sorted(points, key=lambda p: p["wall"])
    fastest = ordered[: max(1, math.ceil(FASTEST_SHARE * len(ordered)))]
    return min(fastest, key=lambda p: p["error"])


def front_below(ours, theirs):
    """(fraction of the shared wall-time breakpoints where ours is lower, worst error ratio).
    A front is defined from its fastest run on (the lowest error reached within a wall time
    stays at its last value beyond its slowest run), so both cover every wall time from the
    later of the two fastest runs on."""
    lo = max(ours[0][0], theirs[0][0])
    walls = sorted({w for w, _ in ours + theirs if w >= lo})
    if not walls:
        return math.nan, math.nan
    ratios = [front_error(ours, w) / front_error(theirs, w) for w in walls]
    # Below by more than 0.1 %: where both fronts end on the same scheme at the same grid
    # (BGK on both sides), the ratio is 1 to the stop criterion and counts as not below.
    return sum(r < 0.999 for r in ratios) / len(ratios), max(ratios)


# The ratios with every biofsi model, and like for like: without the magic rates, which make
# bounce-back exact for the parabola (error = the stop criterion's) where Palabos has no such model.
BIOFSI_MODEL_SETS = {"all": None, "bgk+mrt_thesis": {"bgk", "mrt_thesis"}}


def ratio_rows(rows):
    out = []
    groups = defaultdict(list)
    for r in rows:
        groups[(r["problem"], r["threads"])].append(r)
    for ((problem, threads), points), (set_name, models) in (
            (g, m) for g in sorted(groups.items()) for m in BIOFSI_MODEL_SETS.items()):
        ours = [p for p in points if p["code"] == "biofsi" and (models is None or p["model"] in models)]
        theirs = [p for p in points if p["code"] == "palabos"]
        if not ours or not theirs:
            continue
        best = best_point(theirs)
        f_ours, f_theirs = pareto_front(ours), pareto_front(theirs)
        t_same = front_time(f_ours, best["error"])
        e_same = front_error(f_ours, best["wall"])
        speedup = best["wall"] / t_same if t_same < math.inf else 0.0
        gain = best["error"] / e_same if e_same < math.inf else 0.0
        below, worst = front_below(f_ours, f_theirs)
        out.append({
            "problem": problem, "threads": threads, "biofsi_models": set_name,
            "palabos_model": best["model"], "palabos_tau": best["tau"], "palabos_N": best["N"],
            "palabos_error": f"{best['error']:.3e}", "palabos_wall_seconds": f"{best['wall']:.3e}",
            "biofsi_wall_seconds_same_error": f"{t_same:.3e}", "speedup_same_error": f"{speedup:.1f}",
            "biofsi_error_same_wall": f"{e_same:.3e}", "accuracy_gain_same_wall": f"{gain:.1f}",
            "meets_10x": "yes" if max(speedup, gain) >= TARGET else "no",
            "front_below_fraction": f"{below:.2f}", "front_worst_error_ratio": f"{worst:.3g}",
        })
    return out


def observed_order(points):
    """Least-squares slope of log(error) against log(1/N)."""
    xs = [math.log(1.0 / p["N"]) for p in points]
    ys = [math.log(p["error"]) for p in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else math.nan


def order_rows(rows):
    groups = defaultdict(list)
    for r in rows:
        groups[(r["code"], r["problem"], r["model"], r["tau"], r["threads"])].append(r)
    out = []
    for (code, problem, model, tau, threads), points in sorted(groups.items()):
        if len({p["N"] for p in points}) < 2:
            continue
        points.sort(key=lambda p: p["N"])
        out.append({"code": code, "problem": problem, "model": model, "tau": tau, "threads": threads,
                    "sizes": " ".join(str(p["N"]) for p in points),
                    "order": f"{observed_order(points):.2f}",
                    "order_last_pair": f"{observed_order(points[-2:]):.2f}"})
    return out


def draw_problem(rows, problem, taus, out_dir):
    thread_counts = sorted({r["threads"] for r in rows})
    fig, axes = plt.subplots(1, len(thread_counts), figsize=(5.2 * len(thread_counts) + 2.6, 4.6),
                             squeeze=False, sharey=True)
    for axis, threads in zip(axes[0], thread_counts):
        points = [r for r in rows if r["threads"] == threads]
        lines = defaultdict(list)
        for p in points:
            lines[(p["code"], p["model"], p["tau"])].append(p)
        for (code, model, tau), line in sorted(lines.items()):
            line.sort(key=lambda p: p["N"])
            axis.loglog([p["wall"] for p in line], [p["error"] for p in line],
                        color=COLOURS.get((code, model), "k"), marker=MARKERS[taus.index(tau) % len(MARKERS)],
                        ms=4.5, lw=1.0, ls="-" if code == "biofsi" else "--", alpha=0.85)
        for code, colour in FRONT_COLOURS.items():
            front = pareto_front([p for p in points if p["code"] == code])
            if front:
                axis.step([w for w, _ in front], [e for _, e in front], where="post",
                          color=colour, lw=2.6, alpha=0.5, zorder=0)
        unit = "OpenMP thread" if threads == 1 else "OpenMP threads"
        axis.set_title(f"{threads} {unit} / MPI rank{'s' if threads > 1 else ''}", fontsize=10)
        axis.set_xlabel("wall time per run [s]")
        axis.grid(True, which="both", alpha=0.25)
    axes[0][0].set_ylabel(PROBLEMS.get(problem, problem))
    handles = [Line2D([], [], color=c, ls="-" if code == "biofsi" else "--", label=f"{code} {model}")
               for (code, model), c in COLOURS.items() if any(r["model"] == model and r["code"] == code for r in rows)]
    handles += [Line2D([], [], color="grey", marker=MARKERS[i % len(MARKERS)], ls="", label=f"tau = {t:g}")
                for i, t in enumerate(taus)]
    handles += [Line2D([], [], color=c, lw=2.6, alpha=0.5, label=f"{code} Pareto front")
                for code, c in FRONT_COLOURS.items()]
    fig.legend(handles=handles, loc="center left", bbox_to_anchor=(0.80, 0.5), fontsize=8, frameon=False)
    fig.suptitle(f"{PROBLEMS.get(problem, problem)}: error against wall time (points along a line: N)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.80, 0.95))
    stem = os.path.join(out_dir, f"accuracy_{problem}")
    fig.savefig(stem + ".png", dpi=130)
    fig.savefig(stem + ".pdf")
    plt.close(fig)
    print(f"figure: {stem}.png")


def write_csv(path, rows):
    if not rows:
        return
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"table: {path}")


def main(out_dir):
    rows = read_rows(os.path.join(out_dir, "accuracy_cost.csv"))
    if not rows:
        print("accuracy_cost.py: no rows in accuracy_cost.csv")
        return 1
    taus = sorted({r["tau"] for r in rows})
    for problem in sorted({r["problem"] for r in rows}):
        draw_problem([r for r in rows if r["problem"] == problem], problem, taus, out_dir)
    ratios = ratio_rows(rows)
    write_csv(os.path.join(out_dir, "accuracy_ratios.csv"), ratios)
    write_csv(os.path.join(out_dir, "accuracy_orders.csv"), order_rows(rows))
    for r in ratios:
        print(f"{r['problem']:>10} T={r['threads']} biofsi {r['biofsi_models']}: Palabos best {r['palabos_model']} tau={r['palabos_tau']:g} "
              f"N={r['palabos_N']} err {r['palabos_error']} in {r['palabos_wall_seconds']} s; biofsi "
              f"{r['speedup_same_error']}x faster to it, {r['accuracy_gain_same_wall']}x more accurate in that "
              f"time; front below at {r['front_below_fraction']} of shared times, worst error ratio "
              f"{r['front_worst_error_ratio']} (meets 10x: {r['meets_10x']})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results/bench"))
