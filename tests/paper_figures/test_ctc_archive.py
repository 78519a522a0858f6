#!/usr/bin/env python3
"""CTest (label unit): the chapter 6 run archive (paper-figures/archive_ctc_runs.py) keeps every
table a report reads, and ctc_runs.find_runs reads an archived run back unchanged, letting a run of
the results folder win over its archived copy."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "paper-figures")
sys.path.insert(0, FIGURES)

import ctc_runs  # noqa: E402

sys.path.insert(0, HERE)
import ctc_fixture  # noqa: E402


def write_run(folder, seed, transit_time):
    ctc_fixture.write_run(folder, {"finished": 1, "transit_time": transit_time, "seed": seed},
                          "time,y,bonds\n" + "".join(f"{0.01 * k:.2f},{0.3 * k},{k % 3}\n" for k in range(500)),
                          seed, histogram="bonds,samples\n0,400\n1,100\n",
                          extra_files={"membrane_0000.vtp": "<VTKFile/>\n"})


class ArchiveTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.results = os.path.join(self.tmp.name, "results", "quick")
        self.archive = os.path.join(self.tmp.name, "archive", "quick")
        write_run(os.path.join(self.results, "curved_f15_s1"), 1, 28.5)
        write_run(os.path.join(self.results, "curved_f15_s2"), 2, 27.0)
        os.makedirs(os.path.join(self.results, "curved_f15_s3.run"))  # a run still going: not archived
        subprocess.run([sys.executable, os.path.join(FIGURES, "archive_ctc_runs.py"), self.results, self.archive],
                       check=True, capture_output=True)

    def tearDown(self):
        self.tmp.cleanup()

    def test_the_archive_keeps_the_tables_and_not_the_snapshots(self):
        self.assertEqual(sorted(os.listdir(self.archive)), ["curved_f15_s1", "curved_f15_s2"])
        kept = sorted(os.listdir(os.path.join(self.archive, "curved_f15_s1")))
        self.assertEqual(kept, ["bond_events.csv", "bond_histogram.csv", "run.json", "scene.ini", "series.csv.gz",
                                "summary.csv"])

    def test_an_archived_run_reads_back_as_the_original(self):
        fresh = ctc_runs.find_runs(self.results, ["curved_f15"])["curved_f15"]
        empty = os.path.join(self.tmp.name, "nothing")
        archived = ctc_runs.find_runs(empty, ["curved_f15"], self.archive)["curved_f15"]
        self.assertEqual([r.seed for r in archived], [1, 2])
        for a, b in zip(fresh, archived):
            self.assertFalse(a.archived)
            self.assertTrue(b.archived)
            self.assertEqual(a.summary, b.summary)
            self.assertEqual(b.revision, "abc1234")
            for table in ("series", "events", "histogram"):
                for column, values in getattr(a, table).items():
                    self.assertEqual(list(values), list(getattr(b, table)[column]), (table, column))

    def test_a_run_in_the_results_folder_wins_over_its_archived_copy(self):
        write_run(os.path.join(self.tmp.name, "rerun", "curved_f15_s1"), 1, 30.0)
        runs = ctc_runs.find_runs(os.path.join(self.tmp.name, "rerun"), ["curved_f15"], self.archive)["curved_f15"]
        self.assertEqual([(r.seed, r.archived) for r in runs], [(1, False), (2, True)])
        self.assertEqual(runs[0].summary["transit_time"], 30.0)

    def test_the_archive_names_the_scene_relative_to_the_repository(self):
        import run_archive
        run = os.path.join(self.tmp.name, "absolute", "curved_f15_s1")
        scene = os.path.join(run_archive.ROOT, "reproductions", "chapter6", "scenes", "curved.ini")
        write_run(run, 1, 28.5)
        with open(os.path.join(run, "scene.ini"), "w") as f:
            f.write(f"# biofsi scene 'curved', resolved from {scene}\n[run]\nseed = 1\n")
        with open(os.path.join(run, "run.json"), "w") as f:
            f.write(f'{{"scene_file": "{scene}", "git_revision": "abc1234"}}\n')
        target = os.path.join(self.tmp.name, "archived")
        run_archive.archive_run(run, target, ["scene.ini", "run.json"])
        for name in ("scene.ini", "run.json"):
            with open(os.path.join(target, name)) as f:
                text = f.read()
            self.assertIn("reproductions/chapter6/scenes/curved.ini", text)
            self.assertNotIn(run_archive.ROOT, text)

    def test_the_runs_table_names_the_cpu_where_run_json_has_it(self):
        import ctc_report
        path = os.path.join(self.results, "curved_f15_s2", "run.json")
        with open(path, "w") as f:
            f.write('{"git_revision": "abc1234", "cpu": "AMD EPYC"}\n')
        runs = ctc_runs.find_runs(self.results, ["curved_f15"])["curved_f15"]
        self.assertEqual([r.cpu for r in runs], ["", "AMD EPYC"])
        self.assertEqual([ctc_report.source_text(r) for r in runs],
                         ["results, git abc1234", "results, git abc1234, AMD EPYC"])

    def test_a_results_folder_that_does_not_exist_is_refused(self):
        missing = os.path.join(self.tmp.name, "results", "no_such_study", "quick")
        done = subprocess.run([sys.executable, os.path.join(FIGURES, "archive_ctc_runs.py"), missing, self.archive],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn(missing, done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1)  # one line

    def test_archiving_twice_gives_the_same_bytes(self):
        path = os.path.join(self.archive, "curved_f15_s1", "series.csv.gz")
        first = open(path, "rb").read()
        subprocess.run([sys.executable, os.path.join(FIGURES, "archive_ctc_runs.py"), self.results, self.archive],
                       check=True, capture_output=True)
        self.assertEqual(open(path, "rb").read(), first)


if __name__ == "__main__":
    unittest.main()
