"""Chapter 6 (paper-figures/chapter6.py): the comparison table - each number chapter 6 reports beside
the reproduced one, with the agreement rules (RULES, written into the report)."""
import csv
from dataclasses import dataclass

import numpy as np

from ctc_runs import (SITE_GAP, SPEED_BIN, bond_probability, centreline_length, ended, formation_clusters,
    max_speed_difference, mean_ci, ratio_ci, segment_of, vessel_layout)

# Chapter 6's numbers (one realisation per case in the thesis).
THESIS_MEAN_BONDS = {"curved_f15": 0.0658, "curved_f30": 0.159, "curved_f45": 0.191, "curved_f15_kb500": 0.134}
THESIS_MAX_BONDS = {"curved_f15": 3, "curved_f30": 7}
THESIS_SITES = {"curved_f15": 2, "curved_f30": 3, "curved_f45": 4, "curved_f15_kb500": 4}
# "left half of the second bend" = its upstream half (the flow runs left to right in Fig. 6.1).
THESIS_HOTSPOT = {"curved_f15": ("bend 1",), "curved_f30": ("bend 2, upstream half",),
                  "curved_f45": ("bend 2, upstream half", "bend 2, downstream half", "bend 3"),
                  "curved_f15_kb500": ("bend 2, upstream half",)}
WHERE = {"curved_f15": "6.3, 6.4", "curved_f30": "6.2, 6.3", "curved_f45": "6.3", "curved_f15_kb500": "6.4"}

AGREES, DIFFERS, NOT_RUN = "agrees", "differs", "n/a (not run)"
MEAN_BOND_FACTOR = 2.0   # tolerance rules: see RULES (written into the report)
SITES_TOLERANCE = 1
TRANSIT_RATIO_RANGE = (0.4, 0.6)
SPEED_OVERLAP = 0.10
RULES = f"""* mean and maximum bond number, and the K_b bond ratio: agrees if the thesis value lies in the
  seed mean +- ci95, or within a factor of {MEAN_BOND_FACTOR:g} of the seed mean (the thesis has ONE
  realisation of a rare random process);
* number of formation sites: the thesis value in the CI or within +-{SITES_TOLERANCE} site;
* hotspot: the same centreline segment (inlet straight, bend 1, bend 2 upstream/downstream half,
  bend 3, outlet straight; boundaries from each run's scene.ini) as the thesis names; the reproduced
  hotspot is the largest cluster of the seed-pooled formation events (clusters as solver/ctc/transit_samplers.cpp:
  events closer than {SITE_GAP:g} along the centreline join);
* "no bonds formed" (straight vessel), leaks and unfinished transits: exact (0 in every seed);
* max area expansion: below 6 % in every seed;
* transit time ratio straight/curved ("nearly gets halved"): in [{TRANSIT_RATIO_RANGE[0]}, {TRANSIT_RATIO_RANGE[1]}],
  finished transits only;
* speed curves of K_b = 500 and 841.12 "nearly overlapped": the largest difference of the seed-mean speeds
  in {SPEED_BIN:g}-wide y-bins, divided by the mean speed of the K_b = 841.12 case, below {SPEED_OVERLAP:.0%};
* trends (increasing with f, curved offset > straight offset): the seed means are ordered as the thesis says."""



# ----------------------------------------------------------------------------------------------
# The comparison table


@dataclass
class Row:
    quantity: str
    case: str
    where: str  # thesis section (report only)
    thesis: str
    reproduced: str = ""
    ci95: str = ""
    seeds: str = "0"
    agreement: str = NOT_RUN
    kind: str = ""  # groups the 'what differs and why' reasons


def fmt(v):
    return "" if v is None or not np.isfinite(v) else f"{v:.4g}"


def verdict(ok):
    return AGREES if ok else DIFFERS


def close_to(thesis, mean, ci, factor=None, absolute=None):
    in_ci = np.isfinite(ci) and abs(mean - thesis) <= ci
    in_factor = factor is not None and mean > 0 and thesis > 0 and 1.0 / factor <= mean / thesis <= factor
    in_absolute = absolute is not None and abs(mean - thesis) <= absolute
    return in_ci or in_factor or in_absolute


def numeric_row(quantity, case, where, thesis, values, kind, **tolerance):
    mean, ci, n = mean_ci(values)
    row = Row(quantity, case, where, fmt(thesis), fmt(mean), fmt(ci), str(n), NOT_RUN, kind)
    if n:
        row.agreement = verdict(close_to(thesis, mean, ci, **tolerance))
    return row


