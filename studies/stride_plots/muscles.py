"""Excitations (thin) and activations (thick) of each muscle group vs % stride."""
import math

from matplotlib.lines import Line2D

from .errors import InputError
from .style import MUSCLE_NAMES, _stride_axis, plt


def figure_muscles(runs):
    groups = [n[:-len("_r_excitation")] for n in runs[0].stride.names if n.endswith("_r_excitation")]
    if not groups:
        raise InputError("%s: no '<muscle>_r_excitation' columns" % runs[0].stride.path)
    rows = int(math.ceil(len(groups) / 3.0))
    fig, axes = plt.subplots(rows, 3, figsize=(7.2, 1.75 * rows + 0.5), sharex=True, sharey=True, squeeze=False)
    axes = axes.ravel()
    for ax, g in zip(axes, groups):
        for r in runs:
            ax.plot(r.pct, r.stride[g + "_r_excitation"], color=r.color, lw=0.7, alpha=0.9)
            ax.plot(r.pct, r.stride[g + "_r_activation"], color=r.color, lw=2.0)
            to = r.toe_off_pct()
            if to is not None:
                ax.axvline(to, color=r.color, ls="--", lw=0.7, alpha=0.8)
        ax.set_title("%s (%s)" % (g, MUSCLE_NAMES.get(g, g)), loc="left")
        ax.set_ylim(0, 1.02)
        _stride_axis(ax, bottom=False)
    for ax in axes[len(groups):]:
        ax.axis("off")
    for k, ax in enumerate(axes[:len(groups)]):
        if k % 3 == 0:
            ax.set_ylabel("Excitation, activation [-]")
        if k >= len(groups) - 3:
            ax.set_xlabel("Stride [%]")
    handles = [Line2D([], [], color=r.color, lw=2.0) for r in runs]
    labels = [r.name for r in runs]
    handles += [Line2D([], [], color="0.3", lw=0.7), Line2D([], [], color="0.3", lw=2.0),
                Line2D([], [], color="0.3", ls="--", lw=0.7)]
    labels += ["excitation (thin)", "activation (thick)", "toe-off"]
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.06, 1, 1), h_pad=0.8, w_pad=0.6)
    return fig
