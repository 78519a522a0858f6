"""Thesis chapter 5 (the cilium of chapter 4 in an oscillating power-law fluid): comparison
table, report and figures from the case folders of reproductions/chapter5/cases.txt
(n = 0.5, 0.7, 1.0, 1.2, 1.5 at Re_PL = 0.3, Wo = 0.8, box 1.5L x 0.5L x 2L).

usage: /usr/bin/python3 paper-figures/chapter5.py RESULTS_DIR REPORT_PATH
  RESULTS_DIR  e.g. results/chapter5/quick
  REPORT_PATH  e.g. reproductions/chapter5/REPORT.md
Writes RESULTS_DIR/comparison.csv, REPORT_PATH and RESULTS_DIR/figures/*.{png,pdf}.
Missing cases are skipped and listed in the report.
"""
import os
import sys

import numpy as np

import cilium_common as cc
from cilium_common import plt

SEC = "5.4 power-law index n"
THESIS_WSS_MAX = (0.7, 24.3)  # Fig. 5.7b: maximal decrease at n = 0.7, 24.3 %


def power_law_cases(cases):
    members = sorted(cases.values(), key=lambda m: m.param("fluid.power_law_index"))
    return members, np.array([m.param("fluid.power_law_index") for m in members])


def measures(members):
    out = {
        "stroke_asymmetry_tip_deflection": [cc.stroke_asymmetry(m.cycle["tip_deflection_over_L"]) for m in members],
        "mean_height_forward_minus_backward_over_L": [np.subtract(*cc.stroke_heights(m.cycle)) for m in members],
        "max_tip_deflection_over_L": [cc.deflection_amplitude(m.cycle) for m in members],
        "phase_lag_tip_deflection_deg": [cc.fourier_lag_deg(m.cycle["phase"], m.cycle["tip_deflection_over_L"]) for m in members],
        "max_tip_angular_speed_rad_per_T": [float(np.max(np.abs(m.cycle["tip_angular_speed_rad_per_T"]))) for m in members],
        "max_curvature_L": [float(np.max(m.cycle["max_curvature_L"])) for m in members],
        "mts_max_propagation_over_L": [float(np.max(m.cycle["mts_location_over_L"])) for m in members],
        "mts_stroke_difference": [cc.shift_asymmetry(m.cycle["mts_location_over_L"]) for m in members],
        "wss_decrease_percent": [m.value("wss_decrease_percent") for m in members],
        "fraction_of_cycle_wss_below_reference": [float(np.mean(m.cycle["wss_mean_Pa"] < m.cycle["wss_mean_reference_Pa"])) for m in members],
        "osi_area_fraction_below_0.5": [m.value("osi_area_fraction_below_0.5") for m in members],
        "osi_min": [m.value("osi_min") for m in members],
        "osi_mirror_asymmetry": [cc.osi_mirror_asymmetry(m.osi) if m.osi is not None else float("nan") for m in members],
        "periodic": [m.value("periodic") for m in members],
    }
    return {k: np.array(v, float) for k, v in out.items()}


def at(ns, value):
    hits = np.flatnonzero(np.abs(ns - value) < 1e-9)
    return int(hits[0]) if hits.size else None


def setup_section(cmp, members):
    sec = "Setup (inputs vs 5.3)"
    for case in members:
        cc.setup_rows(cmp, case, sec, [("Re_PL", "flow.reynolds_peak", 0.3, "5.3, eq. 114"), ("Wo", "flow.womersley", 0.8, "5.3"),
                                       ("L_d*", "geometry.spacing_x_ratio", 1.5, "5.3 box 1.5L"),
                                       ("W_d*", "geometry.spacing_y_ratio", 0.5, "5.3 box 0.5L"),
                                       ("L*", "geometry.length_ratio", 0.25, "5.3 box height H_d = 2L = D/2, i.e. L* = 1/4")])
        case_n = case.param("fluid.power_law_index")
        cmp.add("collision", case.name, None, str(case.scene.get("fluid.collision", "")), "BGK as in the thesis", sec, ("==", "bgk"))
        cmp.add("power_law_index", case.name, None, case_n, "5.3: n = 0.5, 0.7, 1.0, 1.2, 1.5", sec)


