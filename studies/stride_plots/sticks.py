"""Stick figures every 10 % of the stride, one row per run and one for the reference."""
import textwrap

import matplotlib
import matplotlib.patches
import numpy as np

from .kinematics import REF_TRUNK_DEG, Skeleton, reference_pose_series, run_pose_series
from .style import REF_LINE, _darker, _lighter, plt


def draw_stick(ax, skel, frames, dx, color):
    """One stick figure shifted by dx (hip-centred frames); right leg solid dark, left lighter."""
    hip = frames[skel.root][0]
    shift = np.array([dx - hip[0], 0.0])
    dark, light = _darker(color), _lighter(color, 0.55)
    for side, c, z, ls in ((skel.sides[1], light, 1, "-"), (skel.sides[0], dark, 3, "-")):
        for line in skel.polylines(frames, side):
            p = np.array(line) + shift
            ax.plot(p[:, 0], p[:, 1], ls, color=c, lw=1.3, solid_capstyle="round", zorder=z)
    trunk, head = skel.trunk_line(frames)
    p = np.array(trunk) + shift
    ax.plot(p[:, 0], p[:, 1], "-", color=dark, lw=1.8, solid_capstyle="round", zorder=2)
    head = head + shift
    ax.add_patch(matplotlib.patches.Circle(head, 0.075, fill=False, ec=dark, lw=1.2, zorder=2))
    ax.plot([hip[0] + shift[0]], [hip[1]], "o", color=dark, ms=2.2, zorder=4)


def figure_sticks(runs, ref, skel_ref, ref_stride_time):
    rows = []
    if ref and skel_ref is not None:
        series = reference_pose_series(ref, skel_ref, ref_stride_time)
        if series:
            rows.append(("reference (reconstructed)", series, skel_ref, REF_LINE, ref.toe_off_pct()))
    for r in runs:
        skel = Skeleton(r.model, r.model_path)
        rows.append((r.name, run_pose_series(r, skel), skel, r.color, r.toe_off_pct()))
    pcts = list(range(0, 101, 10))
    spacing = 0.86
    fig, axes = plt.subplots(len(rows), 1, figsize=(7.2, 1.55 * len(rows) + 0.35), squeeze=False)
    for ax, (name, series, skel, color, to) in zip(axes[:, 0], rows):
        by_pct = {int(round(p)): fr for p, fr in series}
        for i, p in enumerate(pcts):
            if p not in by_pct:
                continue
            draw_stick(ax, skel, by_pct[p], i * spacing, color)
        ax.axhline(0, color="0.35", lw=0.8, zorder=0)
        ax.set_aspect("equal")
        ax.set_xlim(-0.8, (len(pcts) - 1) * spacing + 0.65)
        ax.set_ylim(-0.17, 1.72)
        ax.set_xticks([])
        ax.set_yticks([])
        for s in ax.spines.values():
            s.set_visible(False)
        title = name
        if to is not None:
            title += "  (toe-off %.0f %%)" % to
        ax.set_title(title, loc="left", color=_darker(color), fontsize=8)
        for i, p in enumerate(pcts):
            ax.text(i * spacing, -0.04, "%d %%" % p, ha="center", va="top", fontsize=6.5, color="0.3")
    note = ("Right leg dark, left leg light; every 10 % of the stride, each figure centred on its hip. ")
    if rows and rows[0][0].startswith("reference"):
        note += ("Reference: measured hip, knee, ankle angles; trunk %g deg and MTP 0 assumed; hip height "
                 "from the stance foot on the ground and a ballistic flight." % REF_TRUNK_DEG)
    fig.text(0.01, 0.0, "\n".join(textwrap.wrap(note, 150)), fontsize=6, color="0.35", ha="left", va="bottom")
    fig.tight_layout(rect=(0, 0.035, 1, 1), h_pad=0.2)
    return fig
