#!/usr/bin/env python3
"""stride export-opensim, checked without OpenSim.

Runs `stride export-opensim` on the shipped running solution and checks the
files against the model file itself:
- model.osim parses as XML; its bodies and masses are the model's segments,
  its coordinates OpenSim's gait10dof18musc names with ranges that hold the
  motion, its 18 Millard2012 muscles have the model's Fo = PCSA sigma, Lo, Ls;
- the muscle paths, evaluated here by our own forward kinematics of the .osim
  joints (PinJoint about z at the parent offset), give the model's L_MT
  polynomial (runner2d.yaml) along the exported motion within a few mm;
- motion.mot reads back (header counts, degrees, a full stride of time);
- grf.mot's vertical force obeys the momentum balance of the simulated step
  against the centre of mass velocity of `stride simulate`'s outputs.sto, its
  second half mirrors the first, and external_loads.xml names its columns.
Usage: opensim_export_test.py STRIDE_EXE SOURCE_DIR
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

try:
    import yaml
except ImportError:  # pragma: no cover
    print("python3-yaml missing: skipped")
    sys.exit(77)

STRIDE, SOURCE = sys.argv[1], sys.argv[2]


def read_storage(path):
    """(header dict, column names, rows) of an OpenSim .sto/.mot file."""
    with open(path) as f:
        lines = f.read().splitlines()
    end = lines.index("endheader")
    header = dict(l.split("=", 1) for l in lines[1:end] if "=" in l and not l.startswith("#"))
    names = lines[end + 1].split("\t")
    rows = [[float(v) for v in l.split("\t")] for l in lines[end + 2:] if l.strip()]
    return header, names, rows


def floats(text):
    return [float(v) for v in text.split()]


class Export(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "osim")
        solution = os.path.join(SOURCE, "models", "runner2d_running.yaml")
        run = subprocess.run([STRIDE, "export-opensim", solution, "-o", cls.out],
                             capture_output=True, text=True)
        if run.returncode != 0:
            raise AssertionError("export-opensim failed: " + run.stdout + run.stderr)
        with open(solution) as f:
            cls.solution = yaml.safe_load(f)
        with open(os.path.join(SOURCE, "models", cls.solution["model"])) as f:
            cls.model = yaml.safe_load(f)
        cls.osim = ET.parse(os.path.join(cls.out, "model.osim")).getroot().find("Model")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_bodies_and_masses(self):
        bodies = {b.get("name"): float(b.find("mass").text) for b in self.osim.iter("Body")}
        segments = self.model["segments"]
        expected = {"trunk": segments["trunk"]["mass"]}
        for seg in ("thigh", "shank", "foot", "toes"):
            for side in ("r", "l"):
                expected[seg + "_" + side] = segments[seg]["mass"]
        self.assertEqual(set(bodies), set(expected))
        for name, mass in expected.items():
            self.assertAlmostEqual(bodies[name], mass, places=9, msg=name)
        self.assertAlmostEqual(sum(bodies.values()), self.model["body"]["mass"], delta=0.05)
        thigh = [b for b in self.osim.iter("Body") if b.get("name") == "thigh_r"][0]
        self.assertEqual(floats(thigh.find("mass_center").text)[:2], segments["thigh"]["com"])
        self.assertAlmostEqual(floats(thigh.find("inertia").text)[2], segments["thigh"]["izz"], places=9)

    def coordinates(self):
        return {c.get("name"): floats(c.find("range").text) for c in self.osim.iter("Coordinate")}

    def test_coordinates_have_opensim_names_and_hold_the_motion(self):
        coords = self.coordinates()
        names = {"pelvis_tilt", "pelvis_tx", "pelvis_ty"}
        for side in ("r", "l"):
            names |= {n + "_" + side for n in ("hip_flexion", "knee_angle", "ankle_angle", "mtp_angle")}
        self.assertEqual(set(coords), names)
        self.assertEqual(len(list(self.osim.iter("CustomJoint"))), 1)
        self.assertEqual(len(list(self.osim.iter("PinJoint"))), 8)
        header, cols, rows = read_storage(os.path.join(self.out, "motion.mot"))
        for i, name in enumerate(cols[1:], start=1):
            lo, hi = coords[name]
            scale = 1.0 if name in ("pelvis_tx", "pelvis_ty") else math.pi / 180
            for r in rows:
                self.assertTrue(lo - 1e-9 <= r[i] * scale <= hi + 1e-9, name)

    def muscles(self):
        return {m.get("name"): m for m in self.osim.iter("Millard2012EquilibriumMuscle")}

    def test_muscle_parameters_are_the_models(self):
        muscles = self.muscles()
        self.assertEqual(len(muscles), 18)
        sigma = self.model["muscle_defaults"]["specific_tension"]
        for spec in self.model["muscles"]:
            for side in ("r", "l"):
                m = muscles[spec["name"] + "_" + side]
                self.assertAlmostEqual(float(m.find("max_isometric_force").text), spec["pcsa"] * sigma, places=6)
                self.assertAlmostEqual(float(m.find("optimal_fiber_length").text), spec["optimal_length"], places=12)
                self.assertAlmostEqual(float(m.find("tendon_slack_length").text), spec["slack_length"], places=12)

    def frames(self, q):
        """Frame (angle, x, y) of every body in the root's frame, from the .osim joints."""
        joints = {}
        for j in self.osim.iter("PinJoint"):
            offsets = {f.get("name"): f for f in j.iter("PhysicalOffsetFrame")}
            parent = offsets[j.find("socket_parent_frame").text]
            child = offsets[j.find("socket_child_frame").text]
            joints[child.find("socket_parent").text.split("/")[-1]] = (
                parent.find("socket_parent").text.split("/")[-1],
                floats(parent.find("translation").text), j.find("coordinates/Coordinate").get("name"))
        out = {"trunk": (0.0, 0.0, 0.0)}
        while len(out) <= len(joints):
            for body, (parent, loc, coord) in joints.items():
                if body in out or parent not in out:
                    continue
                a, x, y = out[parent]
                out[body] = (a + q[coord], x + math.cos(a) * loc[0] - math.sin(a) * loc[1],
                             y + math.sin(a) * loc[0] + math.cos(a) * loc[1])
        return out

    def osim_length(self, muscle, q):
        frames = self.frames(q)
        pts = []
        for p in muscle.iter("PathPoint"):
            a, x, y = frames[p.find("socket_parent_frame").text.split("/")[-1]]
            px, py = floats(p.find("location").text)[:2]
            pts.append((x + math.cos(a) * px - math.sin(a) * py, y + math.sin(a) * px + math.cos(a) * py))
        return sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))

    def model_length(self, spec, q, side):
        """L_MT of runner2d.yaml's path polynomial (user angles in rad, 1.80 m lengths, scaled)."""
        signs = {j["name"]: j["user_sign"] for j in self.model["joints"]}
        names = {"hip": "hip_flexion", "knee": "knee_angle", "ankle": "ankle_angle", "mtp": "mtp_angle"}
        t = [signs[c] * q[names[c] + "_" + side] for c in spec["path"]["coordinates"]]
        c = spec["path"]["coefficients"]
        if len(t) == 1:
            value = c[0] + c[1] * t[0] + c[2] * t[0] ** 2
        else:
            value = c[0] + c[1] * t[0] + c[2] * t[1] + c[3] * t[0] ** 2 + c[4] * t[1] ** 2 + c[5] * t[0] * t[1]
        return self.model["muscle_defaults"]["path_length_scale"] * value

    def test_paths_give_the_models_lengths_along_the_motion(self):
        _, cols, rows = read_storage(os.path.join(self.out, "motion.mot"))
        muscles = self.muscles()
        worst = 0.0
        for spec in self.model["muscles"]:
            for side in ("r", "l"):
                m = muscles[spec["name"] + "_" + side]
                self.assertGreaterEqual(len(list(m.iter("PathPoint"))), 2)
                sq = 0.0
                for r in rows[::10]:
                    q = {n: math.radians(v) for n, v in zip(cols[1:], r[1:])}
                    sq += (self.osim_length(m, q) - self.model_length(spec, q, side)) ** 2
                rms = math.sqrt(sq / len(rows[::10]))
                worst = max(worst, rms)
                self.assertLess(rms, 0.006, "%s_%s: L_MT RMS %.1f mm" % (spec["name"], side, 1000 * rms))
        print("worst L_MT RMS along the motion: %.2f mm" % (1000 * worst))

    def test_motion_reads_back_as_a_full_stride(self):
        header, cols, rows = read_storage(os.path.join(self.out, "motion.mot"))
        self.assertEqual(header["inDegrees"], "yes")
        self.assertEqual(int(header["nRows"]), len(rows))
        self.assertEqual(int(header["nColumns"]), len(cols))
        self.assertEqual(cols[0], "time")
        times = [r[0] for r in rows]
        self.assertTrue(all(b > a for a, b in zip(times, times[1:])))
        self.assertAlmostEqual(times[-1] - times[0], self.solution["stride_duration"], delta=0.002)
        tx = cols.index("pelvis_tx")
        self.assertGreater(rows[-1][tx] - rows[0][tx], 1.0)  # it runs forward

    def test_grf_obeys_momentum_balance_and_mirrors(self):
        """Vertical momentum over the step: int F_y dt - m g T/2 = m (v_y(T/2) - v_y(0)), with the
        centre of mass velocity of the simulation's own outputs.sto; the second half of the stride
        is the first with the feet swapped."""
        _, cols, rows = read_storage(os.path.join(self.out, "grf.mot"))
        sim = os.path.join(self.tmp.name, "sim")
        subprocess.run([STRIDE, "simulate", os.path.join(SOURCE, "models", "runner2d_running.yaml"), "-o", sim],
                       check=True, capture_output=True)
        _, ocols, orows = read_storage(os.path.join(sim, "outputs.sto"))
        vy = ocols.index("com_vy")
        half = self.solution["stride_duration"] / 2
        first = [r for r in rows if r[0] <= orows[-1][0] + 1e-9]
        fy = [cols.index("ground_force_%s_vy" % s) for s in ("r", "l")]
        impulse = sum(0.5 * (sum(a[i] for i in fy) + sum(b[i] for i in fy)) * (b[0] - a[0])
                      for a, b in zip(first, first[1:]))
        mass, g = self.model["body"]["mass"], self.model["body"]["gravity"]
        duration = first[-1][0] - first[0][0]
        change = mass * (orows[-1][vy] - orows[0][vy]) * duration / (orows[-1][0] - orows[0][0])
        self.assertAlmostEqual(impulse - mass * g * duration, change, delta=0.04 * mass * g * half)
        n = len(first) - 1  # rows[n] is the mirror of rows[0]
        for i in range(0, n, 25):
            self.assertAlmostEqual(rows[i + n][cols.index("ground_force_l_vy")],
                                   rows[i][cols.index("ground_force_r_vy")], places=9)
            self.assertAlmostEqual(rows[i + n][0] - rows[i][0], half, places=9)
        loads = ET.parse(os.path.join(self.out, "external_loads.xml")).getroot()
        forces = list(loads.iter("ExternalForce"))
        self.assertEqual(len(forces), 2)
        for f in forces:
            for key, suffix in (("force_identifier", ("x", "y", "z")), ("point_identifier", ("x", "y", "z"))):
                for s in suffix:
                    self.assertIn(f.find(key).text + s, cols)
            self.assertIn(f.find("applied_to_body").text, {b.get("name") for b in self.osim.iter("Body")})


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
