#!/usr/bin/env python3
"""stride compare: one row per run, the numbers of its summary.yaml.

- Each CSV cell is the summary's value (stance and flight in % of the
  stride), criteria as the union of the runs' `criteria:` keys;
- a run that fell (gait measures .nan) keeps its status and empty gait cells;
- a folder without summary.yaml is an input error (exit 2) naming it.
Usage: compare_test.py STRIDE_EXE
"""
import os
import subprocess
import sys
import tempfile
import unittest

STRIDE = sys.argv[1]

OK = """status: ok
speed_m_per_s: 3.053187537
stride_length_m: 2.125732214
stride_frequency_hz: 1.436299227
stance_fraction: 0.3529987938
flight_fraction: 0.2926856465
cot_j_per_m_kg: 5.262232214
peak_vgrf_bw: 2.863358503
criteria:
  min_act: 1.487982775
  min_cot: 4.643207022
rmse_sd:
  mean: 2.046127924
optimization:
  evaluations: 99294
"""
FELL = """# NOT A GAIT: the step fell at 0.1 s of 0.35 s; its gait measures are .nan (not measured)
status: fell
failed: true
speed_m_per_s: .nan
stride_length_m: .nan
stride_frequency_hz: .nan
stance_fraction: .nan
flight_fraction: .nan
cot_j_per_m_kg: .nan
peak_vgrf_bw: .nan
criteria:
  min_act: 0.5
  max_speed: -1.2
"""


class Compare(unittest.TestCase):
    def test_table_of_two_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name, text in (("good", OK), ("fallen", FELL)):
                os.mkdir(os.path.join(tmp, name))
                with open(os.path.join(tmp, name, "summary.yaml"), "w") as f:
                    f.write(text)
            r = subprocess.run([STRIDE, "compare", os.path.join(tmp, "good"), os.path.join(tmp, "fallen"), "--csv"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            lines = r.stdout.strip().splitlines()
            header = lines[0].split(",")
            rows = [dict(zip(header, l.split(","))) for l in lines[1:]]
            self.assertEqual([row["run"] for row in rows], ["good", "fallen"])
            good, fallen = rows
            self.assertAlmostEqual(float(good["speed_m_per_s"]), 3.053, places=3)
            self.assertAlmostEqual(float(good["stance_pct"]), 35.3, places=1)
            self.assertAlmostEqual(float(good["flight_pct"]), 29.3, places=1)
            self.assertAlmostEqual(float(good["cot_j_per_m_kg"]), 5.26, places=2)
            self.assertAlmostEqual(float(good["peak_vgrf_bw"]), 2.86, places=2)
            self.assertAlmostEqual(float(good["min_act"]), 1.488, places=3)
            self.assertAlmostEqual(float(good["rmse_sd_mean"]), 2.05, places=2)
            self.assertEqual(good["evaluations"], "99294")
            self.assertEqual(good["max_speed"], "")  # a criterion only the other run has
            self.assertEqual(fallen["status"], "fell")
            for key in ("speed_m_per_s", "stride_length_m", "stance_pct", "cot_j_per_m_kg", "peak_vgrf_bw"):
                self.assertEqual(fallen[key], "", key)
            self.assertAlmostEqual(float(fallen["max_speed"]), -1.2)
            text = subprocess.run([STRIDE, "compare", os.path.join(tmp, "good"), os.path.join(tmp, "fallen")],
                                  capture_output=True, text=True)
            self.assertEqual(text.returncode, 0)
            self.assertIn("fallen", text.stdout)
            missing = subprocess.run([STRIDE, "compare", os.path.join(tmp, "nothing")], capture_output=True, text=True)
            self.assertEqual(missing.returncode, 2)
            self.assertIn("nothing", missing.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