def per_case_rows(cmp, members, ns, v):
    for k, (case, n) in enumerate(zip(members, ns)):
        tail = cc.transient_note(case)
        add = lambda q, t, r, note, check=None: cmp.add(q, case.name, t, r, note + tail, SEC, check)  # noqa: E731
        if n <= 1.2 + 1e-9:
            add("stroke_asymmetry_tip_deflection", 0.0, v["stroke_asymmetry_tip_deflection"][k],
                "Fig. 5.2: symmetry 'perfectly maintained' for n up to 1.2; max|d(t)+d(t+T/2)|/max|d|", ("abs", 0.05))
        else:
            add("stroke_asymmetry_tip_deflection", None, v["stroke_asymmetry_tip_deflection"][k],
                "Fig. 5.2: symmetry 'broken' at n = 1.5 (taken as > 0.05)", (">", 0.05))
        add("mean_height_forward_minus_backward_over_L", None, v["mean_height_forward_minus_backward_over_L"][k],
            "Fig. 5.2: at n = 1.5 'lower profile during the forward stroke' (< 0); ~0 when symmetric",
            ("<", 0) if n > 1.2 + 1e-9 else None)
        for q, note in (("max_tip_deflection_over_L", "Fig. 5.3a: 'very limited difference in phase and amplitude'"),
                        ("phase_lag_tip_deflection_deg", "Fig. 5.3a"),
                        ("max_tip_angular_speed_rad_per_T", "Fig. 5.3b: max TAS decreases with n"),
                        ("max_curvature_L", "Fig. 5.4a: max curvature increases with n, more for n < 1"),
                        ("mts_max_propagation_over_L", "Fig. 5.4b: relocation in all cases, no significant difference"),
                        ("mts_stroke_difference", "Fig. 5.4b: at n = 1.5 the MTS varies differently in the two strokes; max|m(t)-m(t+T/2)|/max m"),
                        ("osi_area_fraction_below_0.5", "Fig. 5.8: larger affected area with n"),
                        ("osi_min", "Fig. 5.8: smaller OSI values with n"),
                        ("osi_mirror_asymmetry", "Fig. 5.8: asymmetric OSI at n = 1.5")):
            add(q, None, v[q][k], note)
        thesis = THESIS_WSS_MAX[1] if abs(n - THESIS_WSS_MAX[0]) < 1e-9 else None
        add("wss_decrease_percent", thesis, v["wss_decrease_percent"][k],
            "Fig. 5.7b: time-averaged decrease of the average WSS; 24.3 % at n = 0.7 (the maximum)")
        add("fraction_of_cycle_wss_below_reference", None, v["fraction_of_cycle_wss_below_reference"][k],
            "Fig. 5.7a: a decrease for all n (taken as > 0.8 of the cycle: near the flow reversals both are ~0)", (">", 0.8))
        add("periodic", None, v["periodic"][k], "1 = the run reached the periodic tolerance (else the last cycle is still transient)")


def sweep_rows(cmp, members, ns, v):
    add = lambda q, t, r, note, check=None: cmp.add(q, "n sweep", t, r, note, SEC, check)  # noqa: E731
    if len(members) < 3:  # trends and extrema need at least three n
        return
    d = v["max_tip_deflection_over_L"]
    add("max_tip_deflection_spread_over_mean", None, cc.ratio(np.ptp(d), np.mean(d)),
        "Fig. 5.3a: 'only a very limited difference in amplitude' (taken as < 0.1)", ("<", 0.1))
    add("phase_lag_tip_deflection_spread_deg", None, float(np.ptp(v["phase_lag_tip_deflection_deg"])),
        "Fig. 5.3a: 'very limited difference in the phase' (taken as < 10 deg)", ("abs", 10))
    add("trend_max_TAS_vs_n", None, cc.trend(v["max_tip_angular_speed_rad_per_T"]), "Fig. 5.3b: decreasing", ("==", "decreasing"))
    add("trend_max_curvature_vs_n", None, cc.trend(v["max_curvature_L"]), "Fig. 5.4a: increasing", ("==", "increasing"))
    add("mts_max_propagation_spread_over_L", None, float(np.ptp(v["mts_max_propagation_over_L"])),
        "Fig. 5.4b: 'no significant difference' (taken as <= 0.1 L = one node at N = 10)", ("abs", 0.1))
    add("trend_osi_area_fraction_vs_n", None, cc.trend(v["osi_area_fraction_below_0.5"]), "Fig. 5.8: increasing", ("==", "increasing"))
    add("trend_osi_min_vs_n", None, cc.trend(v["osi_min"]), "Fig. 5.8: 'smaller OSI value' with n: decreasing", ("==", "decreasing"))
    wss = v["wss_decrease_percent"]
    k_max = int(np.nanargmax(wss))
    add("n_of_max_wss_decrease", THESIS_WSS_MAX[0], float(ns[k_max]), "Fig. 5.7b: maximum at n = 0.7", ("abs", 1e-9))
    add("max_wss_decrease_percent", THESIS_WSS_MAX[1], float(wss[k_max]), "Fig. 5.7b: 24.3 %")
    i05, i10, i15 = at(ns, 0.5), at(ns, 1.0), at(ns, 1.5)
    if i05 is not None and i10 is not None:
        add("wss_decrease_n0.5_minus_n1.0_percent", None, float(wss[i05] - wss[i10]),
            "5.5 (3): shear-thinning decreases WSS more than Newtonian (> 0)", (">", 0))
    if i10 is not None and i15 is not None:
        add("wss_decrease_n1.0_minus_n1.5_percent", None, float(wss[i10] - wss[i15]),
            "5.5 (3): shear-thickening decreases WSS least (> 0)", (">", 0))
    high = ns >= 0.7 - 1e-9
    if high.sum() >= 3:
        add("wss_decrease_linearity_R2_n>=0.7", None, cc.linearity_r2(ns[high], wss[high]),
            "Fig. 5.7b: 'drops almost linearly with n' for n > 0.7 (taken as R^2 > 0.9)", (">", 0.9))
    k = v["max_curvature_L"]
    if i05 is not None and i10 is not None and i15 is not None:
        add("max_curvature_slope_ratio_(n<1)/(n>1)", None, cc.ratio(k[i10] - k[i05], k[i15] - k[i10]),
            "Fig. 5.4a: increase 'more significant when shear thinning' (> 1)", (">", 1))
    if i15 is not None and len(members) > 1:
        others = np.delete(np.arange(len(members)), i15)
        for q, note in (("mts_stroke_difference", "Fig. 5.4b: MTS differs between strokes at n = 1.5 (> 0)"),
                        ("osi_mirror_asymmetry", "Fig. 5.8: OSI asymmetric at n = 1.5 (> 0)"),
                        ("stroke_asymmetry_tip_deflection", "Fig. 5.2: symmetry broken only at n = 1.5 (> 0)")):
            add(f"{q}_n1.5_minus_max_others", None, float(v[q][i15] - np.nanmax(v[q][others])),
                note.replace("(> 0)", "(taken as > 0.05)"), (">", 0.05))