def judged_row(row, values, ok):
    """Fills `row` with the seed mean and ci95 of `values` and ok(mean, values) as its verdict."""
    mean, ci, n = mean_ci(values)
    row.reproduced, row.ci95, row.seeds, row.agreement = fmt(mean), fmt(ci), str(n), verdict(ok(mean, values))
    return row


def bond_rows(groups):
    rows = []
    for case, thesis in THESIS_MEAN_BONDS.items():
        values = [r.value("mean_bonds") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("mean bond number", case, WHERE[case], thesis, values, "bonds",
                                factor=MEAN_BOND_FACTOR))
    for case, thesis in THESIS_MAX_BONDS.items():
        values = [r.value("max_bonds") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("max bond number", case, WHERE[case], thesis, values, "bonds", factor=MEAN_BOND_FACTOR))
    runs = ended(groups.get("straight_f30", []))
    formed = [r.value("bonds_formed") for r in runs]
    row = Row("bonds formed (straight vessel)", "straight_f30", "6.2", "0", kind="straight")
    rows.append(judged_row(row, formed, lambda mean, v: max(v) == 0) if runs else row)
    runs = ended(groups.get("curved_f30", []))
    p_bonded = [1.0 - bond_probability(r).get(0, 1.0) for r in runs]
    row = Row("fraction of time with >= 1 bond", "curved_f30", "6.2", "< 0.1", kind="bonds")
    rows.append(judged_row(row, p_bonded, lambda mean, v: mean < 0.1) if runs else row)
    return rows


def site_rows(groups):
    rows = []
    for case, thesis in THESIS_SITES.items():
        values = [r.value("formation_sites") for r in ended(groups.get(case, []))]
        rows.append(numeric_row("number of formation sites", case, WHERE[case], thesis, values, "sites",
                                absolute=SITES_TOLERANCE))
    for case, accepted in THESIS_HOTSPOT.items():
        runs = ended(groups.get(case, []))
        row = Row("hotspot (segment of the most formations)", case, WHERE[case], " / ".join(accepted), kind="hotspot")
        if runs:
            layout = vessel_layout(runs[0])
            pooled = np.concatenate([r.formation_arclengths() for r in runs])
            _, hotspot = formation_clusters(pooled, centreline_length(layout))
            row.reproduced = segment_of(hotspot, layout) + (f" (s = {hotspot:.1f})" if np.isfinite(hotspot) else "")
            row.seeds = str(len(runs))
            row.agreement = verdict(segment_of(hotspot, layout) in accepted)
        rows.append(row)
    return rows


def membrane_rows(groups):
    rows = []
    for case in ("curved_f30", "straight_f30"):
        runs = ended(groups.get(case, []))
        values = [100.0 * r.value("max_area_expansion") for r in runs]
        row = Row("max area expansion (%)", case, "6.2", "< 6", kind="area")
        rows.append(judged_row(row, values, lambda mean, v: max(v) < 6.0) if runs else row)
    return rows


def transit_rows(groups):
    curved = [r.value("transit_time") for r in groups.get("curved_f30", []) if r.finished]
    straight = [r.value("transit_time") for r in groups.get("straight_f30", []) if r.finished]
    row = Row("transit time ratio straight / curved", "straight_f30 / curved_f30", "6.2", "~0.5 (nearly halved)",
              kind="transit")
    if ended(groups.get("curved_f30", [])) and ended(groups.get("straight_f30", [])):
        row.agreement = "n/a (no finished transit)"
    if curved and straight:
        (mc, cc, nc), (ms, cs, ns) = mean_ci(curved), mean_ci(straight)
        ratio, ci = ratio_ci(ms, cs, mc, cc)
        row.reproduced, row.ci95, row.seeds = fmt(ratio), fmt(ci), f"{ns} + {nc}"
        row.agreement = verdict(TRANSIT_RATIO_RANGE[0] <= ratio <= TRANSIT_RATIO_RANGE[1])
    return [row]


