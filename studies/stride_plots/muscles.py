"""Excitations (thin) and activations (thick) of each muscle group vs % stride.

One run: a 3-column grid of the muscle groups. Several runs: one row per muscle group and
one column per run, so that no panel holds more than one run's two lines. With EMG on/off
timing (readers.read_emg_onoff) each panel of a group the timing names gets a grey bar at
its top where the muscle is on.
"""
import math

from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .errors import InputError
from .style import MUSCLE_NAMES, _stride_axis, plt

EMG_COLOR = "0.6"


def _on_intervals(pct, on):
    """[(start, width), ...] in % stride of the runs of True in on (sampled at pct)."""
    out, start = [], None
    for k, v in enumerate(on):
        if v and start is None:
            start = pct[k]
        if start is not None and (not v or k == len(on) - 1):
            end = pct[k] if v else pct[k - 1]
            out.append((start, max(end - start, pct[1] - pct[0] if len(pct) > 1 else 1.0)))
            start = None
    return out


def _panel(ax, r, g, emg):
    if emg and g in emg.on:
        ax.broken_barh(_on_intervals(emg.pct, emg.on[g]), (1.045, 0.06), color=EMG_COLOR, lw=0, clip_on=False)
    ax.plot(r.pct, r.stride[g + "_r_excitation"], color=r.color, lw=0.7, alpha=0.9)
    ax.plot(r.pct, r.stride[g + "_r_activation"], color=r.color, lw=2.0)
    to = r.toe_off_pct()
    if to is not None:
        ax.axvline(to, color=r.color, ls="--", lw=0.7, alpha=0.8)
    ax.set_ylim(0, 1.02)
    _stride_axis(ax, bottom=False)


def figure_muscles(runs, emg=None):
    groups = [n[:-len("_r_excitation")] for n in runs[0].stride.names if n.endswith("_r_excitation")]
    if not groups:
        raise InputError("%s: no '<muscle>_r_excitation' columns" % runs[0].stride.path)
    if len(runs) == 1:
        rows, cols = int(math.ceil(len(groups) / 3.0)), 3
        fig, axes = plt.subplots(rows, cols, figsize=(7.2, 1.75 * rows + 0.5), sharex=True, sharey=True,
                                 squeeze=False)
        cells = [(ax, runs[0], g) for ax, g in zip(axes.ravel(), groups)]
        for ax, _, g in cells:
            ax.set_title("%s (%s)" % (g, MUSCLE_NAMES.get(g, g)), loc="left")
        for ax in axes.ravel()[len(groups):]:
            ax.axis("off")
        left = [ax for k, (ax, _, _) in enumerate(cells) if k % cols == 0]
        bottom = [ax for k, (ax, _, _) in enumerate(cells) if k >= len(groups) - cols]
    else:
        rows, cols = len(groups), len(runs)
        fig, axes = plt.subplots(rows, cols, figsize=(max(7.2, 1.55 * cols + 0.8), 0.95 * rows + 0.9),
                                 sharex=True, sharey=True, squeeze=False)
        cells = [(axes[i][j], r, g) for i, g in enumerate(groups) for j, r in enumerate(runs)]
        for j, r in enumerate(runs):
            axes[0][j].set_title(r.name, color=r.color, fontweight="bold", pad=9 if emg else 4)
        for i, g in enumerate(groups):
            axes[i][0].set_ylabel(g, rotation=0, ha="right", va="center", fontweight="bold")
        left, bottom = [], list(axes[-1])
    for ax, r, g in cells:
        _panel(ax, r, g, emg)
    for ax in left:
        ax.set_ylabel("Excitation, activation [-]")
    for ax in bottom:
        ax.set_xlabel("Stride [%]")
    handles, labels = [], []
    if len(runs) == 1:
        handles.append(Line2D([], [], color=runs[0].color, lw=2.0))
        labels.append(runs[0].name)
    handles += [Line2D([], [], color="0.3", lw=0.7), Line2D([], [], color="0.3", lw=2.0),
                Line2D([], [], color="0.3", ls="--", lw=0.7)]
    labels += ["excitation (thin)", "activation (thick)", "toe-off"]
    if emg:
        handles.append(Patch(color=EMG_COLOR))
        labels.append("EMG on (%s)" % emg.name)
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    if len(runs) > 1:
        fig.text(0.01, 0.995, "Excitation (thin) and activation (thick) [-], right leg; one column per run",
                 ha="left", va="top", fontsize=7.5, color="0.3")
    fig.tight_layout(rect=(0, 0.5 / fig.get_figheight(), 1, 1 - (0.15 / fig.get_figheight() if len(runs) > 1 else 0)),
                     h_pad=0.5 if len(runs) > 1 else 0.8, w_pad=0.6)
    return fig
