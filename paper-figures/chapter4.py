"""Thesis chapter 4 (a primary cilium in an oscillating Newtonian channel flow): comparison
table, report and figures from the case folders of reproductions/chapter4/cases.txt.

usage: /usr/bin/python3 paper-figures/chapter4.py RESULTS_DIR REPORT_PATH
  RESULTS_DIR  e.g. results/chapter4/quick (one folder per case, see reproductions/sweep.sh)
  REPORT_PATH  e.g. reproductions/chapter4/REPORT.md
Writes RESULTS_DIR/comparison.csv, REPORT_PATH and RESULTS_DIR/figures/*.{png,pdf}.
Missing cases (a sweep still running) are skipped and listed in the report.
"""
import os
import sys

import numpy as np

import cilium_common as cc
from cilium_common import plt

# Eq. 106: delta_m* = a - b c^Re_peak; eq. 107: delta_m* = sum_k p_k Wo^k (as printed).
EQ106 = (0.93378, 0.93256, 9.1352e-6)
EQ107 = (0.3525, 3.5869, -7.2810, 5.0141, -1.1905)

GROUPS = {  # the sweeps of 4.3: case names and the scene key that varies
    "Re_peak": (["re_0.05", "re_0.10", "re_0.15", "baseline", "re_0.30", "re_0.40"], "flow.reynolds_peak"),
    "Wo": (["wo_0.4", "wo_0.6", "wo_0.8", "wo_1.0", "wo_1.2", "wo_1.5"], "flow.womersley"),
    "L*": (["length_1_6", "baseline", "length_1_3"], "geometry.length_ratio"),
    "L_d*": (["spacing_0.5", "spacing_1.0", "baseline", "spacing_3.0"], "geometry.spacing_x_ratio"),
}


def eq106(re):
    a, b, c = EQ106
    return a - b * c ** np.asarray(re, float)


def eq107(wo):
    return np.polyval(EQ107[::-1], np.asarray(wo, float))


def max_deflection(case):
    return cc.deflection_amplitude(case.cycle)


def group(cases, key):
    names, param = GROUPS[key]
    members = [cases[n] for n in names if n in cases]
    return members, np.array([m.param(param) for m in members])


def label(key, value):
    return f"{key} = {value:.3g}"


# ---------------------------------------------------------------- the setup (Table 4.1, 4.2, 4.3)

TABLE_4_1 = [
    ("plate_distance_m", "geometry.plate_distance", 24e-6, "Table 4.1 D"),
    ("cilium_diameter_m", "cilium.diameter", 0.2e-6, "Table 4.1 d"),
    ("fluid_density_kg_m3", "fluid.density", 1000.0, "Table 4.1"),
    ("cilium_density_kg_m3", "cilium.density", 1110.0, "Table 4.1"),
    ("viscosity_m2_s", "fluid.viscosity", 1.2e-6, "Table 4.1"),
    ("bending_rigidity_Nm2", "cilium.bending", 1.5e-23, "Table 4.1 K_b"),
    ("spring_k_N_per_rad", "cilium.spring_k", 4.6e-12, "Table 4.1 k (read as force at the cilium length)"),
]


def effective_alpha(case):
    """The quadratic spring constant the run applies (solver/cilium/parameters.hpp SpringQuadratic)."""
    alpha, mode = case.param("cilium.spring_alpha"), case.scene.get("cilium.spring_quadratic", "stiffening")
    return {"stiffening": abs(alpha), "none": 0.0}.get(mode, alpha)


def setup_section(cmp, cases):
    sec = "Setup (inputs vs Table 4.1 and the case definitions)"
    if "baseline" in cases:
        case = cases["baseline"]
        cc.setup_rows(cmp, case, sec, TABLE_4_1 + [
            ("Re_peak", "flow.reynolds_peak", 0.2, "4.2"), ("Wo", "flow.womersley", 0.6, "4.2"),
            ("L*", "geometry.length_ratio", 0.25, "4.2"), ("L_d*", "geometry.spacing_x_ratio", 2.0, "4.2"),
            ("W_d*", "geometry.spacing_y_ratio", 0.8, "4.2")])
        cmp.add("spring_alpha_N_per_rad2", case.name, -1e-10, effective_alpha(case),
                f"Table 4.1 alpha; applied value (spring_quadratic = {case.scene.get('cilium.spring_quadratic', '?')}): "
                "as printed the cilium collapsed onto the wall in the first period (see the facts above)", sec)
        cmp.add("cells_per_length", case.name, 60, case.value("cells_per_length"),
                "thesis 3.4: dx = L/60 = cilium radius (INTERPRETATIONS.md: Cilium: grid unit of the grid "
                "study); quick/smoke: 10", sec)
        cmp.add("linear_density_kg_per_m", case.name, 8.72e-12,
                (case.param("cilium.density") - case.param("fluid.density")) * np.pi * case.param("cilium.diameter") ** 2 / 4,
                "Table 4.1 prints 8.72e-12; run: excess (rho_c - rho) pi d^2/4 (linear_density = excess)", sec)
    for name in GROUPS["Wo"][0]:
        if name in cases:
            cc.setup_rows(cmp, cases[name], sec, [("L_d*", "geometry.spacing_x_ratio", 1.5, "4.3.2"),
                                                  ("W_d*", "geometry.spacing_y_ratio", 0.6, "4.3.2"),
                                                  ("Re_peak", "flow.reynolds_peak", 0.2, "4.3.2")])
    for name in ("length_1_6", "length_1_3"):
        if name in cases:
            cc.setup_rows(cmp, cases[name], sec, [("L_d*", "geometry.spacing_x_ratio", 2.0, "4.3.3"),
                                                  ("W_d*", "geometry.spacing_y_ratio", 0.8, "4.3.3")])


# ---------------------------------------------------------------- 4.2 the baseline


