"""Chapter 6 (paper-figures/chapter6.py): the markdown report (reproductions/chapter6/REPORT.md)."""
import csv
import glob
import math
import os


from ctc_runs import (PARAMETERS_HPP, ROOT, SWEEP_CONF, VESSEL_HPP, failed_runs, profile_seeds, runs_in)
from ctc_compare import AGREES, DIFFERS, RULES, fmt

# ----------------------------------------------------------------------------------------------
# The report


def comment_lines(path, start, stop, prefix):
    """The comment text of `path` from the line containing `start` up to the one containing `stop`,
    comment prefix removed (None if the file or the markers are missing)."""
    if not os.path.isfile(path):
        return None
    lines, inside = [], False
    for line in open(path):
        inside = inside or start in line
        if inside and stop in line and lines:
            break
        if inside:
            if not line.lstrip().startswith(prefix):
                break
            lines.append(line.lstrip()[len(prefix):].rstrip())
    return lines or None


def as_markdown(lines):
    """Comment lines with ' * ' bullets as a markdown list; other lines as paragraphs."""
    out = []
    for line in lines:
        text = line.strip()
        if text.startswith("* "):
            out.append("* " + text[2:])
        elif out and out[-1].startswith("* ") and line.startswith("    "):
            out[-1] += " " + text
        else:
            out.append(("" if not out or not out[-1].startswith("* ") else "\n") + text)
    return "\n".join(out)


def choices_section():
    parts = ["## Choices where the thesis is silent", ""]
    choices = comment_lines(PARAMETERS_HPP, "Choices where the thesis is silent", "#include", "//")
    parts.append(as_markdown(choices) if choices else "See the header comment of solver/ctc/parameters.hpp.")
    quick = comment_lines(SWEEP_CONF, "quick ", "thesis ", "#")
    note = " ".join(line.strip() for line in quick).removeprefix("quick").strip() if quick else "see the file."
    parts += ["", f"Time step of the quick profile (reproductions/chapter6/sweep.conf): {note}"]
    vessel = comment_lines(VESSEL_HPP, "Our choice of the curved centreline", "signed_distance =", "//")
    parts += ["", "The centreline (solver/geometry/vessel.hpp; Fig. 6.1 is missing from the thesis):", "",
              as_markdown(vessel) if vessel else "See the header comment of solver/geometry/vessel.hpp."]
    return parts


def substeps_text(run):
    """Membrane sub-steps per DPD step, mean / max ('-' for runs from before they were recorded)."""
    mean, most = run.value("mean_substeps"), run.value("max_substeps")
    return f"{fmt(mean)} / {fmt(most)}" if math.isfinite(mean) else "-"


def source_text(run):
    """Where a run's tables were read (the results folder, or the committed archive: ARCHIVE_ROOT),
    the program's revision and, where run.json has it, the CPU (wall times compare on one CPU only)."""
    where = "archive" if run.archived else "results"
    return f"{where}, git {run.revision}" + (f", {run.cpu}" if run.cpu else "")


