#!/usr/bin/python3
"""Tests of studies/study3/plot_study3.py and table_study3.py on stand-in results
(three copies of study 1's tracking_stage3 folder, one with changed peaks), run by
ctest with /usr/bin/python3; exit 77 = skipped without matplotlib or numpy."""
import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUDY = os.path.join(ROOT, "studies", "study3")
RESULT = os.path.join(ROOT, "studies", "study1", "results", "tracking_stage3")
REFERENCE = os.path.join(ROOT, "data", "reference", "running_3.5ms_4subjects_mean_sd.csv")

try:
    import numpy  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError as e:
    print("plot_study3 test skipped: %s has no matplotlib/numpy (%s)" % (sys.executable, e))
    sys.exit(77)

sys.path.insert(0, STUDY)
import plot_study3  # noqa: E402
import table_study3  # noqa: E402


def make_standins(root):
    """young, older, strengthened: copies of RESULT (no best.yaml: the default model);
    older's HAM peak stress halved and its stride length +0.1 m."""
    for name in ("young", "older", "strengthened"):
        d = os.path.join(root, name)
        os.makedirs(d)
        for f in ("summary.yaml", "stride.csv", "states.sto"):
            shutil.copy(os.path.join(RESULT, f), d)
    path = os.path.join(root, "older", "summary.yaml")
    with open(path) as f:
        text = f.read()
    ham = re.search(r"HAM: \{energy_j: [^,]+, peak_stress_n_per_cm2: ([^,]+),", text)
    sl = re.search(r"stride_length_m: (\S+)", text)
    text = text.replace(ham.group(0), ham.group(0).replace(ham.group(1), repr(float(ham.group(1)) / 2)))
    text = text.replace(sl.group(0), "stride_length_m: %r" % (float(sl.group(1)) + 0.1))
    with open(path, "w") as f:
        f.write(text)
    return float(ham.group(1)), float(sl.group(1))


class Figures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="plot_study3_test_")
        cls.ham, cls.sl = make_standins(os.path.join(cls.tmp, "results"))
        cls.out = os.path.join(cls.tmp, "figures")
        cls.proc = subprocess.run([sys.executable, os.path.join(STUDY, "plot_study3.py"), "--reference", REFERENCE,
                                   "--results", os.path.join(cls.tmp, "results"), "--out", cls.out],
                                  capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_writes_three_png_and_three_pdf(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for name in plot_study3.FIGURES:
            for fmt, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
                path = os.path.join(self.out, "%s.%s" % (name, fmt))
                self.assertTrue(os.path.exists(path), path)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(4), magic, path)

    def table(self, *extra):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = table_study3.main(["--results", os.path.join(self.tmp, "results")] + list(extra))
        self.assertEqual(rc, 0)
        return out.getvalue()

    def row(self, text, label):
        line = next(l for l in text.splitlines() if l.startswith("| %s |" % label))
        return [c.strip() for c in line.strip("|").split("|")]

    def test_table_shows_each_runs_values_and_the_changes(self):
        text = self.table()
        cells = self.row(text, "stride length [m]")
        self.assertEqual(cells[1:4], ["%.3f" % self.sl, "%.3f" % (self.sl + 0.1), "%.3f" % self.sl])
        self.assertTrue(cells[4].startswith("+0.100"), cells)
        self.assertTrue(cells[5].startswith("-0.100"), cells)
        ham = self.row(text, "**HAM** (restored)")
        self.assertEqual(ham[1:4], ["%.1f" % self.ham, "%.1f" % (self.ham / 2), "%.1f" % self.ham])
        for label in ("knee flexion at heel-strike [deg]", "knee range, stance [deg]", "knee range, swing [deg]",
                      "vertical impact peak [BW]", "loading rate [BW/s]", "external work [J/(m kg)]",
                      "vertical CoM excursion [cm]", "metabolic power [W/kg]", "CoT [J/(m kg)]",
                      "peak knee contact force [BW]", "stride frequency [Hz]"):
            self.assertNotIn("-", self.row(text, label)[1:4], label)

    def test_readme_block_is_replaced(self):
        readme = os.path.join(self.tmp, "README.md")
        with open(readme, "w") as f:
            f.write("# t\n\n%s\nTO BE FILLED\n%s\n\nafter\n" % (table_study3.BEGIN, table_study3.END))
        self.table("--readme", readme)
        self.table("--readme", readme)  # twice: the block is replaced, not appended
        with open(readme) as f:
            text = f.read()
        self.assertNotIn("TO BE FILLED", text)
        self.assertEqual(text.count("| stride length [m] |"), 1)
        self.assertTrue(text.startswith("# t\n") and text.endswith("\n\nafter\n"))


class BadInput(unittest.TestCase):
    def run_main(self, module, argv):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            rc = module.main(argv)
        return rc, err.getvalue()

    def test_missing_older_run_names_the_folder(self):
        d = tempfile.mkdtemp(prefix="plot_study3_bad_")
        try:
            os.makedirs(os.path.join(d, "young"))
            for module, extra in ((plot_study3, ["--out", d]), (table_study3, [])):
                rc, err = self.run_main(module, ["--results", d] + extra)
                self.assertEqual(rc, 2)
                self.assertIn(os.path.join(d, "older"), err)
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def test_missing_peak_names_file_and_key(self):
        d = tempfile.mkdtemp(prefix="plot_study3_bad_")
        try:
            make_standins(d)
            path = os.path.join(d, "young", "summary.yaml")
            with open(path) as f:
                text = f.read()
            with open(path, "w") as f:
                f.write(re.sub(r"(GAS: \{energy_j: [^,]+), peak_stress_n_per_cm2: [^,]+,", r"\1,", text))
            rc, err = self.run_main(table_study3, ["--results", d])
            self.assertEqual(rc, 2)
            self.assertIn(path, err)
            self.assertIn("muscles.GAS.peak_stress_n_per_cm2", err)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(verbosity=2)