def baseline_rows(cmp, case):
    c, s = case.cycle, case.summary
    sec, name = "4.2 baseline", case.name
    tail = cc.transient_note(case)
    add = lambda q, t, r, note, check=None: cmp.add(q, name, t, r, note + tail, sec, check)  # noqa: E731
    add("max_height_over_L", 0.79, s.get("max_height_over_L"), "Fig. 4.4a: 'maximal and average heights are 0.79L and 0.55L'")
    add("mean_height_over_L", 0.55, s.get("mean_height_over_L"), "Fig. 4.4a")
    add("max_basal_angle_deg", 14.2, s.get("max_basal_angle_deg"), "Fig. 4.4b: basal rotation between -14.2 and 14.2 deg")
    add("min_basal_angle_deg", -14.2, s.get("min_basal_angle_deg"), "Fig. 4.4b")
    add("phase_lag_basal_angle_deg", None, cc.fourier_lag_deg(c["phase"], c["basal_angle_deg"]),
        "Fig. 4.4b: 'distinct from the pressure-gradient waveform, rapid decrease after peaks' (no number); first-harmonic lag")
    add("basal_angle_fall_over_rise_time", None, cc.fall_over_rise(c["basal_angle_deg"]),
        "Fig. 4.4b: 'a rapid decrease after the value reaches its peaks' (< 1: peak-to-zero faster than zero-to-peak)", ("<", 1))
    add("stroke_asymmetry_tip_deflection", 0.0, cc.stroke_asymmetry(c["tip_deflection_over_L"]),
        "Fig. 4.2: 'totally symmetrical' strokes (0 = mirror symmetric); max|d(t)+d(t+T/2)|/max|d|", ("abs", 0.05))
    add("min_over_cycle_of_max_curvature_L", None, float(np.min(c["max_curvature_L"])),
        "Fig. 4.2: 'no straight cilium profile ... stressed all the time' (> 0 means never straight)", (">", 0.5))
    add("max_out_of_plane_y_over_L", 0.0, cc.max_out_of_plane(case), "Fig. 4.2: 'no out-of-plane cilium motion'", ("abs", 0.01))
    mid, tip = cc.section_lag_deg(case, 0.5), cc.section_lag_deg(case, 1.0)
    add("phase_lag_tip_minus_middle_deg", None, tip - mid,
        "Fig. 4.2: 'middle section leads ... obvious lag at the tip' (> 0 = tip lags); from 10 profile snapshots", (">", 0))
    states = c["stretch_state"]
    add("max_stretch_state", 2, float(np.max(states)),
        "Fig. 4.3: two stretch states (1, 2) in the baseline; state 3 only for L* = 1/3 (Fig. 4.25)", ("abs", 0))
    for k in (1, 2, 3):
        add(f"time_fraction_stretch_state_{k}", None, float(np.mean(states == k)), "Fig. 4.3 (no number in the thesis)")
    add("phase_lag_tip_deflection_deg", 90.0, cc.fourier_lag_deg(c["phase"], c["tip_deflection_over_L"]),
        "Fig. 4.5a: 'a phase lag (more than 1/4 oscillating cycle)': thesis value is the lower bound 90 deg", ("lower",))
    add("phase_lag_tip_angular_speed_deg", None, cc.fourier_lag_deg(c["phase"], c["tip_angular_speed_rad_per_T"]),
        "Fig. 4.5b: 'a very limited phase lag' in the TAS (no number; taken as |lag| < 15 deg)", ("abs", 15))
    add("deflection_at_TAS_peak_over_max_deflection", 0.0, cc.deflection_at_tas_peak(c),
        "Fig. 4.5b: TAS peaks 'when the cilium's deflection is around zero'", ("abs", 0.1))
    add("max_tip_deflection_over_L", float(eq106(case.param("flow.reynolds_peak"))), max_deflection(case),
        "thesis value: eq. 106 at this Re_peak (Fig. 4.14b); reproduced: half the peak-to-peak tip deflection")
    add("max_tip_angular_speed_rad_per_T", None, float(np.max(np.abs(c["tip_angular_speed_rad_per_T"]))), "Fig. 4.5b (no number)")
    add("mts_max_propagation_over_L", 0.56, float(np.max(c["mts_location_over_L"])),
        "Fig. 4.5c: 'propagation distance can be as far as 0.56L' (MTS on nodes: resolution 1/N)")
    add("mts_time_fraction_at_base", 0.5, cc.mts_time_at_base(c), "Fig. 4.5c: MTS at the base 'for roughly half of a flapping cycle'")
    add("mts_relocation_fraction_while_TAS_rises", 1.0, cc.mts_relocation_while_tas_rises(c),
        "Fig. 4.5c: relocation happens 'in the first halves of the strokes, where the TAS is increasing' (1 = always)", (">", 0.8))
    curvature_rows(add, c)
    add("wss_decrease_percent", 19.0, s.get("wss_decrease_percent"),
        "Fig. 4.11/4.17b: decrease of the average WSS; 'nearly 19%' at Re_peak = 0.2 (4.3.1)")
    add("fraction_of_cycle_wss_below_reference", 1.0, float(np.mean(c["wss_mean_Pa"] < c["wss_mean_reference_Pa"])),
        "Fig. 4.11: 'the presence of cilia reduces the average WSS' (taken as > 0.8 of the cycle: near the flow reversals both are ~0)", (">", 0.8))
    if case.osi is not None:
        add("osi_area_fraction_below_0.5", 0.5, s.get("osi_area_fraction_below_0.5"),
            "Fig. 4.12: affected region 'more than 50% of the wall area' (lower bound)", ("lower",))
        add("osi_min", None, s.get("osi_min"), "Fig. 4.12 (no number; 0.5 without cilium)")
        add("osi_deficit_front_over_side", None, cc.osi_front_vs_side(case.osi),
            "Fig. 4.12: regions in front of/behind the anchor more affected than those beside it (> 1), '8' shape", (">", 1))


def curvature_rows(add, c):
    sites = {k: c[f"curvature_{k}_L"] for k in "ABC"}
    peak = {k: float(np.max(np.abs(v))) for k, v in sites.items()}
    mean = {k: float(np.mean(np.abs(v))) for k, v in sites.items()}
    for k in "ABC":
        v = sites[k]
        add(f"max_abs_curvature_{k}_L", None, peak[k], f"Fig. 4.6b site {k} (s = {'ABC'.index(k) + 1}L/4)")
        add(f"mean_abs_curvature_{k}_L", None, mean[k], "Fig. 4.6b")
        add(f"phase_lag_curvature_{k}_deg", None, cc.fourier_lag_deg(c["phase"], v),
            "signed curvature, first harmonic vs the drive (sign convention of kappa arbitrary: +-180 deg ambiguous)")
        add(f"peak_lag_abs_curvature_{k}_deg", None, cc.magnitude_peak_lag_deg(c["phase"], v, c["drive_over_A"]),
            "|kappa| peaks vs |dp/dx| peaks by cross-correlation, in (-90, 90]")
    lags = {k: abs(cc.magnitude_peak_lag_deg(c["phase"], sites[k], c["drive_over_A"])) for k in "ABC"}
    add("abs_curvature_peak_lag_A_minus_min_BC_deg", None, lags["A"] - min(lags["B"], lags["C"]),
        "Fig. 4.6b: site A 'almost in synchronization' with dp/dx, 'obvious phase difference' at B, C (< 0)", ("<", 0))
    add("max_curvature_A_over_C", None, cc.ratio(peak["A"], peak["C"]),
        "Fig. 4.6b: 'significantly lower maximal curvature at Site A' (thesis: < 1)", ("<", 1))
    add("max_curvature_C_over_B", None, cc.ratio(peak["C"], peak["B"]), "Fig. 4.6b: 'Site C has the largest maximal curvature' (> 1)", (">", 1))
    add("mean_curvature_C_over_B", None, cc.ratio(mean["C"], mean["B"]), "Fig. 4.6b: average curvature of C lower than B (< 1)", ("<", 1))


