"""Unit test of paper-figures/accuracy_cost.py's front, best-point, ratio and order logic on
hand-made points whose answers are known (CTest unit.accuracy_cost)."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy_cost as ac  # noqa: E402


def point(code, model, n, error, wall, threads=1, problem="duct", tau=0.9):
    return {"code": code, "model": model, "N": n, "error": error, "wall": wall, "threads": threads,
            "problem": problem, "tau": tau}


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


def main():
    # Front: (1, 1e-2) (2, 5e-3) dominate (3, 8e-3); (4, 1e-3) extends it.
    pts = [point("biofsi", "bgk", 8, 1e-2, 1), point("biofsi", "bgk", 16, 8e-3, 3),
           point("biofsi", "mrt", 8, 5e-3, 2), point("biofsi", "mrt", 16, 1e-3, 4)]
    front = ac.pareto_front(pts)
    check(front == [(1, 1e-2), (2, 5e-3), (4, 1e-3)], f"front {front}")
    check(ac.front_error(front, 3.5) == 5e-3 and ac.front_error(front, 0.5) == math.inf, "front_error")
    check(ac.front_time(front, 2e-3) == 4 and ac.front_time(front, 1e-4) == math.inf, "front_time")
    # Best point: 8 runs, the fastest quarter is the 2 fastest; the lower error of those wins.
    theirs = [point("palabos", "bgk", n, e, w) for n, e, w in
              [(8, 4e-2, 1), (12, 3e-2, 2), (16, 1e-3, 3), (24, 1e-4, 9), (8, 2e-2, 10), (12, 1e-2, 11),
               (16, 5e-3, 12), (24, 1e-5, 13)]]
    check(ac.best_point(theirs)["error"] == 3e-2, "best point")
    # biofsi exactly 10x faster at every error of Palabos: speedup 10; its front ends on
    # Palabos's lowest error, so the fronts tie from Palabos's slowest run on (not below there).
    ours = [dict(p, code="biofsi", wall=p["wall"] / 10) for p in theirs]
    rows = [r for r in ac.ratio_rows(ours + theirs) if r["biofsi_models"] == "all"]
    check(len(rows) == 1 and rows[0]["speedup_same_error"] == "10.0", f"ratio {rows}")
    check(rows[0]["meets_10x"] == "yes" and rows[0]["front_worst_error_ratio"] == "1", f"ratio {rows}")
    # Half the error at a tenth of the time: below at every shared wall time, worst ratio 0.5.
    ours = [dict(p, code="biofsi", wall=p["wall"] / 10, error=p["error"] / 2) for p in theirs]
    rows = [r for r in ac.ratio_rows(ours + theirs) if r["biofsi_models"] == "all"]
    check(rows[0]["front_below_fraction"] == "1.00" and rows[0]["front_worst_error_ratio"] == "0.5", f"below {rows}")
    # The same runs on both sides: never below, worst ratio 1.
    same = [dict(p, code="biofsi") for p in theirs]
    rows = [r for r in ac.ratio_rows(same + theirs) if r["biofsi_models"] == "all"]
    check(rows[0]["front_below_fraction"] == "0.00" and rows[0]["front_worst_error_ratio"] == "1", f"tie {rows}")
    # Observed order of error = 3 N^-2.
    order = ac.observed_order([point("palabos", "bgk", n, 3.0 / n ** 2, 1) for n in (8, 16, 32)])
    check(abs(order - 2) < 1e-12, f"order {order}")
    print("accuracy_cost: all checks passed")


if __name__ == "__main__":
    main()
