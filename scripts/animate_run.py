#!/usr/bin/env python3
"""Draw the frames `stride animate` computed as a stick-figure animation.

Input: the CSV stride animate writes (time, phase_pct, the shoulder, hip,
knee, ankle, MTP and contact-point positions per side, each foot's GRF [N]
and centre of pressure). Output: a GIF (matplotlib + Pillow) or an MP4
(matplotlib + ffmpeg). Exit 2 on bad input (missing column, unknown format,
missing ffmpeg), 1 when drawing fails.

    animate_run.py FRAMES.csv -o OUT.gif [--fps 30] [--slowdown 4] [--weight N] [--title TEXT]
"""
import argparse
import shutil
import sys

COLOURS = {"r": "#d62728", "l": "#1f77b4"}  # right red, left blue


def fail(message, code=2):
    print("animate_run.py: " + message, file=sys.stderr)
    sys.exit(code)


def read_frames(path):
    try:
        with open(path) as f:
            lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    names = lines[0].split(",")
    rows = [[float(v) for v in l.split(",")] for l in lines[1:]]
    if not rows:
        fail("%s: no frames" % path)
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("frames")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--fps", type=int, default=30)
    ap.add_argument("--slowdown", type=float, default=4.0, help="play the stride this many times slower")
    ap.add_argument("--weight", type=float, default=0.0, help="body weight [N] (GRF arrows: 1 BW = 0.4 m)")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    if not a.output.endswith((".gif", ".mp4")):
        fail("the output must be a .gif or an .mp4: " + a.output)
    if a.output.endswith(".mp4") and shutil.which("ffmpeg") is None:
        fail("an .mp4 needs ffmpeg, which is not installed; write a .gif")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib import animation
    except ImportError:
        fail("needs python3-matplotlib (and python3-pil for GIF)")

    d = read_frames(a.frames)
    sides = [s for s in ("r", "l") if "knee_%s_x" % s in d]
    for key in ("time", "phase_pct", "hip_x", "hip_y", "shoulder_x", "shoulder_y"):
        if key not in d:
            fail("%s: no column '%s'" % (a.frames, key))
    t = d["time"]
    weight = a.weight if a.weight > 0 else max(max(d["grf_%s_y" % s]) for s in sides) / 2.5
    scale = 0.4 / weight

    # Frame k shows the last sample at or before t0 + k / (fps * slowdown).
    dt = 1.0 / (a.fps * a.slowdown)
    picks, k = [], 0
    while t[0] + k * dt <= t[-1] + 1e-12:
        target = t[0] + k * dt
        i = picks[-1] if picks else 0
        while i + 1 < len(t) and t[i + 1] <= target + 1e-12:
            i += 1
        picks.append(i)
        k += 1

    fig, ax = plt.subplots(figsize=(4.8, 3.6), dpi=72)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.02, top=0.9)

    def point(name, i):
        return d[name + "_x"][i], d[name + "_y"][i]

    def draw(frame):
        i = picks[frame]
        ax.clear()
        hx = d["hip_x"][i]
        ax.set_xlim(hx - 1.0, hx + 1.0)
        ax.set_ylim(-0.08, 1.65)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.plot([hx - 1.0, hx + 1.0], [0, 0], color="0.3", lw=1.5)
        for m in range(int(hx - 1.0) * 4, int(hx + 1.0) * 4 + 5):  # ground marks every 0.25 m
            ax.plot([m / 4.0, m / 4.0 - 0.04], [0, -0.04], color="0.5", lw=0.8)
        order = sorted(sides, key=lambda s: 0 if s == "l" else 1)  # the left leg behind
        for s in order:
            c = COLOURS[s]
            chain = [point("hip", i), point("knee_" + s, i), point("ankle_" + s, i)]
            ax.plot(*zip(*chain), color=c, lw=3, solid_capstyle="round")
            foot = [point("ankle_" + s, i)]
            for p in ("heel", "mtp"):
                if "pt_%s_%s_x" % (p, s) in d:
                    foot.append(point("pt_%s_%s" % (p, s), i))
            foot.append(point("ankle_" + s, i))
            ax.plot(*zip(*foot), color=c, lw=2)
            if "pt_toe_%s_x" % s in d:
                ax.plot(*zip(point("mtp_" + s, i), point("pt_toe_" + s, i)), color=c, lw=2)
            fx, fy, cop = d["grf_%s_x" % s][i], d["grf_%s_y" % s][i], d["cop_%s_x" % s][i]
            if fy > 0.02 * weight and cop == cop:
                ax.annotate("", xy=(cop + scale * fx, scale * fy), xytext=(cop, 0),
                            arrowprops=dict(arrowstyle="-|>", color=c, lw=1.8))
        ax.plot(*zip(point("hip", i), point("shoulder", i)), color="k", lw=4, solid_capstyle="round")
        ax.plot(*point("shoulder", i), "o", color="k", ms=9)
        ax.text(hx - 0.95, 1.55, "t = %.3f s   %3.0f %% of the stride" % (t[i] - t[0], d["phase_pct"][i]),
                fontsize=8)
        ax.text(hx + 0.95, 1.55, "right", color=COLOURS["r"], fontsize=8, ha="right")
        ax.text(hx + 0.95, 1.45, "left", color=COLOURS["l"], fontsize=8, ha="right")
        if a.title:
            ax.set_title(a.title, fontsize=9)

    anim = animation.FuncAnimation(fig, draw, frames=len(picks))
    try:
        if a.output.endswith(".gif"):
            anim.save(a.output, writer=animation.PillowWriter(fps=a.fps))
        else:
            anim.save(a.output, writer=animation.FFMpegWriter(fps=a.fps))
    except Exception as e:  # noqa: BLE001 - any writer failure is a run failure
        fail("writing %s failed: %s" % (a.output, e), code=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