# ---------------------------------------------------------------- 4.3 the sweeps


def per_case(cmp, sec, members, quantity, values, thesis=None, note="", check=None):
    for k, (case, value) in enumerate(zip(members, values)):
        t = None if thesis is None else thesis[k]
        cmp.add(quantity, case.name, t, value, note + cc.transient_note(case), sec, check if t is not None else None)


def sweep_scalars(members):
    out = {
        "max_tip_deflection_over_L": [max_deflection(m) for m in members],
        "phase_lag_tip_deflection_deg": [cc.fourier_lag_deg(m.cycle["phase"], m.cycle["tip_deflection_over_L"]) for m in members],
        "phase_lag_tip_angular_speed_deg": [cc.fourier_lag_deg(m.cycle["phase"], m.cycle["tip_angular_speed_rad_per_T"]) for m in members],
        "max_tip_angular_speed_rad_per_T": [float(np.max(np.abs(m.cycle["tip_angular_speed_rad_per_T"]))) for m in members],
        "max_tip_angular_speed_rad_per_s": [float(np.max(np.abs(m.cycle["tip_angular_speed_rad_per_s"]))) for m in members],
        "max_curvature_L": [float(np.max(m.cycle["max_curvature_L"])) for m in members],
        "mts_max_propagation_over_L": [float(np.max(m.cycle["mts_location_over_L"])) for m in members],
        "mts_time_fraction_at_base": [cc.mts_time_at_base(m.cycle) for m in members],
        "wss_decrease_percent": [m.value("wss_decrease_percent") for m in members],
        "osi_area_fraction_below_0.5": [m.value("osi_area_fraction_below_0.5") for m in members],
        "osi_std": [cc.osi_unevenness(m.osi) if m.osi is not None else float("nan") for m in members],
        "max_stretch_state": [float(np.max(m.cycle["stretch_state"])) for m in members],
        "trajectory_opening_over_L": [cc.trajectory_opening(m.cycle) for m in members],
    }
    return {k: np.array(v, float) for k, v in out.items()}


def re_rows(cmp, cases):
    members, re = group(cases, "Re_peak")
    if not members:
        return
    sec, v = "4.3.1 Re_peak", sweep_scalars(members)
    per_case(cmp, sec, members, "max_tip_deflection_over_L", v["max_tip_deflection_over_L"], eq106(re), "Fig. 4.14b: thesis value = eq. 106; reproduced: half the peak-to-peak tip deflection")
    per_case(cmp, sec, members, "phase_lag_tip_deflection_deg", v["phase_lag_tip_deflection_deg"], None,
             "Fig. 4.14a: 'varying Re_peak will not change the phases'")
    per_case(cmp, sec, members, "max_tip_angular_speed_rad_per_T", v["max_tip_angular_speed_rad_per_T"], None, "Fig. 4.15: TAS increases with Re_peak")
    per_case(cmp, sec, members, "max_curvature_L", v["max_curvature_L"], None, "Fig. 4.16a: larger curvature at higher Re_peak")
    thesis_mts = [{0.05: 0.42, 0.2: 0.56, 0.3: 0.62}.get(round(r, 3)) for r in re]
    per_case(cmp, sec, members, "mts_max_propagation_over_L", v["mts_max_propagation_over_L"], thesis_mts,
             "Fig. 4.16b: 0.42L at Re 0.05, 0.62L at 0.3 (0.56L at 0.2, 4.2)")
    per_case(cmp, sec, members, "mts_time_fraction_at_base", v["mts_time_fraction_at_base"], None, "Fig. 4.16b: time at the base decreases with Re_peak")
    per_case(cmp, sec, members, "trajectory_opening_over_L", v["trajectory_opening_over_L"], None,
             "Fig. 4.13: strokes overlap at Re 0.05, differ more with Re, '8' above 0.2")
    thesis_wss = [19.0 if abs(r - 0.2) < 1e-9 else None for r in re]
    per_case(cmp, sec, members, "wss_decrease_percent", v["wss_decrease_percent"], thesis_wss, "Fig. 4.17b: maximum 'nearly 19%' at Re 0.2")
    per_case(cmp, sec, members, "osi_area_fraction_below_0.5", v["osi_area_fraction_below_0.5"], None, "Fig. 4.18: larger affected region at higher Re")
    if len(members) >= 3:  # a sweep claim needs points on both sides of the baseline
        cmp.add("phase_lag_tip_deflection_spread_deg", "Re sweep", 0.0, float(np.ptp(v["phase_lag_tip_deflection_deg"])),
                "Fig. 4.14a: same phase at every Re_peak (spread max-min)", sec, ("abs", 10))
        cmp.add("Re_peak_of_max_wss_decrease", "Re sweep", 0.2, float(re[int(np.nanargmax(v["wss_decrease_percent"]))]),
                "Fig. 4.17b: decrease rises then falls, turning point Re 0.2", sec, ("abs", 1e-9))
        for q, claim in (("max_tip_deflection_over_L", "increasing"), ("max_tip_angular_speed_rad_per_T", "increasing"),
                         ("max_curvature_L", "increasing"), ("mts_max_propagation_over_L", "increasing"),
                         ("osi_area_fraction_below_0.5", "increasing")):
            cmp.add(f"trend_{q}_vs_Re", "Re sweep", None, cc.trend(v[q]), f"thesis: {claim} with Re_peak", sec, ("==", claim))
    if len(members) >= 3:
        a, b, c, rms = cc.fit_saturating_exponential(re, v["max_tip_deflection_over_L"])
        for q, t, r in (("eq106_a", EQ106[0], a), ("eq106_b", EQ106[1], b), ("eq106_c", EQ106[2], c)):
            cmp.add(q, "Re sweep", t, r, f"eq. 106 delta_m* = a - b c^Re fitted to the {len(members)} reproduced points (rms {rms:.3g})", sec)
        cmp.add("eq106_curve_rms_difference_over_L", "Re sweep", 0.0,
                float(np.sqrt(np.mean((v["max_tip_deflection_over_L"] - eq106(re)) ** 2))),
                "rms of reproduced max tip deflection minus the thesis's eq. 106 curve (taken as < 0.1 L)", sec, ("abs", 0.1))
        cmp.add("eq106_minus_ln_c", "Re sweep", -np.log(EQ106[2]), -np.log(c),
                "eq. 106 written as a - b exp(-Re / Re_s): 1/Re_s = -ln c, the rate the deflection saturates with", sec)


