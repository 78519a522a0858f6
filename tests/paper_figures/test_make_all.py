#!/usr/bin/env python3
"""CTest (label unit): `make figures` (paper-figures/make_all.py) picks the scripts for the folders
that are there, draws the committed archives' profiles on an empty results folder, never points a
report at a tracked file, and fails exactly when a called script fails."""
import io
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "paper-figures")
sys.path.insert(0, FIGURES)

import make_all  # noqa: E402


def scripts(job_list):
    """{label: script name} of the jobs that would run."""
    return {label: os.path.basename(argv[1]) for label, argv, _ in job_list if argv}


class MakeAllTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.results = os.path.join(self.tmp.name, "results")

    def tearDown(self):
        self.tmp.cleanup()

    def touch(self, *parts):
        path = os.path.join(self.results, *parts)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w").close()

    def test_an_empty_results_folder_draws_the_archived_profiles_only(self):
        run = scripts(make_all.jobs(self.results))
        archived = {p for p in os.listdir(make_all.CHAPTER6_ARCHIVE)
                    if os.path.isdir(os.path.join(make_all.CHAPTER6_ARCHIVE, p))}
        self.assertTrue(archived, "the chapter 6 archive holds no profile")
        self.assertEqual(sorted(s for s in run.values() if s == "chapter6.py"), ["chapter6.py"] * len(archived))
        self.assertIn("chapter4_resolution.py", run.values())
        self.assertEqual(set(run.values()) - {"chapter6.py", "chapter4_resolution.py"}, set())

    def test_each_folder_gets_its_script(self):
        self.touch("validation", "pendulum_swing.csv")
        self.touch("validation", "pendulum_tip.csv")
        self.touch("validation", "summary.csv")
        self.touch("chapter3", "quick", "sphere_cd.csv")
        self.touch("chapter4", "quick", "baseline", "summary.csv")
        self.touch("chapter4", "resolution", "smoke", "baseline_N10", "summary.csv")
        self.touch("chapter5", "full", "n_0.5", "summary.csv")
        self.touch("chapter6", "contact", "quick", "aw_0_s1", "summary.csv")
        self.touch("stress", "stability.csv")
        self.touch("bench", "lbm.csv")
        self.touch("demo", "baseline", "demo", "profiles.csv")
        os.makedirs(os.path.join(self.results, "demo", "power_law_channel"))
        run = scripts(make_all.jobs(self.results))
        for script in ("pendulum.py", "chapter3.py", "validation_error_vs_time.py", "chapter4.py", "chapter5.py",
                       "chapter6_contact.py", "stability_map.py", "bench.py", "demo_cilium.py", "demo_power_law.py"):
            self.assertIn(script, run.values())
        # chapter4/resolution and chapter6/contact are side studies, not chapter 4 / 6 profiles
        self.assertEqual(list(run.values()).count("chapter4.py"), 1)
        self.assertIn(f"chapter 4 resolution ({os.path.join(self.results, 'chapter4', 'resolution', 'smoke')})", run)
        self.assertNotIn(f"chapter 6 ({os.path.join(self.results, 'chapter6', 'contact')})", run)
        # the quick chapter 3 folder has no pendulum tables: skipped, not called
        self.assertNotIn(f"pendulum ({os.path.join(self.results, 'chapter3', 'quick')})", run)

    def test_no_report_is_written_over_a_tracked_file(self):
        self.touch("chapter4", "quick", "baseline", "summary.csv")
        for _, argv, _ in make_all.jobs(self.results):
            for arg in (argv or [])[2:]:
                if arg.endswith(".md"):
                    self.assertTrue(os.path.abspath(arg).startswith(self.results + os.sep), arg)

    def test_the_exit_status_is_1_exactly_when_a_script_failed(self):
        original = make_all.jobs
        try:
            cases = {
                "all skipped": ([("a", None, "x")], 0),
                "one succeeded": ([("a", [sys.executable, "-c", "pass"], None), ("b", None, "y")], 0),
                "one failed": ([("a", [sys.executable, "-c", "pass"], None),
                                ("b", [sys.executable, "-c", "raise SystemExit(3)"], None)], 1),
            }
            for name, (job_list, want) in cases.items():
                make_all.jobs = lambda results, job_list=job_list: job_list
                with redirect_stdout(io.StringIO()):
                    self.assertEqual(make_all.main(["make_all.py", self.results]), want, name)
        finally:
            make_all.jobs = original


if __name__ == "__main__":
    unittest.main()