# ---------------------------------------------------------------- figures


def figures(members, ns, out):
    labels = [f"n = {n:g}" for n in ns]
    cc.superposition_grid(members, labels, out, "fig5_2_superposition_n", "Fig. 5.2: superpositions of the cilium profile for various n")
    cc.family_figure(members, labels, [("tip_deflection_over_L", "tip deflection / L", True, "(a) tip deflection"),
                                       ("tip_angular_speed_rad_per_T", "TAS [rad / T]", False, "(b) tip angular speed")],
                     out, "fig5_3_tip_deflection_tas_n", "Fig. 5.3: tip deflection (a) and TAS (b) for various n")
    cc.flow_grid(members, labels, "Q", out, "fig5_5_flow_patterns_n",
                 "cf. Fig. 5.5: streamlines (u_x, u_z) and Q through the cilium's base for various n")
    cc.flow_grid(members, labels, "u", out, "fig5_6_u_contours_n",
                 "cf. Fig. 5.6: u_x scaled by its largest magnitude in each snapshot, for various n")
    cc.family_figure(members, labels, [("max_curvature_L", "max curvature kappa L", False, "(a) maximal curvature"),
                                       ("mts_location_over_L", "MTS location / L", False, "(b) MTS location")],
                     out, "fig5_4_curvature_mts_n", "Fig. 5.4: maximal curvature (a) and MTS location (b) for various n")
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4))
    cc.wss_axes(axes[0], members, labels)
    axes[0].set_title("(a) average WSS with (solid) and without (dashed) cilia", fontsize=9)
    cc.scalar_axes(axes[1], ns, [m.value("wss_decrease_percent") for m in members], "power-law index n", "WSS decrease [%]")
    axes[1].plot([THESIS_WSS_MAX[0]], [THESIS_WSS_MAX[1]], "r*", ms=10, label="thesis: 24.3 % at n = 0.7 (max)")
    axes[1].legend(fontsize=7)
    axes[1].set_title("(b) time-averaged decrease", fontsize=9)
    fig.suptitle("Fig. 5.7: average WSS for various n", fontsize=10)
    fig.tight_layout()
    cc.save(fig, out, "fig5_7_wss_n")
    cc.osi_grid(members, labels, out, "fig5_8_osi_n", "Fig. 5.8: OSI distributions for various n")
    v = measures(members)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.3))
    cc.scalar_axes(axes[0], ns, v["stroke_asymmetry_tip_deflection"], "n", "stroke asymmetry of tip deflection")
    axes[0].set_title("cf. Fig. 5.2: symmetry broken at n = 1.5", fontsize=9)
    cc.scalar_axes(axes[1], ns, v["max_tip_deflection_over_L"], "n", "maximal tip deflection / L")
    axes[1].set_title("cf. Fig. 5.3a", fontsize=9)
    cc.scalar_axes(axes[2], ns, v["max_tip_angular_speed_rad_per_T"], "n", "max TAS [rad / T]")
    axes[2].set_title("cf. Fig. 5.3b", fontsize=9)
    fig.suptitle("Scalars vs the power-law index n (no single thesis figure)", fontsize=10)
    fig.tight_layout()
    cc.save(fig, out, "fig5_scalars_vs_n")