def wo_rows(cmp, cases):
    members, wo = group(cases, "Wo")
    if not members:
        return
    sec, v = "4.3.2 Wo", sweep_scalars(members)
    per_case(cmp, sec, members, "max_tip_deflection_over_L", v["max_tip_deflection_over_L"], eq107(wo), "Fig. 4.20a: thesis value = eq. 107; reproduced: half the peak-to-peak tip deflection")
    lag_thesis = [None if w <= 0.4 + 1e-9 else 0.6 * 180 for w in wo]
    per_case(cmp, sec, members, "phase_lag_tip_deflection_deg", v["phase_lag_tip_deflection_deg"], lag_thesis,
             "Fig. 4.20b: about 0.6 pi = 108 deg for Wo > 0.4; minimal at Wo = 0.4")
    per_case(cmp, sec, members, "max_tip_angular_speed_rad_per_T", v["max_tip_angular_speed_rad_per_T"], None, "Fig. 4.21a, per drive period")
    per_case(cmp, sec, members, "max_tip_angular_speed_rad_per_s", v["max_tip_angular_speed_rad_per_s"], None,
             "Fig. 4.21a: TAS amplitude varies only slightly with Wo (per second: the period changes with Wo)")
    per_case(cmp, sec, members, "max_curvature_L", v["max_curvature_L"], None, "Fig. 4.21b: decreases with Wo")
    per_case(cmp, sec, members, "mts_max_propagation_over_L", v["mts_max_propagation_over_L"], None, "Fig. 4.21c: decreases with Wo")
    per_case(cmp, sec, members, "wss_decrease_percent", v["wss_decrease_percent"], None, "Fig. 4.22b: drops almost linearly with Wo")
    per_case(cmp, sec, members, "osi_area_fraction_below_0.5", v["osi_area_fraction_below_0.5"], None, "Fig. 4.23: larger affected region at lower Wo")
    if len(members) >= 3:
        cmp.add("Wo_of_min_phase_lag", "Wo sweep", 0.4, float(wo[int(np.argmin(v["phase_lag_tip_deflection_deg"]))]), "Fig. 4.20b: minimal lag at Wo = 0.4", sec, ("abs", 1e-9))
        tas = v["max_tip_angular_speed_rad_per_s"]
        cmp.add("TAS_amplitude_spread_over_mean", "Wo sweep", None, cc.ratio(np.ptp(tas), np.mean(tas)),
                "Fig. 4.21a: 'only varies slightly' (taken as < 0.2); TAS in rad/s (in rad per period it scales ~1/Wo^2)", sec, ("<", 0.2))
        for q, claim in (("max_tip_deflection_over_L", "decreasing"), ("max_curvature_L", "decreasing"),
                         ("mts_max_propagation_over_L", "decreasing"), ("wss_decrease_percent", "decreasing"),
                         ("osi_area_fraction_below_0.5", "decreasing")):
            cmp.add(f"trend_{q}_vs_Wo", "Wo sweep", None, cc.trend(v[q]), f"thesis: {claim} with Wo", sec, ("==", claim))
        ref = np.array([np.mean(m.cycle["wss_mean_reference_Pa"]) for m in members])
        cmp.add("reference_wss_spread_over_mean", "Wo sweep", 0.0, cc.ratio(np.ptp(ref), np.mean(ref)),
                "Fig. 4.22a: without cilia the phasic average WSS does not vary with Wo", sec, ("abs", 0.05))
    if len(members) >= 3:
        cmp.add("wss_decrease_linearity_R2", "Wo sweep", 1.0, cc.linearity_r2(wo, v["wss_decrease_percent"]),
                "Fig. 4.22b: 'drops almost linearly with the Wo'", sec, (">", 0.9))
        cmp.add("eq107_curve_rms_difference_over_L", "Wo sweep", 0.0,
                float(np.sqrt(np.mean((v["max_tip_deflection_over_L"] - eq107(wo)) ** 2))),
                "rms of reproduced max tip deflection minus the thesis's eq. 107 curve (taken as < 0.1 L)", sec, ("abs", 0.1))
        coef, rms = cc.fit_polynomial(wo, v["max_tip_deflection_over_L"], 4)
        for k, t in enumerate(EQ107):
            r = coef[k] if k < len(coef) else float("nan")
            cmp.add(f"eq107_p{k}", "Wo sweep", t, r, f"eq. 107 coefficient of Wo^{k}, degree-{len(coef) - 1} least squares on {len(members)} points (rms {rms:.3g}); "
                    "5 coefficients on 6 points are ill-conditioned: compare the curves (eq107_curve_rms_difference)", sec)


def length_rows(cmp, cases):
    members, lstar = group(cases, "L*")
    if not members:
        return
    sec, v = "4.3.3 L*", sweep_scalars(members)
    lengths_um = np.array([m.param("geometry.length_ratio") * m.param("geometry.plate_distance", 24e-6) * 1e6 for m in members])
    per_case(cmp, sec, members, "max_tip_deflection_um", v["max_tip_deflection_over_L"] * lengths_um, None, "Fig. 4.26a: longer cilium deflects more (unscaled)")
    per_case(cmp, sec, members, "max_tip_deflection_over_L", v["max_tip_deflection_over_L"], None, "Fig. 4.26b: scaled deflections 'very close'")
    per_case(cmp, sec, members, "phase_lag_tip_deflection_deg", v["phase_lag_tip_deflection_deg"], None,
             "Fig. 4.26a: smaller lag at L* = 1/6, none between 1/4 and 1/3")
    per_case(cmp, sec, members, "phase_lag_tip_angular_speed_deg", v["phase_lag_tip_angular_speed_deg"], None, "Fig. 4.26c: as the deflection")
    per_case(cmp, sec, members, "max_tip_angular_speed_rad_per_T", v["max_tip_angular_speed_rad_per_T"], None, "Fig. 4.26c: TAS decreases for a longer cilium")
    per_case(cmp, sec, members, "max_curvature_L", v["max_curvature_L"], None, "Fig. 4.27 (kappa L)")
    per_case(cmp, sec, members, "max_curvature_per_um", v["max_curvature_L"] / lengths_um, None,
             "Fig. 4.27: increases nonlinearly with L*: dramatic 1/6 -> 1/4, limited 1/4 -> 1/3")
    per_case(cmp, sec, members, "mts_max_propagation_over_L", v["mts_max_propagation_over_L"], None, "Fig. 4.28b: rises 1/6 -> 1/4, drops at 1/3")
    per_case(cmp, sec, members, "max_stretch_state", v["max_stretch_state"], [3 if abs(x - 1 / 3) < 1e-6 else 2 for x in lstar],
             "Fig. 4.3/4.25: third stretch state only for the long cilium L* = 1/3", ("abs", 0))
    per_case(cmp, sec, members, "wss_decrease_percent", v["wss_decrease_percent"], None, "Fig. 4.29b: increases monotonically with L*")
    per_case(cmp, sec, members, "osi_area_fraction_below_0.5", v["osi_area_fraction_below_0.5"], None, "Fig. 4.30: medium length affects OSI more than short")
    if len(members) >= 3:
        cmp.add("trend_wss_decrease_vs_L*", "L* sweep", None, cc.trend(v["wss_decrease_percent"]), "thesis: increasing with L*", sec, ("==", "increasing"))
        cmp.add("trend_max_tip_deflection_um_vs_L*", "L* sweep", None, cc.trend(v["max_tip_deflection_over_L"] * lengths_um), "thesis: increasing", sec, ("==", "increasing"))
    if len(members) == 3:
        k = v["max_curvature_L"] / lengths_um
        cmp.add("max_curvature_increase_ratio_(1/4-1/6)/(1/3-1/4)", "L* sweep", None, cc.ratio(k[1] - k[0], k[2] - k[1]),
                "Fig. 4.27: 'dramatic' first step, 'very limited' second step (>> 1, taken as > 2); kappa in 1/um", sec, (">", 2))