def bending_rows(groups):
    soft, stiff = ended(groups.get("curved_f15_kb500", [])), ended(groups.get("curved_f15", []))
    ratio_row = Row("mean bonds ratio K_b=500 / K_b=841.12", "curved_f15_kb500 / curved_f15", "6.4", "2.04 (+104 %)",
                    kind="bonds")
    speed_row = Row("max relative speed difference vs y, K_b=500 vs 841.12", "curved_f15_kb500 / curved_f15", "6.4",
                    "~0 (nearly overlapped)", kind="speed")
    if soft and stiff:
        (ms, cs, ns), (mk, ck, nk) = (mean_ci([r.value("mean_bonds") for r in runs]) for runs in (soft, stiff))
        ratio, ci = ratio_ci(ms, cs, mk, ck)
        seeds = f"{ns} + {nk}"
        ratio_row.reproduced, ratio_row.ci95, ratio_row.seeds = fmt(ratio) or ("inf" if ms > 0 else ""), fmt(ci), seeds
        ratio_row.agreement = verdict(np.isfinite(ratio) and close_to(2.04, ratio, ci, factor=MEAN_BOND_FACTOR))
        if ms == 0 and mk == 0:  # 0 / 0: neither cell bonded, so the claim is not tested (the mean rows say so)
            ratio_row.reproduced, ratio_row.agreement = "0 / 0", "n/a (no bond in either case)"
        difference = max_speed_difference(soft, stiff)
        speed_row.reproduced, speed_row.seeds = fmt(difference), seeds
        speed_row.agreement = verdict(np.isfinite(difference) and difference < SPEED_OVERLAP)
    return [ratio_row, speed_row]


def ordered_row(quantity, where, cases, key, groups, kind):
    """The thesis says `key` increases along `cases` (seed means)."""
    means = [mean_ci([r.value(key) for r in ended(groups.get(c, []))])[0] for c in cases]
    row = Row(quantity, " < ".join(cases), where, "increasing", kind=kind)
    if all(np.isfinite(means)):
        row.reproduced = " < ".join(fmt(m) for m in means) if np.all(np.diff(means) > 0) else \
            "not increasing: " + ", ".join(fmt(m) for m in means)
        row.seeds = " + ".join(str(len(ended(groups.get(c, [])))) for c in cases)
        row.agreement = verdict(bool(np.all(np.diff(means) > 0)))
    return row


def trend_rows(groups):
    forces = ["curved_f15", "curved_f30", "curved_f45"]
    return [ordered_row("mean bond number with f", "6.3", forces, "mean_bonds", groups, "bonds"),
            ordered_row("mean speed with f (Fig. 6.6e)", "6.3", forces, "mean_speed", groups, "speed"),
            ordered_row("max axis offset, straight < curved", "6.2", ["straight_f30", "curved_f30"], "max_axis_offset",
                        groups, "offset")]


def health_rows(groups):
    rows = []
    for case, runs in groups.items():
        done = ended(runs)
        leaks = Row("max membrane leaks", case, "model check", "0", kind="leaks")
        unfinished = Row("unfinished transits (run.max_time reached)", case, "run check", "0", kind="unfinished")
        if done:
            worst = max(r.value("max_leaks") for r in done)
            leaks.reproduced, leaks.seeds = fmt(worst), str(len(done))
            leaks.agreement = verdict(worst == 0) if np.isfinite(worst) else "n/a (not in summary.csv)"
            count = sum(not r.finished for r in done)
            unfinished.reproduced, unfinished.seeds = str(count), str(len(done))
            unfinished.agreement = verdict(count == 0)
        rows += [leaks, unfinished]
    return rows


def failed_rows(groups, failed):
    """Per case: the runs that stopped unstable (OUT/failed/<case>_s<seed>) among all its runs."""
    rows = []
    for case, runs in groups.items():
        count = sum(name.rsplit("_s", 1)[0] == case for name in failed)
        row = Row("runs that stopped unstable", case, "run check", "0", kind="failed")
        if count or ended(runs):
            row.reproduced, row.seeds = str(count), str(count + len(ended(runs)))
            row.agreement = verdict(count == 0)
        rows.append(row)
    return rows


def comparison_rows(groups, failed=()):
    return (bond_rows(groups) + site_rows(groups) + membrane_rows(groups) + transit_rows(groups)
            + bending_rows(groups) + trend_rows(groups) + health_rows(groups) + failed_rows(groups, failed))


def write_comparison(rows, path):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["quantity", "case", "thesis", "reproduced", "ci95", "seeds", "agreement"])
        for r in rows:
            writer.writerow([r.quantity, r.case, r.thesis, r.reproduced, r.ci95, r.seeds, r.agreement])
    print("wrote", path)


