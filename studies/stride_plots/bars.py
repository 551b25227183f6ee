"""Bar charts: speed, stride length and frequency, CoT, RMSE in SD units, energy per muscle."""
import math
import os
import sys

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .readers import get
from .style import REF_BAND, REF_LINE, plt


def figure_bars(runs, ref):
    fig = plt.figure(figsize=(7.2, 6.6))
    gs = fig.add_gridspec(3, 4, height_ratios=[1, 1.1, 1.1])
    scalars = [("speed", "speed_m_per_s", "Speed [m/s]"),
               ("stride_length", "stride_length_m", "Stride length [m]"),
               ("stride_frequency", "stride_frequency_hz", "Stride frequency [Hz]"),
               ("cot", "cot_j_per_m_kg", "CoT [J/(kg m)]")]
    x = np.arange(len(runs))
    ref_scalars = ref.scalars if ref else {}
    panels = []
    for k, (key, skey, label) in enumerate(scalars):
        ax = fig.add_subplot(gs[0, k])
        panels.append((ax, -0.3))
        vals = [r.value(skey) for r in runs]
        ax.bar(x, [v if math.isfinite(v) else 0 for v in vals], color=[r.color for r in runs], width=0.72)
        for xi, v in zip(x, vals):
            if math.isfinite(v):
                ax.text(xi, 0.5 * v, "%.3g" % v, ha="center", va="center", fontsize=6.5, color="white",
                        rotation=90 if len(runs) > 3 else 0)
            else:
                ax.text(xi, 0, "n/a", ha="center", va="bottom", fontsize=6.5)
        ax.set_xticks([])
        ax.spines["bottom"].set_visible(True)
        ax.set_title(label, loc="left")
        top = max([v for v in vals if math.isfinite(v)] + [0])
        if key in ref_scalars:
            v, sd = ref_scalars[key]
            if sd:
                ax.axhspan(v - sd, v + sd, color=REF_BAND, lw=0, zorder=0)
            ax.axhline(v, color=REF_LINE, ls="--", lw=1.0, zorder=3)
            ax.text(0.5, 0.98, "reference %.3g" % v + (" $\\pm$ %.2g" % sd if sd else ""),
                    transform=ax.transAxes, ha="center", va="top", fontsize=6.5, color=REF_LINE)
            top = max(top, v + (sd or 0))
        else:
            ax.text(0.5, 0.98, "no reference", transform=ax.transAxes, ha="center", va="top",
                    fontsize=6.5, style="italic", color="0.4")
        ax.set_ylim(0, top * 1.22 if top > 0 else 1)
        ax.set_xlim(-0.6, len(runs) - 0.4)

    width = 0.8 / max(len(runs), 1)

    def grouped(ax, cats, value):
        xc = np.arange(len(cats))
        for i, r in enumerate(runs):
            vals = [value(r, c) for c in cats]
            ax.bar(xc - 0.4 + width * (i + 0.5), [v if math.isfinite(v) else 0 for v in vals], width * 0.92,
                   color=r.color, label=r.name)
        ax.set_xticks(xc)
        ax.set_xlim(-0.6, len(cats) - 0.4)
        return xc

    ax = fig.add_subplot(gs[1, :])
    panels.append((ax, -0.07))
    rmse_keys = [("hip", "hip"), ("knee", "knee"), ("ankle", "ankle"), ("grf_x", "GRF x"),
                 ("grf_y", "GRF y"), ("mean", "mean of 5")]
    grouped(ax, rmse_keys, lambda r, c: r.value("rmse_sd." + c[0]))
    ax.set_xticklabels([c[1] for c in rmse_keys])
    ax.axhline(1.0, color=REF_LINE, ls=":", lw=0.9)
    ax.text(1.0, 1.0, " 1 SD", transform=ax.get_yaxis_transform(), va="center", fontsize=6.5)
    ax.set_ylabel("RMSE [reference SD]")
    used = sorted({os.path.basename(str(get(r.summary, "reference", r.summary_path, ""))) for r in runs} - {""})
    ax.set_title("RMSE to the reference mean, in reference SD", loc="left")
    ax.set_title("summary.yaml, against %s" % (", ".join(used) or "no reference"), loc="right",
                 fontsize=6.5, color="0.4")
    if ref and used and used != [os.path.basename(ref.path)]:
        print("plot_study: note: the RMSE panel is from summary.yaml (%s), not from %s"
              % (", ".join(used), ref.path), file=sys.stderr)
    if not any(math.isfinite(r.value("rmse_sd.mean")) for r in runs):
        ax.text(0.5, 0.5, "no rmse_sd in summary.yaml (simulated without --reference)",
                transform=ax.transAxes, ha="center", color="0.4")

    ax = fig.add_subplot(gs[2, :])
    panels.append((ax, -0.07))
    muscles = list(get(runs[0].summary, "muscles", runs[0].summary_path, {}) or {})
    order = [n[:-len("_r_excitation")] for n in runs[0].stride.names if n.endswith("_r_excitation")]
    muscles = [m for m in order if m in muscles] + [m for m in muscles if m not in order]
    grouped(ax, muscles, lambda r, m: r.value("muscles.%s.energy_j" % m))
    ax.set_xticklabels(muscles)
    ax.set_ylabel("Metabolic energy [J]")
    ax.set_title("Metabolic energy per muscle (one muscle, one stride)", loc="left")
    for (a, dx), letter in zip(panels, "abcdefg"):
        a.text(dx, 1.045, letter, transform=a.transAxes, fontweight="bold", fontsize=9, va="bottom")
    handles = [Patch(color=r.color) for r in runs]
    labels = [r.name for r in runs]
    if ref_scalars:
        handles.append(Line2D([], [], color=REF_LINE, ls="--", lw=1.0))
        labels.append("reference")
    fig.legend(handles, labels, loc="upper center", ncol=len(labels),
               frameon=False, bbox_to_anchor=(0.5, 1.0))
    fig.tight_layout(rect=(0, 0, 1, 0.96), h_pad=1.2, w_pad=1.6)
    return fig