def spacing_rows(cmp, cases):
    members, ld = group(cases, "L_d*")
    if not members:
        return
    sec, v = "4.3.4 L_d*", sweep_scalars(members)
    for q, note in (("max_tip_deflection_over_L", "Fig. 4.31a"), ("max_curvature_L", "Fig. 4.32a"),
                    ("mts_max_propagation_over_L", "Fig. 4.32b"), ("max_tip_angular_speed_rad_per_T", "Fig. 4.31b")):
        per_case(cmp, sec, members, q, v[q], None, f"{note}: increases with L_d* up to 2, nearly identical for L_d* >= 2")
    per_case(cmp, sec, members, "wss_decrease_percent", v["wss_decrease_percent"], [50.0 if abs(x - 0.5) < 1e-9 else None for x in ld],
             "Fig. 4.34b: 'more than 50%' at L_d* = 0.5 (lower bound); sharper decrease for denser arrays", ("lower",))
    per_case(cmp, sec, members, "osi_area_fraction_below_0.5", v["osi_area_fraction_below_0.5"], None, "Fig. 4.35 (subregion shapes, no number)")
    two, three = [np.argmin(np.abs(ld - x)) if np.any(np.abs(ld - x) < 1e-9) else None for x in (2.0, 3.0)]
    if two is not None and three is not None:
        for q in ("max_tip_deflection_over_L", "max_curvature_L", "mts_max_propagation_over_L"):
            rel = cc.ratio(abs(v[q][three] - v[q][two]), abs(v[q][two]))
            cmp.add(f"{q}_change_Ld2_to_Ld3", "L_d* sweep", 0.0, rel, "4.3.4: 'nearly identical' for L_d* >= 2 (relative change, taken as < 0.1)", sec, ("abs", 0.1))
    if len(members) >= 3:
        cmp.add("trend_wss_decrease_vs_L_d*", "L_d* sweep", None, cc.trend(v["wss_decrease_percent"]), "thesis: decreasing (denser array: lower WSS)", sec, ("==", "decreasing"))


def summary_rows(cmp, cases):
    """4.4 conclusions (4)-(5): spread of WSS decrease over spacing vs over deflection span, OSI unevenness."""
    sec = "4.4 summary"
    re_members, _ = group(cases, "Re_peak")
    ld_members, _ = group(cases, "L_d*")
    if len(re_members) >= 3 and len(ld_members) >= 3:
        spread_re = float(np.ptp([m.value("wss_decrease_percent") for m in re_members]))
        spread_ld = float(np.ptp([m.value("wss_decrease_percent") for m in ld_members]))
        cmp.add("wss_decrease_spread_Re_over_spread_Ld", "sweeps", None, cc.ratio(spread_re, spread_ld),
                "4.4 (4): deflection span plays a marginal role compared with spacing (<< 1, taken as < 0.5)", sec, ("<", 0.5))
    if len(re_members) >= 3:
        v = sweep_scalars(re_members)
        with np.errstate(invalid="ignore", divide="ignore"):
            r = float(np.corrcoef(v["max_tip_deflection_over_L"], v["osi_std"])[0, 1]) if len(re_members) > 2 else float("nan")
        cmp.add("corr_deflection_vs_osi_std_Re_sweep", "Re sweep", None, r, "4.4 (5): larger deflection -> more uneven OSI (> 0)", sec, (">", 0))


# ---------------------------------------------------------------- figures


