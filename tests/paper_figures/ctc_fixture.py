"""A chapter 6 run folder as solver/ctc/transit_writers.cpp writes it (the tables the reports read),
for the tests of paper-figures' chapter 6 scripts."""
import os

EVENTS = "time,formed,ligand_arclength,ligand_y,ligand_z\n1.5,1,40.5,30,7\n"


def write_run(folder, summary, series, seed=1, histogram="bonds,fraction\n0,0.95\n1,0.05\n", extra_files=None):
    """summary: {column: value} (one row); series: the whole series.csv text."""
    os.makedirs(folder)
    files = {
        "summary.csv": ",".join(summary) + "\n" + ",".join(str(v) for v in summary.values()) + "\n",
        "series.csv": series,
        "bond_events.csv": EVENTS,
        "bond_histogram.csv": histogram,
        "scene.ini": f"[run]\nseed = {seed}\n",
        "run.json": '{"git_revision": "abc1234", "status": "finished"}\n',
    }
    files.update(extra_files or {})
    for name, text in files.items():
        with open(os.path.join(folder, name), "w") as f:
            f.write(text)
