#!/usr/bin/python3
"""Tests of studies/plot_study.py (run by ctest with /usr/bin/python3; exit 77 = skipped
when that interpreter lacks matplotlib or numpy)."""
import contextlib
import io
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPT = os.path.join(ROOT, "studies", "plot_study.py")
RESULT = os.path.join(ROOT, "studies", "study1", "results", "tracking_stage2")
REFERENCE = os.path.join(ROOT, "data", "reference", "running_3.5ms_4subjects_mean_sd.csv")

try:
    import numpy as np
    import matplotlib
    import matplotlib.colors
    import yaml  # noqa: F401
except ImportError as e:
    print("plot_study test skipped: %s has no matplotlib/numpy/PyYAML (%s); install python3-matplotlib "
          "python3-yaml"
          % (sys.executable, e))
    sys.exit(77)

sys.path.insert(0, os.path.join(ROOT, "studies"))
import plot_study as ps  # noqa: E402


class FigureSet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="plot_study_test_")
        cls.proc = subprocess.run([sys.executable, SCRIPT, "--reference", REFERENCE, "--out", cls.out,
                                   "stage2=" + RESULT], capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_writes_four_png_and_four_pdf(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for name in ps.FIGURES:
            for fmt, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
                path = os.path.join(self.out, "%s.%s" % (name, fmt))
                self.assertTrue(os.path.exists(path), path)
                self.assertGreater(os.path.getsize(path), 1000, path)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(4), magic, path)

    def test_png_is_300_dpi(self):
        # pHYs chunk: pixels per metre; 300 dpi = 11811 px/m.
        with open(os.path.join(self.out, "angles_grf.png"), "rb") as f:
            data = f.read()
        k = data.find(b"pHYs")
        self.assertGreater(k, 0)
        ppm_x, ppm_y, unit = struct.unpack(">IIB", data[k + 4:k + 13])
        self.assertEqual(unit, 1)
        self.assertAlmostEqual(ppm_x * 0.0254, 300, delta=0.5)


class StickFigureKinematics(unittest.TestCase):
    """The stick figures put the model's contact points where the simulation had them:
    under a loaded foot they are just below the ground (contact penetration), and no point
    is below the ground while its foot carries no force."""

    def test_feet_on_the_ground_in_stance_only(self):
        run = ps.Run("stage2", RESULT, "k", os.path.join(ROOT, "models", "runner2d.yaml"))
        skel = ps.Skeleton(run.model, run.model_path)
        series = ps.run_pose_series(run, skel)
        for side in skel.sides:
            fy = run.stride["GRF_y_%s_bw" % side]
            lowest = np.array([skel.contact_points(fr, side)[:, 1].min() for _, fr in series])
            loaded, free = fy > 0.3, fy < 1e-6
            self.assertTrue(loaded.any() and free.any())
            self.assertTrue(np.all(lowest[loaded] < 0.002), lowest[loaded])
            self.assertTrue(np.all(lowest[loaded] > -0.05), lowest[loaded])
            self.assertTrue(np.all(lowest[free] > -0.002), lowest[free].min())

    def test_reference_stance_on_the_ground_and_ballistic_flight(self):
        ref = ps.Reference(REFERENCE)
        skel = ps.Skeleton(ps.read_yaml(os.path.join(ROOT, "models", "runner2d.yaml")), "runner2d.yaml")
        T = 0.72
        series = ps.reference_pose_series(ref, skel, T)
        self.assertEqual(len(series), len(ref.pct))
        lowest = np.array([min(skel.contact_points(fr, s)[:, 1].min() for s in skel.sides) for _, fr in series])
        hip = np.array([fr[skel.root][0][1] for _, fr in series])
        fy = ref.mean["grf_y"][:-1]  # 100 % repeats 0 %
        stance = (fy > ps.REF_CONTACT_BW) | (np.roll(fy, -50) > ps.REF_CONTACT_BW)  # right | left
        stance = np.append(stance, stance[0])
        self.assertTrue(stance.any() and not stance.all())
        self.assertTrue(np.allclose(lowest[stance], 0, atol=1e-9))
        self.assertTrue(np.all(lowest[~stance] > -0.005), lowest[~stance].min())  # the foot may still touch
        dt = T / 100
        flight = [k for k in range(1, 100) if not (stance[k - 1] or stance[k] or stance[k + 1])]
        self.assertGreater(len(flight), 5)
        for k in flight:  # free fall of the hip between the stances
            self.assertAlmostEqual((hip[k + 1] - 2 * hip[k] + hip[k - 1]) / dt ** 2, -ps.GRAVITY, places=6)


class YamlReader(unittest.TestCase):
    def test_structures_and_scalars(self):
        text = ("# comment\nstatus: ok  # trailing\nn: 3\nx: -1.5e-3\nk: 5.0e7\nflag: true\nv: .nan\n"
                "s: \"a: b # c\"\nempty: \"\"\nnested:\n  a: {p: 1, q: [1, 2]}\n  b:\n    - {name: x, at: [0.0, -0.1]}\n"
                "    - type: T\n      sides: [r, l]\n      pts:\n        - 1\n        - 2\nlist:\n- 1\n- two\n"
                "multi: [1,\n  2, 3]\n")
        y = ps.parse_yaml(text)
        self.assertEqual(y["status"], "ok")
        self.assertEqual(y["n"], 3)
        self.assertEqual(y["x"], -1.5e-3)
        self.assertEqual(y["k"], 5.0e7)
        self.assertIs(y["flag"], True)
        self.assertTrue(math.isnan(y["v"]))
        self.assertEqual(y["s"], "a: b # c")
        self.assertEqual(y["empty"], "")
        self.assertEqual(y["nested"]["a"], {"p": 1, "q": [1, 2]})
        self.assertEqual(y["nested"]["b"], [{"name": "x", "at": [0.0, -0.1]},
                                            {"type": "T", "sides": ["r", "l"], "pts": [1, 2]}])
        self.assertEqual(y["list"], [1, "two"])
        self.assertEqual(y["multi"], [1, 2, 3])

    def test_bad_indentation_names_file_and_line(self):
        with self.assertRaises(ps.InputError) as e:
            ps.parse_yaml("a: 1\n    b: 2\n", "f.yaml")
        self.assertIn("f.yaml:2", str(e.exception))

    def test_numbers_stride_writes_are_numbers(self):
        # PyYAML alone (YAML 1.1) reads 5.0e7 and 1e-3 as strings; summaries and solutions hold such numbers.
        y = ps.parse_yaml("a: 5.0e7\nb: 1e-3\nc: -2E+4\nd: 0.5\ne: '1e-3'\nf: 7\n")
        self.assertEqual((y["a"], y["b"], y["c"], y["d"]), (5.0e7, 1e-3, -2e4, 0.5))
        self.assertEqual(y["e"], "1e-3")  # quoted stays a string
        self.assertIsInstance(y["f"], int)


class EmgOnOffBars(unittest.TestCase):
    def write(self, rows):
        fd, path = tempfile.mkstemp(suffix=".csv", prefix="plot_study_emg_")
        with os.fdopen(fd, "w") as f:
            f.write("pct_stride,GAS,TA_r\n" + "".join("%d,%s\n" % (k, r) for k, r in enumerate(rows)))
        self.addCleanup(os.remove, path)
        return path

    def test_on_intervals_become_bars_in_the_muscles_figure(self):
        rows = ["%d,%d" % (k < 40, 30 < k < 70) for k in range(101)]
        emg = ps.EmgOnOff(self.write(rows))
        self.assertEqual(sorted(emg.on), ["GAS", "TA"])
        self.assertEqual(int(emg.on["GAS"].sum()), 40)
        runs = [ps.Run(n, RESULT, c, os.path.join(ROOT, "models", "runner2d.yaml"))
                for n, c in (("a", "k"), ("b", "r"))]
        fig = ps.figure_muscles(runs, emg)
        bars = [c for ax in fig.axes for c in ax.collections if type(c).__name__ == "BrokenBarHCollection"
                or "PolyCollection" in type(c).__name__]
        self.assertEqual(len(bars), 2 * len(runs))  # GAS and TA, in every run's column
        groups = [n for n in runs[0].stride.names if n.endswith("_r_excitation")]
        self.assertEqual(len(fig.axes), len(groups) * len(runs))  # one column per run
        ps.plt.close(fig)

    def test_values_outside_0_1_name_file_and_column(self):
        path = self.write(["%d,1" % (2 if k == 5 else 0) for k in range(101)])
        with self.assertRaises(ps.InputError) as e:
            ps.EmgOnOff(path)
        self.assertIn(path, str(e.exception))
        self.assertIn("'GAS'", str(e.exception))


class Study2Figures(unittest.TestCase):
    """studies/study2/plot_study2.py on stand-in sweep folders (copies of RESULT)."""

    @classmethod
    def setUpClass(cls):
        sys.path.insert(0, os.path.join(ROOT, "studies", "study2"))
        import plot_study2
        plot_study2._load_plotting()
        cls.p2 = plot_study2
        cls.tmp = tempfile.mkdtemp(prefix="plot_study2_test_")
        cls.runs = []
        for name, reason in (("vmax_10", "time budget used"), ("vmax_12", "converged")):
            d = os.path.join(cls.tmp, name)
            os.makedirs(d)
            shutil.copy(os.path.join(RESULT, "stride.csv"), d)
            with open(os.path.join(RESULT, "summary.yaml")) as f:
                text = f.read().replace("stop_reason: time budget used", "stop_reason: " + reason)
            with open(os.path.join(d, "summary.yaml"), "w") as f:
                f.write(text)
        cls.sweeps = plot_study2.sweep_results(cls.tmp)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_cc_lines_break_at_the_seam_and_toe_off_is_marked(self):
        runs = self.sweeps["vmax"]
        fig = self.p2.figure_cc_profiles("vmax", runs, "force_fo", "CC force [Fo]")
        ax = fig.axes[0]
        lines = [l for l in ax.get_lines() if len(l.get_xdata()) > 2]
        self.assertEqual(len(lines), 2 * len(runs))  # two halves per run
        for l in lines:  # no line crosses the seam between the step and its mirror
            x = np.asarray(l.get_xdata())
            self.assertTrue(np.all(x <= 50) or np.all(x > 50), (x.min(), x.max()))
        to = 100 * runs[0][1].value("toe_off_fraction")
        verticals = [l.get_xdata()[0] for l in ax.get_lines() if len(l.get_xdata()) == 2
                     and l.get_xdata()[0] == l.get_xdata()[1]]
        self.assertTrue(any(abs(v - to) < 1e-9 for v in verticals), (to, verticals))
        self.p2.plt.close(fig)

    def test_unconverged_runs_are_hollow_in_sweep_speed(self):
        fig = self.p2.figure_sweep_speed(self.sweeps)
        ax = fig.axes[0]
        faces = [l.get_markerfacecolor() for l in ax.get_lines() if l.get_marker() == "o"]
        self.assertEqual(len(faces), 2)
        self.assertEqual(matplotlib.colors.to_hex(faces[0]), "#ffffff")  # vmax 10: budget used
        self.assertNotEqual(matplotlib.colors.to_hex(faces[1]), "#ffffff")  # vmax 12: converged
        self.p2.plt.close(fig)


class BadInput(unittest.TestCase):
    def run_main(self, argv):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            rc = ps.main(argv)
        return rc, err.getvalue()

    def test_argument_without_name(self):
        rc, err = self.run_main(["--out", tempfile.gettempdir(), RESULT])
        self.assertEqual(rc, 2)
        self.assertIn("NAME=RESULT_DIR", err)

    def test_missing_column_names_file_and_column(self):
        d = tempfile.mkdtemp(prefix="plot_study_bad_")
        try:
            for f in ("summary.yaml", "states.sto"):
                shutil.copy(os.path.join(RESULT, f), d)
            with open(os.path.join(RESULT, "stride.csv")) as src, open(os.path.join(d, "stride.csv"), "w") as dst:
                for line in src:
                    dst.write(line if line.startswith("#") else ",".join(line.split(",")[:3]) + "\n")
            rc, err = self.run_main(["--out", d, "bad=" + d])
            self.assertEqual(rc, 2)
            self.assertIn(os.path.join(d, "stride.csv"), err)
            self.assertIn("no column 'hip_flexion_r_deg'", err)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(verbosity=2)