def baseline_figures(case, out):
    c = case.cycle
    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    cc.draw_superposition(ax, case, f"Fig. 4.2 {case.name}: forward and backward strokes")
    ax.legend(fontsize=7)
    cc.save(fig, out, "fig4_2_superposition")
    stretch_state_figure(case, out, "fig4_3_stretch_states", "Fig. 4.3: stretch states (red/blue: sign of the curvature)")
    cc.family_figure([case], [case.name], [("height_over_L", "height / L", False, "(a) height"),
                                            ("basal_angle_deg", "basal angle [deg]", False, "(b) basal rotation")],
                     out, "fig4_4_height_basal_angle", "Fig. 4.4: scaled height (a) and basal rotation angle (b)")
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.2))
    for ax, (col, yl, title) in zip(axes, [("tip_deflection_over_L", "tip deflection / L", "(a)"),
                                          ("tip_angular_speed_rad_per_T", "TAS [rad / T]", "(b)"),
                                          ("mts_location_over_L", "MTS location / L", "(c)")]):
        ax.plot(c["phase"], c[col], lw=1.3, label=col)
        twin = ax.twinx()
        twin.plot(c["phase"], c["drive_over_A"], "k--", lw=0.8)
        twin.set_ylabel("dp/dx / A (dashed)")
        ax.set_xlabel("t / T")
        ax.set_ylabel(yl)
        ax.set_title(title, fontsize=9)
    fig.suptitle("Fig. 4.5: tip deflection (a), tip angular speed (b), MTS location (c), with the normalised drive", fontsize=10)
    fig.tight_layout()
    cc.save(fig, out, "fig4_5_tip_tas_mts")
    fig, (site_ax, ax) = plt.subplots(1, 2, figsize=(7, 3.4), gridspec_kw={"width_ratios": [1, 3]})
    site_ax.plot([0, 0], [0, 1], "k", lw=2)
    for k in "ABC":
        z = ("ABC".index(k) + 1) / 4
        site_ax.plot(0, z, "o", ms=7)
        site_ax.text(0.08, z, f"{k}: s = {z:g} L", va="center", fontsize=8)
    site_ax.set_xlim(-0.3, 0.6)
    site_ax.axis("off")
    site_ax.set_title("Fig. 4.6a: sites", fontsize=9)
    for k in "ABC":
        ax.plot(c["phase"], c[f"curvature_{k}_L"], label=f"site {k} (s = {'ABC'.index(k) + 1}L/4)")
    ax.plot(c["phase"], c["drive_over_A"], "k--", lw=0.8, label="dp/dx / A")
    ax.set_xlabel("t / T")
    ax.set_ylabel("curvature kappa L (signed)")
    ax.legend(fontsize=7)
    ax.set_title("Fig. 4.6b: curvature at sites A, B, C", fontsize=9)
    cc.save(fig, out, "fig4_6b_curvature_sites")
    fig, ax = plt.subplots(figsize=(5, 3.4))
    cc.wss_axes(ax, [case], [case.name])
    ax.set_title("Fig. 4.11: average WSS with and without cilia", fontsize=9)
    cc.save(fig, out, "fig4_11_wss")
    if case.osi is not None:
        fig, ax = plt.subplots(figsize=(5, 3.2))
        image = cc.osi_axes(ax, case, "Fig. 4.12: OSI on the bottom wall")
        fig.colorbar(image, ax=ax, label="OSI")
        cc.save(fig, out, "fig4_12_osi")
        fig, ax = plt.subplots(figsize=(5, 3.2))
        image = cc.osi_axes(ax, case, "cf. Fig. 4.10: time-mean WSS magnitude (the thesis shows snapshots)",
                            field="mean_wss_magnitude_Pa")
        fig.colorbar(image, ax=ax, label="mean |WSS| [Pa]")
        cc.save(fig, out, "fig4_10_mean_wss_map")
    cc.flow_grid([case], [case.name], "Q", out, "fig4_7_flow_fields",
                 f"cf. Fig. 4.7-4.9 ({case.name}): streamlines (u_x, u_z) and Q on the x-z plane through the base")


def stretch_state_figure(case, out, name, title):
    """One snapshot per stretch state found in the profiles, coloured by the sign of kappa."""
    found = {}
    for phase, x, _, z in case.profiles:
        kappa = cc.profile_curvature(x, z)
        found.setdefault(cc.stretch_state_of(kappa), (phase, x, z, kappa))
    if not found:
        return
    states = sorted(found)
    fig, axes = plt.subplots(1, len(states), figsize=(3.2 * len(states), 3.2), squeeze=False)
    for ax, state in zip(axes[0], states):
        phase, x, z, kappa = found[state]
        for i in range(len(x) - 1):
            sign = kappa[i] + kappa[i + 1]
            ax.plot(x[i:i + 2], z[i:i + 2], color="tab:red" if sign > 0 else "tab:blue", lw=2.5)
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_aspect("equal")
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-0.05, 1.05)
        ax.set_title(f"state {state} at t/T = {phase:.2f}", fontsize=9)
        ax.set_xlabel("x / L")
    axes[0][0].set_ylabel("z / L")
    fig.suptitle(title + f" ({case.name})", fontsize=10)
    cc.save(fig, out, name)


def sweep_figures(cases, out):
    specs = {  # group: (figure prefix, superposition fig, time-series figs)
        "Re_peak": [("fig4_13_superposition_Re", "Fig. 4.13: superpositions at different Re_peak"),
                    ("fig4_14a_tip_deflection_Re", "Fig. 4.14a: tip deflection", [("tip_deflection_over_L", "tip deflection / L", True, "(a)")]),
                    ("fig4_15_tas_Re", "Fig. 4.15: TAS", [("tip_angular_speed_rad_per_T", "TAS [rad/T]", True, "")]),
                    ("fig4_16_curvature_mts_Re", "Fig. 4.16: maximal curvature (a) and MTS location (b)",
                     [("max_curvature_L", "max curvature kappa L", False, "(a)"), ("mts_location_over_L", "MTS / L", False, "(b)")]),
                    ("fig4_18_osi_Re", "Fig. 4.18: OSI at different Re_peak")],
        "Wo": [("fig4_19_superposition_Wo", "Fig. 4.19: superpositions at different Wo"),
               ("fig4_21_tas_curvature_mts_Wo", "Fig. 4.21: TAS (a), maximal curvature (b), MTS location (c)",
                [("tip_angular_speed_rad_per_s", "TAS [rad/s]", False, "(a)"), ("max_curvature_L", "max curvature kappa L", False, "(b)"),
                 ("mts_location_over_L", "MTS / L", False, "(c)")]),
               ("fig4_23_osi_Wo", "Fig. 4.23: OSI at different Wo")],
        "L*": [("fig4_24_superposition_Lstar", "Fig. 4.24: superpositions at different L* (scaled by L)"),
               ("fig4_26bc_tip_tas_Lstar", "Fig. 4.26: scaled tip deflection (b) and TAS (c)",
                [("tip_deflection_over_L", "tip deflection / L", True, "(b)"), ("tip_angular_speed_rad_per_T", "TAS [rad/T]", False, "(c)")]),
               ("fig4_27_28a_curvature_mts_Lstar", "Fig. 4.27: maximal curvature (kappa L) and Fig. 4.28a: MTS location",
                [("max_curvature_L", "max curvature kappa L", False, "Fig. 4.27"), ("mts_location_over_L", "MTS / L", False, "Fig. 4.28a")]),
               ("fig4_30_osi_Lstar", "Fig. 4.30: OSI at different L*")],
        "L_d*": [("fig4_superposition_Ld", "Superpositions at different L_d* (no thesis figure)"),
                 ("fig4_31_tip_tas_Ld", "Fig. 4.31: tip deflection (a) and TAS (b)",
                  [("tip_deflection_over_L", "tip deflection / L", True, "(a)"), ("tip_angular_speed_rad_per_T", "TAS [rad/T]", False, "(b)")]),
                 ("fig4_32a_curvature_Ld", "Fig. 4.32a: maximal curvature", [("max_curvature_L", "max curvature kappa L", False, "(a)")]),
                 ("fig4_35_osi_Ld", "Fig. 4.35: OSI at different L_d*")],
    }
    for key, figs in specs.items():
        members, values = group(cases, key)
        if not members:
            continue
        labels = [label(key, x) for x in values]
        if key == "L*":
            for m in members:
                length_um = m.param("geometry.length_ratio") * m.param("geometry.plate_distance", 24e-6) * 1e6
                m.cycle["tip_deflection_um"] = m.cycle["tip_deflection_over_L"] * length_um
            cc.family_figure(members, labels, [("tip_deflection_um", "tip deflection [um]", False, "(a) unscaled")],
                             out, "fig4_26a_tip_deflection_um_Lstar", "Fig. 4.26a: unscaled tip deflection at different L*")
            if "length_1_3" in cases:
                stretch_state_figure(cases["length_1_3"], out, "fig4_25_stretch_state_3_Lstar_1_3",
                                     "Fig. 4.25: stretch states of the long cilium L* = 1/3")
        for spec in figs:
            name, title = spec[0], spec[1]
            if "superposition" in name:
                cc.superposition_grid(members, labels, out, name, title)
            elif "osi" in name:
                cc.osi_grid(members, labels, out, name, title)
            else:
                cc.family_figure(members, labels, spec[2], out, name, title)
        wss_figure(members, values, key, out)
    scalar_figures(cases, out)


