#!/usr/bin/env python3
"""Copy the tables of a chapter 6 sweep's ended runs into the committed archive
(make archive-chapter6 [PROFILE=quick] [STUDY=contact|attribution]).

usage: archive_ctc_runs.py OUT [ARCHIVE]
  OUT      a results folder, e.g. results/chapter6/quick or results/chapter6/contact/quick (one
           folder <case>_s<seed> per run)
  ARCHIVE  default reproductions/chapter6/runs/<profile of OUT>, or for a side study's OUT
           reproductions/chapter6/<study>/runs/<profile> (ctc_runs.archive_of)

Copies, for every run with a summary.csv: summary.csv, bond_events.csv, bond_histogram.csv,
scene.ini, run.json and series.csv (gzipped, series.csv.gz). The membrane snapshots (VTK) stay
behind. paper-figures/chapter6.py reads an archived run wherever the results folder lacks it, so
the report of a fresh clone keeps the runs that took hours; a run's copy is replaced when it is
archived again.
"""
import os
import sys

from ctc_runs import ARCHIVED_FILES, ARCHIVED_TABLES, archive_of, run_folders
from run_archive import archive_run


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    out = argv[1]
    if not os.path.isdir(out):
        print(f"archive_ctc_runs.py: the results folder {out} does not exist (OUT: a sweep's results folder, "
              "e.g. results/chapter6/quick or results/chapter6/contact/quick)", file=sys.stderr)
        sys.exit(2)
    archive = argv[2] if len(argv) == 3 else archive_of(out)
    archived = []
    for name, (_, _, path) in run_folders(out).items():
        if os.path.isfile(os.path.join(path, "summary.csv")):
            archive_run(path, os.path.join(archive, name), ARCHIVED_TABLES + ARCHIVED_FILES)
            archived.append(name)
    print(f"archive_ctc_runs.py: {len(archived)} runs into {archive}: {', '.join(archived) or '(none ended)'}")


if __name__ == "__main__":
    main(sys.argv)
