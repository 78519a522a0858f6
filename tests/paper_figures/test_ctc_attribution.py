#!/usr/bin/env python3
"""CTest (label unit): the chapter 6 attribution report (paper-figures/chapter6_attribution.py) puts
a case's runs in its baseline's place in the main comparison table: a change that brings a
differing row within the thesis's rule is listed as making it agree, and one that does not is not."""
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "paper-figures")
sys.path.insert(0, FIGURES)

import chapter6_attribution  # noqa: E402

sys.path.insert(0, HERE)
import ctc_fixture  # noqa: E402


def write_run(folder, mean_bonds, max_bonds):
    """One ended curved f = 30 run."""
    summary = {"finished": 1, "transit_time": 15.0, "mean_bonds": mean_bonds, "max_bonds": max_bonds,
               "bonds_formed": 3, "formation_sites": 2, "max_area_expansion": 0.01, "max_leaks": 0, "seconds": 10}
    series = "time,y,z,speed,bonds,axis_offset\n" + "".join(f"{0.01 * k:.2f},{0.3 * k},7,10,{k % 2},1\n" for k in range(200))
    ctc_fixture.write_run(folder, summary, series)


class AttributionTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        self.main, self.out = os.path.join(root, "main"), os.path.join(root, "study")
        write_run(os.path.join(self.main, "curved_f30_s1"), 1.0, 30)  # thesis 0.159 and 7: both differ
        write_run(os.path.join(self.out, "curved_f30-calm_s1"), 0.2, 8)  # within a factor 2 of both
        # The rough case's run is only in the study's committed archive (runs/<profile of OUT>), as on
        # a fresh clone whose results folder lacks it: the report reads it from there.
        self.study = os.path.join(root, "attribution")
        write_run(os.path.join(self.study, "runs", "study", "curved_f30-rough_s1"), 2.0, 40)  # still differs
        self.cases = os.path.join(root, "cases.txt")
        with open(self.cases, "w") as f:
            f.write("# name|scene|overrides\ncurved_f30-calm|x.ini|--set a=1\ncurved_f30-rough|x.ini|--set a=2\n"
                    "curved_f30-unrun|x.ini|--set a=3\n")
        self.saved = (chapter6_attribution.CASES_FILE, chapter6_attribution.MAIN_OUT, chapter6_attribution.MAIN_ARCHIVE,
                      chapter6_attribution.STUDY)
        chapter6_attribution.CASES_FILE, chapter6_attribution.MAIN_OUT = self.cases, self.main
        chapter6_attribution.STUDY = self.study
        chapter6_attribution.MAIN_ARCHIVE = os.path.join(root, "no_archive")
        self.report = os.path.join(root, "REPORT.md")
        chapter6_attribution.main(["chapter6_attribution.py", self.out, self.report])
        with open(self.report) as f:
            self.text = f.read()

    def tearDown(self):
        (chapter6_attribution.CASES_FILE, chapter6_attribution.MAIN_OUT, chapter6_attribution.MAIN_ARCHIVE,
         chapter6_attribution.STUDY) = self.saved
        self.tmp.cleanup()

    def line(self, start):
        return next(line for line in self.text.splitlines() if line.startswith(start))

    def test_the_change_that_brings_a_row_within_the_rule_is_named(self):
        for quantity in ("mean bond number", "max bond number"):
            line = self.line(f"* **{quantity} (curved_f30)**")
            self.assertIn("made to agree by `curved_f30-calm`", line)
            self.assertNotIn("rough", line)

    def test_each_case_table_gives_the_baseline_and_its_own_verdict(self):
        section = self.text.split("### curved_f30-rough", 1)[1]
        row = next(line for line in section.splitlines() if line.startswith("| mean bond number |"))
        self.assertEqual(row, "| mean bond number | 0.159 | 1 (differs) | 2 (differs) |  |")
        section = self.text.split("### curved_f30-calm", 1)[1].split("###", 1)[0]
        row = next(line for line in section.splitlines() if line.startswith("| mean bond number |"))
        self.assertEqual(row, "| mean bond number | 0.159 | 1 (differs) | 0.2 (agrees) | yes |")

    def test_a_case_without_runs_is_listed_as_not_run(self):
        self.assertIn("Not run yet: `curved_f30-unrun`.", self.text)


if __name__ == "__main__":
    unittest.main()