WSS_FIGS = {"Re_peak": "4.17", "Wo": "4.22", "L*": "4.29", "L_d*": "4.34"}


def wss_figure(members, values, key, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4))
    cc.wss_axes(axes[0], members, [label(key, x) for x in values])
    axes[0].set_title("(a) average WSS with (solid) and without (dashed) cilia", fontsize=9)
    cc.scalar_axes(axes[1], values, [m.value("wss_decrease_percent") for m in members], key, "WSS decrease [%]")
    if key == "Re_peak":
        axes[1].plot([0.2], [19.0], "r*", ms=10, label="thesis: ~19 % at 0.2")
    if key == "L_d*":
        axes[1].plot([0.5], [50.0], "r^", ms=8, label="thesis: > 50 % at 0.5")
    axes[1].legend(fontsize=7)
    axes[1].set_title("(b) time-averaged decrease of the average WSS", fontsize=9)
    fig.suptitle(f"Fig. {WSS_FIGS[key]}: average WSS vs {key}", fontsize=10)
    fig.tight_layout()
    cc.save(fig, out, f"fig{WSS_FIGS[key].replace('.', '_')}_wss_{key.replace('*', 'star').replace('_', '')}")


def scalar_figures(cases, out):
    members, re = group(cases, "Re_peak")
    if members:
        fig, ax = plt.subplots(figsize=(4.8, 3.4))
        d = [max_deflection(m) for m in members]
        cc.scalar_axes(ax, re, d, "Re_peak", "maximal tip deflection / L")
        grid = np.linspace(0.0, 0.45, 200)
        ax.plot(grid, eq106(grid), "k--", label="thesis eq. 106")
        if len(members) >= 3:
            a, b, c, _ = cc.fit_saturating_exponential(re, d)
            ax.plot(grid, a - b * c ** grid, "C0:", label=f"fit: {a:.3f} - {b:.3f} ({c:.3g})^Re")
        ax.legend(fontsize=7)
        ax.set_title("Fig. 4.14b: maximal tip deflection vs Re_peak", fontsize=9)
        cc.save(fig, out, "fig4_14b_max_deflection_vs_Re")
    members, wo = group(cases, "Wo")
    if members:
        fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.4))
        d = [max_deflection(m) for m in members]
        cc.scalar_axes(axes[0], wo, d, "Wo", "maximal tip deflection / L")
        grid = np.linspace(0.35, 1.55, 200)
        axes[0].plot(grid, eq107(grid), "k--", label="thesis eq. 107")
        if len(members) >= 3:
            coef, _ = cc.fit_polynomial(wo, d, 4)
            axes[0].plot(grid, np.polyval(coef[::-1], grid), "C0:", label=f"degree-{len(coef) - 1} fit")
        axes[0].legend(fontsize=7)
        axes[0].set_title("(a) maximal tip deflection vs Wo", fontsize=9)
        lags = [cc.fourier_lag_deg(m.cycle["phase"], m.cycle["tip_deflection_over_L"]) / 180 for m in members]
        cc.scalar_axes(axes[1], wo, lags, "Wo", "phase lag of tip deflection [pi]")
        axes[1].axhline(0.6, color="k", ls="--", label="thesis: ~0.6 pi for Wo > 0.4")
        axes[1].legend(fontsize=7)
        axes[1].set_title("(b) phase lag of the tip deflection", fontsize=9)
        fig.suptitle("Fig. 4.20", fontsize=10)
        fig.tight_layout()
        cc.save(fig, out, "fig4_20_max_deflection_lag_vs_Wo")
    for key, name, title in (("L*", "fig4_26_28b_vs_Lstar", "cf. Fig. 4.26a (max deflection) and Fig. 4.28b (max MTS propagation) vs L*"),
                             ("L_d*", "fig4_32b_vs_Ld", "cf. Fig. 4.31a (max deflection) and Fig. 4.32b (max MTS propagation) vs L_d*")):
        members, x = group(cases, key)
        if not members:
            continue
        fig, axes = plt.subplots(1, 2, figsize=(9.6, 3.4))
        cc.scalar_axes(axes[0], x, [max_deflection(m) for m in members], key, "maximal tip deflection / L")
        axes[0].set_title("maximal tip deflection (thesis: no fitted curve)", fontsize=9)
        cc.scalar_axes(axes[1], x, [np.max(m.cycle["mts_location_over_L"]) for m in members], key, "max MTS propagation / L")
        if key == "L*":
            axes[1].plot([0.25], [0.56], "r*", ms=10, label="thesis 0.56 at L* = 1/4")
            axes[1].legend(fontsize=7)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        cc.save(fig, out, name)


# ---------------------------------------------------------------- the report


