#!/usr/bin/python3
"""Tests of studies/study2/table_study2.py on stand-in results (copies of the
nominal sprint's summary.yaml, one with a changed speed and stride frequency),
run by ctest with /usr/bin/python3; exit 77 = skipped without matplotlib."""
import contextlib
import io
import os
import re
import shutil
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUDY = os.path.join(ROOT, "studies", "study2")
SPRINT = os.path.join(STUDY, "results", "sprint", "summary.yaml")

try:
    import matplotlib  # noqa: F401  (plot_study, whose YAML reader the table uses, needs it)
except ImportError as e:
    print("table_study2 test skipped: %s has no matplotlib (%s)" % (sys.executable, e))
    sys.exit(77)

sys.path.insert(0, STUDY)
import table_study2  # noqa: E402


def value(text, key):
    return float(re.search(r"^%s: (\S+)" % key, text, re.M).group(1))


class Table(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="table_study2_test_")
        with open(SPRINT) as f:
            text = f.read()
        cls.v0, cls.f0 = value(text, "speed_m_per_s"), value(text, "stride_frequency_hz")
        with open(os.path.join(os.path.dirname(SPRINT), "outputs.sto")) as f:
            lines = f.read().splitlines()
        header = lines.index("endheader") + 1
        col = lines[header].split("\t").index("com_vy")
        rows = [l.split("\t") for l in lines[header + 1:] if l.strip()]
        cls.sto_vy_change = float(rows[-1][col]) - float(rows[0][col])
        cls.stance = value(text, "stance_fraction")
        attempt = re.search(r"\{folder: attempt_0, lower: (\S+), upper: (\S+), optimum: (\S+),", text)
        cls.lower, cls.upper, cls.vx = (float(g) for g in attempt.groups())
        assert cls.vx - cls.lower < 1e-3, "the committed sprint no longer starts on its lower bound"
        for name, speed, freq in (("nominal", cls.v0, cls.f0), ("faster", 1.1 * cls.v0, 2 * cls.f0)):
            d = os.path.join(cls.tmp, name)
            os.makedirs(d)
            t = re.sub(r"^speed_m_per_s: \S+", "speed_m_per_s: %r" % speed, text, flags=re.M)
            t = re.sub(r"^stride_frequency_hz: \S+", "stride_frequency_hz: %r" % freq, t, flags=re.M)
            if name == "faster":  # off the bound
                t = t.replace(attempt.group(0), attempt.group(0).replace("optimum: " + attempt.group(3),
                                                                         "optimum: %r" % (cls.vx + 0.5)))
            if name == "faster":  # the key of newer summaries
                t = t.replace("\nperiodicity:", "\ncom_vertical_velocity_change_m_per_s: -0.25\nperiodicity:", 1)
            else:  # an older summary: from outputs.sto
                shutil.copy(os.path.join(os.path.dirname(SPRINT), "outputs.sto"), d)
            with open(os.path.join(d, "summary.yaml"), "w") as f:
                f.write(t)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_table(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = table_study2.main(list(args))
        return rc, out.getvalue(), err.getvalue()

    def cells(self, text, name):
        line = next(l for l in text.splitlines() if l.startswith("| %s |" % name))
        return [c.strip() for c in line.strip("|").split("|")]

    def test_each_run_is_a_row_with_its_own_values_and_the_change_against_the_nominal(self):
        rc, text, _ = self.run_table("nominal=" + os.path.join(self.tmp, "nominal"),
                                     "faster=" + os.path.join(self.tmp, "faster"))
        self.assertEqual(rc, 0)
        nominal, faster = self.cells(text, "nominal"), self.cells(text, "faster")
        self.assertEqual(nominal[1], "%.3f" % self.v0)
        self.assertEqual(nominal[2], "+0.0 %")
        self.assertEqual(faster[1], "%.3f" % (1.1 * self.v0))
        self.assertEqual(faster[2], "+10.0 %")
        # stance in ms = stance fraction x stride duration (1 / frequency)
        self.assertTrue(nominal[6].startswith("%.0f (" % (1000 * self.stance / self.f0)), nominal[6])
        self.assertTrue(faster[6].startswith("%.0f (" % (500 * self.stance / self.f0)), faster[6])
        # the initial forward speed: the bound rule's final optimum, on its lower bound here
        self.assertEqual(nominal[3], "%.2f in [%g, %g] (lower bound)" % (self.vx, self.lower, self.upper))
        self.assertEqual(faster[3], "%.2f in [%g, %g]" % (self.vx + 0.5, self.lower, self.upper))
        # the CoM's vertical velocity change: the summary's key, else outputs.sto's last minus first com_vy
        self.assertEqual(faster[11], "-0.25")
        self.assertEqual(nominal[11], "%+.2f" % self.sto_vy_change)

    def test_the_nominal_can_be_any_run(self):
        rc, text, _ = self.run_table("--nominal", "faster", "nominal=" + os.path.join(self.tmp, "nominal"),
                                     "faster=" + os.path.join(self.tmp, "faster"))
        self.assertEqual(rc, 0)
        self.assertEqual(self.cells(text, "nominal")[2], "%+.1f %%" % (100 * (1 / 1.1 - 1)))

    def test_readme_block_is_replaced_and_the_rest_kept(self):
        readme = os.path.join(self.tmp, "README.md")
        with open(readme, "w") as f:
            f.write("head\n%s\nold\n%s\ntail\n" % (table_study2.BEGIN, table_study2.END))
        rc, _, _ = self.run_table("--readme", readme, "nominal=" + os.path.join(self.tmp, "nominal"))
        self.assertEqual(rc, 0)
        with open(readme) as f:
            text = f.read()
        self.assertTrue(text.startswith("head\n") and text.endswith("tail\n"), text)
        self.assertNotIn("old", text)
        self.assertIn("| nominal | %.3f |" % self.v0, text)

    def test_a_named_block_is_replaced_and_the_default_block_kept(self):
        readme = os.path.join(self.tmp, "README2.md")
        second = table_study2.markers("steady")
        with open(readme, "w") as f:
            f.write("%s\nfirst\n%s\n%s\nsecond\n%s\n" % (table_study2.BEGIN, table_study2.END, second[0], second[1]))
        rc, _, _ = self.run_table("--readme", readme, "--block", "steady", "nominal=" + os.path.join(self.tmp, "nominal"))
        self.assertEqual(rc, 0)
        with open(readme) as f:
            text = f.read()
        self.assertIn("first", text)
        self.assertNotIn("second", text)
        self.assertIn("| nominal | %.3f |" % self.v0, text.split(second[0])[1])

    def test_bad_input_names_the_file_or_argument_and_exits_2(self):
        rc, _, err = self.run_table("lost=" + os.path.join(self.tmp, "nowhere"))
        self.assertEqual(rc, 2)
        self.assertIn(os.path.join(self.tmp, "nowhere", "summary.yaml"), err)
        rc, _, err = self.run_table("no_equals_sign")
        self.assertEqual(rc, 2)
        self.assertIn("NAME=DIR", err)
        rc, _, err = self.run_table("--nominal", "other", "nominal=" + os.path.join(self.tmp, "nominal"))
        self.assertEqual(rc, 2)
        self.assertIn("--nominal 'other'", err)


if __name__ == "__main__":
    unittest.main()