def runs_section(out, groups, expected_seeds, failed):
    parts = ["## Runs found", "",
             "| case | seed | finished | transit time | steps | particles | wall s | sub-steps mean / max | dt | f | K_b | vessel | from |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for case, runs in groups.items():
        for r in runs:
            state = ("yes" if r.finished else "no (run.max_time reached)") if r.ended else "no summary.csv (not ended)"
            parts.append(f"| {case} | {r.seed} | {state} | {fmt(r.value('transit_time'))} | {fmt(r.value('steps'))} | "
                         f"{fmt(r.value('particles'))} | {fmt(r.value('seconds'))} | "
                         f"{substeps_text(r)} | {r.scene.get('fluid.dt', '?')} | "
                         f"{r.scene.get('flow.force_density', '?')} | {r.scene.get('cell.bending', '?')} | "
                         f"{r.scene.get('vessel.kind', '?')} | {source_text(r)} |")
    if not any(groups.values()):
        parts.append("| (none) | | | | | | | | | | | | |")
    missing = [f"{c}_s{s}" for c in groups for s in expected_seeds if s not in {r.seed for r in groups[c]}]
    parts.append("")
    if missing:
        parts.append(f"Not (yet) there: {', '.join(missing)}.")
    if failed:
        parts += failed_table(out, failed)
    stopped = runs_in(out, "stopped")
    if stopped:  # runs ended by hand (kill) before run.max_time, without a summary
        parts += [""] + failed_table(out, stopped, "stopped",
                                     "Runs stopped by hand before they ended (OUT/stopped/<run>/; no summary.csv, "
                                     "so not in the table below; their partial series are drawn nowhere):")
    if any(r.archived for runs in groups.values() for r in runs):
        parts += ["", "'from archive': the run is not in the results folder; its tables were read from the committed "
                  "copy in `reproductions/chapter6/runs/<profile>/` (`make archive-chapter6` writes it from a results "
                  "folder; the revision is that of the program that made the run). Its membrane snapshots are not "
                  "archived."]
    parts += ["", "Each run folder also holds membrane.pvd with membrane_NNNN.vtp (the membrane with its receptors "
              "and bonded vertices): open membrane.pvd in ParaView for the snapshots of Fig. 6.2 and 6.8b, which "
              "this script does not draw."]
    return parts


def failed_table(out, failed, folder="failed",
                 title="Failed runs (kept in OUT/failed/<run>/, log OUT/<run>.log):"):
    """Where and why each failed run stopped: the last row of its series.csv and the last line of
    its log (OUT/<run>.log, the program's one-line reason)."""
    parts = [title, "",
             "| run | stopped at t | centre y | bonds then | max bonds | area A/A0 - 1 then | reason |",
             "|---|---|---|---|---|---|---|"]
    for run in failed:
        series = glob.glob(os.path.join(out, folder, run, "*", run, "series.csv"))
        rows = list(csv.DictReader(open(series[0]))) if series else []
        log = os.path.join(out, f"{run}.log")
        reason = open(log).read().strip().splitlines()[-1] if os.path.isfile(log) else "(no log)"
        reason = reason.split(": ctc: ", 1)[-1].replace("|", "/") if folder == "failed" else "killed by hand"
        if rows:
            last, bonds = rows[-1], [float(r["bonds"]) for r in rows]
            parts.append(f"| {run} | {float(last['time']):.4g} | {float(last['y']):.4g} | {float(last['bonds']):.0f} | "
                         f"{max(bonds):.0f} | {float(last['area_ratio']) - 1:.3%} | {reason} |")
        else:
            parts.append(f"| {run} | | | | | | {reason} |")
    return parts


def table_section(rows):
    parts = ["## Comparison with chapter 6", "", "Agreement rules:", "", RULES, "",
             "| quantity | case | thesis (section) | reproduced | ci95 | seeds | agreement |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        agreement = f"**{r.agreement}**" if r.agreement == DIFFERS else r.agreement
        mark = " (a_w)" if r.kind in CALIBRATED_KINDS else ""
        parts.append(f"| {r.quantity}{mark} | {r.case} | {r.thesis} ({r.where}) | {r.reproduced} | {r.ci95} | {r.seeds} | "
                     f"{agreement} |")
    agree, differ = (sum(r.agreement == a for r in rows) for a in (AGREES, DIFFERS))
    parts += ["", f"{len(rows)} rows: {agree} agree, {differ} differ, {len(rows) - agree - differ} not judged (n/a).",
              "", CALIBRATED_NOTE]
    return parts


# Rows whose values are set by how many receptors bind at a wall contact, and so by the
# cell-wall repulsion a_w = 200: a choice calibrated on one event (contact/REPORT.md).
CALIBRATED_KINDS = ("bonds", "sites", "hotspot", "straight")
CALIBRATED_NOTE = ("(a_w): the row depends on the cell-wall repulsion a_w = 200 (`cell.membrane_wall_repulsion`), a "
                   "choice calibrated on one event, the first wall contact of the curved f = 30 case, to the thesis's "
                   "\"few bonds, brief contacts\" (`reproductions/chapter6/contact/`: there the present program binds "
                   "none at a_w = 200 and 12-16 receptors at 25-100); it is not a prediction.")


REASONS = {
    "bonds": "Bond formation is rare and random (the on rate falls off with the receptor-ligand gap, eq. 91): "
             "a transit forms bonds at a few cell-wall contacts only, so the thesis's single realisation and a "
             "seed mean can differ by more than the seed-to-seed CI. The contacts depend on what the thesis does not "
             "give: the straight lengths and bend angle of our Fig. 6.1 centreline, the membrane shear modulus "
             "(mu0 = 14720, ours), the initial flow (at rest, ours), and the time step (the quick profile runs 4x "
             "the Table 6.1 step).",
    "sites": "The number of sites counts clusters of formations closer than one cell diameter along the centreline; "
             "it follows the number of cell-wall contacts, which depends on the centreline and flow choices above.",
    "hotspot": "Where the cell touches the wall is set by the centrifugal drift in the bends and thus by the bend "
               "geometry (our choice of straight lengths and bend angle) and the cell speed there; the thesis names "
               "the segment from one realisation.",
    "straight": "Bonds formed in the straight vessel: the cell came within d_on = 0.1 of the wall (see the max axis "
                "offset in summary.csv against the clearance (D - d_c)/2 = 2.5); the thesis saw one contact and no "
                "bonds.",
    "area": "The area expansion is bounded by the global area constraint (K_area^tot, eq. 87); a larger value "
            "points to harder wall contacts or a time step too large for the membrane forces.",
    "transit": "The transit time includes the spin-up of the flow from rest (our choice; spin-up time ~18 is longer "
               "than a transit), which the thesis does not state; the straight-to-curved ratio depends on it.",
    "speed": "The centre speed carries DPD thermal noise and differs between seeds; with few seeds the difference of "
             "two seed means is dominated by that noise and by the different wall contacts of each realisation.",
    "offset": "The deviation from the axis in the bends (centrifugal drift) was not larger than in the straight "
              "vessel: check the trajectories (Fig. 6.3) and the flow development.",
    "leaks": "Plasma or cytoplasm particles crossed the membrane (counted by the solver's exact inside test), which "
             "the continuous collision of every path with the membrane (solver/ctc/membrane_sweep.hpp) is built to "
             "prevent: a defect of the program (or a run made before it), not a thesis difference; it changes the "
             "cell volume and the results of this case should be read with care.",
    "failed": "The run stopped unstable (see the failed-runs table above: where, with how many bonds, and the "
              "program's reason). At the first wall contact many receptors come within d_on at once, and the bonds "
              "(K_s = 467000, each pulling with up to K_s (d_off - l_b0) = 3.5e4 on a vertex of mass 1) stretch a "
              "WLC spring past l_max: the cell meets the wall far faster than in the thesis (DPD Re ~ 800 at bend 1, "
              "see the reproduction README), and the thesis gives no membrane shear modulus to set against the bonds.",
    "unfinished": "The cell did not travel one period before run.max_time: raise run.max_time in "
                  "reproductions/chapter6/sweep.conf; the case's numbers cover part of the transit only.",
}


def differs_section(rows):
    parts = ["## What differs and why", ""]
    differing = [r for r in rows if r.agreement == DIFFERS]
    if not differing:
        return parts + ["Nothing differs among the rows that could be judged."]
    for kind in dict.fromkeys(r.kind for r in differing):
        items = "; ".join(f"{r.quantity} ({r.case}): {r.reproduced} vs thesis {r.thesis}"
                          for r in differing if r.kind == kind)
        parts.append(f"* **{items}.** {REASONS.get(kind, '')}")
    parts += ["", "These reasons are the likely causes to check first. The attribution study "
              "(`reproductions/chapter6/attribution/REPORT.md`, `make reproduce-chapter6-attribution`) measures "
              "which of them moves each row: the time step, the bend angle, the straight length and the shear "
              "modulus, each changed in the case of a differing row."]
    return parts


def figures_section(figures, out, report):
    parts = ["## Figures", ""]
    if not figures:
        return parts + ["No figures: no run had data."]
    folder = os.path.relpath(os.path.join(out, "figures"), os.path.dirname(os.path.abspath(report)))
    for name, caption in figures:
        parts += [f"![{caption}]({folder}/{name}.png)", "", f"*{caption}* (also {name}.pdf)", ""]
    return parts


def shown(path):
    path = os.path.abspath(path)
    return os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path


def write_report(report, out, groups, rows, figures, profile, failures=()):
    seeds = profile_seeds(profile)
    n_runs = sum(len(r) for r in groups.values())
    parts = ["# Chapter 6 reproduction: a circulating tumour cell adhering in a curved microvessel", "",
             f"Made by `make reproduce-chapter6 PROFILE={profile}` (redraw only: `make figures-chapter6 "
             f"PROFILE={profile}`), i.e. `/usr/bin/python3 paper-figures/chapter6.py {shown(out)} {shown(report)}`. "
             f"Comparison table: `{shown(os.path.join(out, 'comparison.csv'))}`; figures (PNG and PDF): "
             f"`{shown(os.path.join(out, 'figures'))}/`.", "",
             f"The thesis ran one realisation per case; this reproduction runs every case once per seed "
             f"({', '.join(map(str, seeds)) or 'seeds of the profile'}; the seed sets the DPD noise, the receptor and "
             "ligand placement and the bond draws). 'reproduced' is the mean over the seeds whose run ended "
             "(summary.csv written, finished or not), ci95 = t_0.975(n - 1) std / sqrt(n), Student t (blank for one seed).", ""]
    if n_runs == 0:
        parts += ["**Nothing ran**: no run folder <case>_s<seed> was found in "
                  f"`{shown(out)}`. Every row below is 'n/a (not run)'.", ""]
    parts += runs_section(out, groups, seeds, failed_runs(out)) + [""]
    parts += table_section(rows) + [""] + differs_section(rows) + [""]
    parts += figures_section(figures, out, report)
    if failures:
        parts += [f"**Figures that failed** (see the script's error output): {', '.join(failures)}.", ""]
    parts += choices_section() + [""]
    os.makedirs(os.path.dirname(os.path.abspath(report)), exist_ok=True)
    with open(report, "w") as f:
        f.write("\n".join(parts))
    print("wrote", report)