FACTS = """\
## Known differences of this reproduction (read before the table)

* **Resolution.** The quick and smoke profiles use 10 cells per cilium length (dx = 0.6 um for L = 6 um); the
  thesis uses 60 (dx = 0.1 um = the cilium radius; reproductions/INTERPRETATIONS.md, "Cilium: grid unit of the
  grid study"). The IB delta width is h = max(radius, dx) = dx, so at 10 cells per L the delta is 6 times the
  cilium radius: the IB cilium is hydrodynamically thicker. Slender-body drag per length goes like 4 pi mu U /
  (ln(L/h) + c), so a 6x larger h raises the drag by roughly ln(60)/ln(10) ~ 1.8 at most (less with the
  constant), which pushes the deflection, curvature and WSS decrease up and the phase lags towards the
  stiffer/drag-dominated values. Measured on the steady grid-study scene (Re 0.02, `validate_cilium_grid`,
  full): halving h from L/10 to L/20 on the N = 20 grid lowers the equilibrium tip deflection by 2.5 % (L/15
  on N = 15: -1.5 %) and raises the deflection 8 viscous times into the transient by 1.7 %: for a cilium bent
  nearly flat (0.89 L) the deflection moves far less than the drag. The oscillating baseline itself at 10, 15
  and 20 cells per L: `reproductions/chapter4/resolution/REPORT.md` (`make reproduce-chapter4-resolution`),
  every baseline row per resolution with its verdict. The MTS location is only resolved to 1/N = 0.1 L.
  cells_per_length counts cells per cilium length, so in the L* sweep dx = L/10 is 0.4, 0.6 and 0.8 um (h = 4,
  6 and 8 radii) for L* = 1/6, 1/4, 1/3: the three lengths are not at the same physical resolution (the box is
  12 um high in all of them).
* **Lattice.** tau = 2 with MRT and the 'magic' relaxation rates, so that the half-way bounce-back wall sits
  exactly half-way for any tau (reproductions/INTERPRETATIONS.md, "LBM: MRT relaxation rates and the magic
  wall"). Chapter 5 uses BGK as in the thesis.
* **Basal spring (eq. 104; reproductions/INTERPRETATIONS.md, "Cilium: basal spring units" and "Cilium: sign of
  the quadratic spring term").** M = L (k theta + |alpha| theta |theta|): k and alpha read as 'force at the
  cilium length' (force_at_length units; read as N m/rad the base would be clamped, k L / K_b ~ 2e6), and the
  quadratic term taken as STIFFENING, chosen by comparison with the thesis: with alpha < 0 as printed the
  moment turns over at 2.6 deg and the cilium folds onto the wall within 0.07 T; alpha = 0 gives
  +-29.6 deg basal rotation; the stiffening choice gives +-10.5 deg at 10 cells per L against the
  thesis's +-14.2 deg (measured: reproductions/chapter4/attribution/README.md).
* **Linear density.** The excess density rho_d = (rho_c - rho) pi d^2 / 4 = 3.46e-12 kg/m (eq. 50 has the
  excess on its left-hand side; Table 4.1 prints 8.72e-12, which matches neither).
* **K_s = 1e-7 N** (stretching stiffness, not given in the thesis): keeps the stretch below 0.5 %.
* **L* sweep.** As 4.3.3 states, L_d* = 2.0 and W_d* = 0.8 for all three lengths (so the physical
  spacings scale with L; Table 4.1's W_d = 4.8 um holds for L = 6 um).
* **Periodicity.** The quick profile stops when the cycle-to-cycle change is below 2 % (at least 3, at most
  30 periods, reproductions/sweep.sh); 'periods' and 'periodic' of each case are in the cost table.
* **Qualitative claims** of the thesis are turned into measured numbers (the note column says the claim);
  rows without a thesis number have verdict '-'. Verdict 'agrees' means within 25 % of the thesis number;
  for lower bounds ('more than 50 %') read the note.
"""


def reasons(cases):
    """The 'likely reasons' paragraph, with the baseline's numbers where it is finished."""
    b = cases.get("baseline")
    get = (lambda q: b.value(q)) if b else (lambda q: float("nan"))  # noqa: E731
    return f"""\
## Likely reasons for the differences

Baseline numbers quoted below: basal angle {get('max_basal_angle_deg'):.1f} deg (thesis 14.2), mean height
{get('mean_height_over_L'):.2f} L (0.55), max tip deflection {get('max_tip_deflection_over_L'):.2f} L (eq. 106: 0.84),
WSS decrease {get('wss_decrease_percent'):.1f} % (~19), OSI-affected area {get('osi_area_fraction_below_0.5'):.2f}
of the wall (> 0.5), MTS propagation {get('mts_location_max_over_L'):.2f} L (0.56), tip-deflection lag
{get('phase_lag_tip_deflection_deg'):.1f} deg (> 90).

* **Basal rotation, heights.** The basal angle follows the spring reading (measured,
  reproductions/chapter4/attribution/README.md): the stiffening quadratic term holds the base at +-10.5 deg,
  the linear spring (alpha = 0) gives +-29.6 deg, so the thesis's +-14.2 deg lies between the two readings
  of eq. 104, while the grid (N = 10 -> 20) and tau (1 -> 8) move it by less than 0.5 deg. The spring
  barely moves the rest: with alpha = 0 the mean height rises by 0.013 L and the tip deflection by
  0.004 L, so the mean height's distance from the thesis's 0.55 L is the grid's (0.69 -> 0.63 from
  N = 10 to 20, chapter4/resolution/REPORT.md), not the spring's.
* **Drag-driven quantities (WSS decrease, OSI area, deflection).** At 10 cells per L the IB delta
  (h = dx = 6 cilium radii) spreads the cilium's force over a wide cylinder: more drag per length and a
  larger blocked region near the wall, the likely reason for a WSS decrease above the thesis's ~19 % and a
  large OSI-affected area. The tip deflection, saturating near its limit (eq. 106 flattens above
  Re_peak ~ 0.2), is less sensitive. The 60-cell thesis profile removes this (h = radius).
* **Curvature distribution, MTS, stretch states.** With 11 nodes the curvature is a second difference on
  ds = 0.1 L smoothed by the delta width; the MTS location moves in steps of 0.1 L (0.56 L cannot be hit),
  and sign changes of kappa near the free tip count as a third stretch state. The curvature at site A
  (s = L/4, 2.5 nodes from the base) carries the basal-spring moment, so the ordering of the sites
  (thesis: A lowest) depends on the spring choice as well as on the resolution.
* **Non-periodic cases.** The cases that hit run.max_periods (listed at the top, if any) are the weakly
  deflected ones (low Re_peak, high Wo) whose start-up offset decays slowly; their maximal deflection is
  taken as half the peak-to-peak value, which removes most of the offset.
* **Phase lags.** A tip-deflection lag at or just below 90 deg (thesis: more than 1/4 cycle; 0.6 pi for
  Wo > 0.4) means a response slightly more drag-dominated than the thesis's, consistent with the thicker
  IB cilium and the stiffer base.
"""


def main(argv):
    results_dir, report_path, cases, missing, cmp = cc.start(argv, "chapter4")
    setup_section(cmp, cases)
    if "baseline" in cases:
        baseline_rows(cmp, cases["baseline"])
    for rows in (re_rows, wo_rows, length_rows, spacing_rows, summary_rows):
        rows(cmp, cases)
    os.makedirs(results_dir, exist_ok=True)
    csv_path = os.path.join(results_dir, "comparison.csv")
    cmp.write(csv_path)
    out = os.path.join(results_dir, "figures")
    cc.clear_figures(out, "fig4_")
    if "baseline" in cases:
        baseline_figures(cases["baseline"], out)
    sweep_figures(cases, out)
    cc.write_report(cmp, csv_path, report_path, cases, missing, results_dir, "chapter4.py",
                 "Chapter 4 reproduction: a primary cilium in an oscillating Newtonian flow", FACTS, reasons(cases))


if __name__ == "__main__":
    main(sys.argv)