FACTS = """\
## Known differences of this reproduction (read before the table)

* **Resolution.** 10 cells per cilium length in the quick/smoke profiles (thesis: 60). The IB delta width
  h = dx = 0.6 um is 6x the cilium radius: a thicker effective cilium (slender-body drag ~ 1/ln(L/h),
  up to ~1.8x more drag), which raises the deflection and the WSS decrease. MTS location resolved to 0.1 L.
* **Lattice.** BGK as in the thesis (chapter 4 runs MRT with tau = 2 and the magic rates); power-law tau
  kept inside [0.5 + 1e-3, 10] (solver/lbm/model.hpp), which bounds the shear-thinning viscosity where the
  shear rate vanishes (tip region, symmetry plane).
* **Power-law choices** (solver/cilium/parameters.hpp; the thesis keeps 'the other physical parameters the
  same as the Newtonian case'): u0 = Re nu / D and the frequency f (Wo) from the Newtonian nu for every n;
  the consistency m from eq. 114, m = u0^(2-n) D^n / Re_PL (= nu at n = 1); the drive amplitude A from the
  steady profile eq. 115 with its centre velocity u0.
* **Cilium model** as in chapter 4: basal spring M = L (k theta + |alpha| theta|theta|) (force_at_length
  units, STIFFENING quadratic term chosen by comparison with the thesis: as printed, alpha < 0, the cilium
  collapsed onto the wall in the first period; alpha = 0 gives about +-28 deg basal rotation), excess linear
  density rho_d = (rho_c - rho) pi d^2/4, K_s = 1e-7 N (not in the thesis).
* **Periodicity.** A case with periodic = 0 stopped before the cycle-to-cycle change fell below the
  tolerance (or was run for one period only): its 'recorded cycle' still carries the start-up transient,
  which shows as stroke asymmetry and a one-sided OSI map that are not the n = 1.5 effect of Fig. 5.2.
* **Qualitative claims** are turned into measured numbers with the threshold in the note
  ('[verdict: ...]'); Fig. 5.1 (the power-law channel validation), 5.5 and 5.6 (flow patterns, u contours)
  need field data these case files do not hold and are not reproduced here.
"""


REASONS = """\
## Likely reasons for the differences

* **Magnitudes** (WSS decrease, OSI area, curvature) inherit the chapter-4 differences of the coarse
  profile: the IB cilium at h = 6 radii blocks more of the near-wall flow, so the WSS decrease is larger
  than the thesis's 24.3 % at every n; compare the n = 1.0 case with the chapter-4 report.
* **The n-dependence** is a small effect on top of that (the thesis reports 'very limited' differences in
  the tip deflection): the measured trends are only meaningful for cases with periodic = 1; the ordering
  of WSS decrease with n is set by the near-wall viscosity, which in this reproduction follows from the
  choice m = u0^(2-n) D^n / Re_PL with the Newtonian u0 and from the tau clamp of the power-law collision.
* **Stroke symmetry at n = 1.5.** A start-up transient (periodic = 0) also shows as asymmetry, so read the
  stroke-asymmetry rows together with 'periodic'. Where every case is periodic and the n = 1.5 strokes
  still mirror each other, the thesis's broken symmetry is not reproduced; possible reasons: the thesis
  states no periodicity criterion (its n = 1.5 cycle may still have carried the transient), its
  shear-thickening near-wall viscosity may differ from ours (m from eq. 114 with the Newtonian u0, tau
  clamped to [0.501, 10]), and the coarse IB cilium (h = 6 radii) damps the tip response.
"""


def main(argv):
    results_dir, report_path, cases, missing, cmp = cc.start(argv, "chapter5")
    members, ns = power_law_cases(cases)
    cc.clear_figures(os.path.join(results_dir, "figures"), "fig5_")
    if members:
        v = measures(members)
        setup_section(cmp, members)
        per_case_rows(cmp, members, ns, v)
        sweep_rows(cmp, members, ns, v)
        figures(members, ns, os.path.join(results_dir, "figures"))
    os.makedirs(results_dir, exist_ok=True)
    csv_path = os.path.join(results_dir, "comparison.csv")
    cmp.write(csv_path)
    cc.write_report(cmp, csv_path, report_path, cases, missing, results_dir, "chapter5.py",
                    "Chapter 5 reproduction: a primary cilium in an oscillating power-law fluid", FACTS, REASONS)


if __name__ == "__main__":
    main(sys.argv)
