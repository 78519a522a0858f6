#!/usr/bin/env python3
"""`make figures`: redraw every figure that the results folder (and the committed run archives)
can give, by calling the paper-figures script of each folder that is there.

usage: /usr/bin/python3 paper-figures/make_all.py [RESULTS]   (default: results)

  RESULTS/validation, RESULTS/chapter3/<profile>   pendulum.py, chapter3.py (Fig. 3.1-3.4b) into
                                                   <folder>/figures; validation_error_vs_time.py
                                                   where the folder has summary.csv
  RESULTS/chapter4/<profile>                       chapter4.py
  RESULTS/chapter4/resolution/<profile>            chapter4_resolution.py (also for every profile
                                                   of the committed archive
                                                   reproductions/chapter4/resolution/runs/)
  RESULTS/chapter5/<profile>                       chapter5.py
  RESULTS/chapter6/<profile>                       chapter6.py (also for every profile of the
                                                   committed archive reproductions/chapter6/runs/)
  RESULTS/chapter6/contact/<profile>               chapter6_contact.py
  RESULTS/stress/stability.csv                     stability_map.py
  RESULTS/bench/lbm.csv                            bench.py
  RESULTS/demo/baseline/demo, .../power_law_channel demo_cilium.py, demo_power_law.py

A chapter's report is written beside its figures (<folder>/REPORT.md), not over the committed
reproductions/*/REPORT.md: redrawing must not change tracked files (make figures-chapterN and
make reproduce-* write those). vessel_centreline.py reads a unit test's output outside RESULTS
and is not called. What is not there is skipped with a one-line note. Exit status 1 when a
called script failed, else 0 (also when everything was skipped: a fresh clone has no results).
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CHAPTER6_ARCHIVE = os.path.join(ROOT, "reproductions", "chapter6", "runs")
RESOLUTION_ARCHIVE = os.path.join(ROOT, "reproductions", "chapter4", "resolution", "runs")
# Folders under results/chapterN/ that are side studies, not profiles of the main sweep.
SIDE_STUDIES = {"chapter4": {"resolution"}, "chapter6": {"contact"}}


def subfolders(path, exclude=()):
    """The folder names directly under path (none when it is missing), sorted."""
    if not os.path.isdir(path):
        return []
    return sorted(d for d in os.listdir(path) if os.path.isdir(os.path.join(path, d)) and d not in exclude)


def has_run(folder, marker="summary.csv"):
    """Whether some folder directly under `folder` holds `marker` (a finished case or run)."""
    return any(os.path.isfile(os.path.join(folder, d, marker)) for d in subfolders(folder))


def jobs(results):
    """(label, argv or None, the missing input when None) for every figure kind, in order."""
    py = lambda script, *args: [sys.executable, os.path.join(HERE, script), *args]  # noqa: E731
    out = []

    chapter3 = [os.path.join(results, "validation")]
    chapter3 += [os.path.join(results, "chapter3", p) for p in subfolders(os.path.join(results, "chapter3"))]
    for folder in chapter3:
        figures = os.path.join(folder, "figures")
        swing, tip = (os.path.join(folder, f"pendulum_{k}.csv") for k in ("swing", "tip"))
        both = os.path.isfile(swing) and os.path.isfile(tip)
        out.append((f"pendulum ({folder})", py("pendulum.py", "--results", folder, "--out", figures) if both else None,
                    swing if not os.path.isfile(swing) else tip))
        inputs = ["poiseuille_profile.csv", "sphere_cd.csv", "cilium_grid_tip.csv"]
        any_input = any(os.path.isfile(os.path.join(folder, f)) for f in inputs)
        out.append((f"chapter 3 ({folder})", py("chapter3.py", "--results", folder, "--out", figures)
                    if any_input else None, os.path.join(folder, "{" + ",".join(inputs) + "}")))
        summary = os.path.join(folder, "summary.csv")
        out.append((f"error against time ({folder})", py("validation_error_vs_time.py", summary)
                    if os.path.isfile(summary) else None, summary))

    for chapter, script in (("chapter4", "chapter4.py"), ("chapter5", "chapter5.py")):
        base = os.path.join(results, chapter)
        profiles = [p for p in subfolders(base, SIDE_STUDIES.get(chapter, ())) if has_run(os.path.join(base, p))]
        for p in profiles:
            folder = os.path.join(base, p)
            out.append((f"{chapter} ({folder})", py(script, folder, os.path.join(folder, "REPORT.md")), None))
        if not profiles:
            out.append((chapter, None, os.path.join(base, "<profile>", "<case>", "summary.csv")))

    # Sweeps with a committed archive: a profile the archive holds is drawn on a fresh clone too.
    for label, base, archive, script in (
            ("chapter 4 resolution", os.path.join(results, "chapter4", "resolution"), RESOLUTION_ARCHIVE,
             "chapter4_resolution.py"),
            ("chapter 6", os.path.join(results, "chapter6"), CHAPTER6_ARCHIVE, "chapter6.py")):
        exclude = SIDE_STUDIES["chapter6"] if script == "chapter6.py" else ()
        profiles = sorted({p for p in subfolders(base, exclude) if has_run(os.path.join(base, p))}
                          | {p for p in subfolders(archive) if has_run(os.path.join(archive, p))})
        for p in profiles:
            folder = os.path.join(base, p)
            out.append((f"{label} ({folder})", py(script, folder, os.path.join(folder, "REPORT.md")), None))
        if not profiles:
            out.append((label, None, f"{base}/<profile> or {archive}/<profile>"))

    contact = os.path.join(results, "chapter6", "contact")
    profiles = [p for p in subfolders(contact) if has_run(os.path.join(contact, p))]
    for p in profiles:
        folder = os.path.join(contact, p)
        out.append((f"chapter 6 contact ({folder})", py("chapter6_contact.py", folder, os.path.join(folder, "REPORT.md")),
                    None))
    if not profiles:
        out.append(("chapter 6 contact", None, os.path.join(contact, "<profile>", "<run>", "summary.csv")))

    stability = os.path.join(results, "stress", "stability.csv")
    out.append(("stability map", py("stability_map.py", stability) if os.path.isfile(stability) else None, stability))
    bench = os.path.join(results, "bench")
    lbm = os.path.join(bench, "lbm.csv")
    out.append(("bench", py("bench.py", bench) if os.path.isfile(lbm) else None, lbm))
    demo = os.path.join(results, "demo", "baseline", "demo")
    out.append(("demo cilium", py("demo_cilium.py", demo) if os.path.isfile(os.path.join(demo, "profiles.csv"))
                else None, os.path.join(demo, "profiles.csv")))
    power_law = os.path.join(results, "demo")
    runs = os.path.join(power_law, "power_law_channel")
    out.append(("demo power law", py("demo_power_law.py", power_law) if os.path.isdir(runs) else None, runs))
    return out


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        sys.exit(__doc__)
    results = argv[1] if len(argv) == 2 else "results"
    failed, drawn, skipped = [], 0, 0
    for label, command, missing in jobs(results):
        if command is None:
            print(f"make_all: skip {label}: no {missing}")
            skipped += 1
            continue
        print(f"make_all: {label}", flush=True)
        if subprocess.call(command) != 0:
            failed.append(label)
        else:
            drawn += 1
    print(f"make_all: {drawn} drawn, {len(failed)} failed, {skipped} skipped"
          + (f" (failed: {'; '.join(failed)})" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
