#!/usr/bin/env python3
"""stride animate: a GIF of the shipped solution, and its input errors.

- The GIF has one frame per 1/(fps x slowdown) s of the full stride (the
  default slowdown is 4: a 0.7 s stride at 30 fps is ~84 frames), and the
  runner moves between frames.
- A file that is neither .gif nor .mp4, and an .mp4 without ffmpeg on PATH,
  are input errors (exit 2) that say why.
Usage: animate_test.py STRIDE_EXE SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

try:
    from PIL import Image, ImageChops
    import matplotlib  # noqa: F401
    import yaml
except ImportError:  # pragma: no cover
    print("python3-pil, python3-matplotlib or python3-yaml missing: skipped")
    sys.exit(77)

STRIDE, SOURCE = sys.argv[1], sys.argv[2]
SOLUTION = os.path.join(SOURCE, "models", "runner2d_running.yaml")


class Animate(unittest.TestCase):
    def test_gif_of_the_full_stride(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run.gif")
            r = subprocess.run([STRIDE, "animate", SOLUTION, "-o", out, "--fps", "20"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            with open(out, "rb") as f:
                self.assertEqual(f.read(6), b"GIF89a")
            T = yaml.safe_load(open(SOLUTION))["stride_duration"]
            im = Image.open(out)
            self.assertAlmostEqual(im.n_frames, T * 20 * 4, delta=2)
            im.seek(0)
            first = im.convert("RGB")
            im.seek(im.n_frames // 2)
            middle = im.convert("RGB")
            self.assertIsNotNone(ImageChops.difference(first, middle).getbbox())  # it moves
            self.assertFalse(os.path.exists(out + ".frames.csv"))  # the frame table is removed

    def test_bad_output_names_are_input_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([STRIDE, "animate", SOLUTION, "-o", os.path.join(tmp, "run.avi")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn(".gif or an .mp4", r.stderr)
            env = dict(os.environ, PATH=tmp)  # no ffmpeg there
            r = subprocess.run([STRIDE, "animate", SOLUTION, "-o", os.path.join(tmp, "run.mp4")],
                               capture_output=True, text=True, env=env)
            self.assertEqual(r.returncode, 2)
            self.assertIn("ffmpeg", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "run.mp4")))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
