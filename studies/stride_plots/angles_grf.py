"""Joint angles and GRF vs % stride: reference band, one line per run, toe-off marked."""
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .readers import REF_CONTACT_BW
from .style import REF_BAND, REF_LINE, _stride_axis, plt


def figure_angles_grf(runs, ref):
    panels = [("hip", "hip_flexion_r_deg", "Hip flexion [deg]"),
              ("knee", "knee_flexion_r_deg", "Knee flexion [deg]"),
              ("ankle", "ankle_dorsiflexion_r_deg", "Ankle dorsiflexion [deg]"),
              ("grf_x", "GRF_x_r_bw", "Horizontal GRF [BW]"),
              ("grf_y", "GRF_y_r_bw", "Vertical GRF [BW]")]
    fig, axes = plt.subplots(2, 3, figsize=(7.2, 4.6))
    axes = axes.ravel()
    ref_to = ref.toe_off_pct() if ref else None
    for ax, (key, col, label) in zip(axes, panels):
        if ref and key in ref.mean:
            m = ref.user(key)
            if ref.sd.get(key) is not None:
                ax.fill_between(ref.pct, m - 2 * ref.sd[key], m + 2 * ref.sd[key], color=REF_BAND, lw=0)
            ax.plot(ref.pct, m, color=REF_LINE, lw=1.1)
            if ref_to is not None:
                ax.axvline(ref_to, color=REF_LINE, ls=":", lw=0.9)
        for r in runs:
            ax.plot(r.pct, r.stride[col], color=r.color, lw=1.4)
            to = r.toe_off_pct()
            if to is not None:
                ax.axvline(to, color=r.color, ls="--", lw=0.9)
        if key.startswith("grf"):
            ax.axhline(0, color="0.5", lw=0.5, zorder=0)
        ax.set_ylabel(label)
        _stride_axis(ax, bottom=key in ("ankle", "grf_x", "grf_y"))
    for ax, letter in zip(axes, "abcde"):
        ax.text(-0.2, 1.04, letter, transform=ax.transAxes, fontweight="bold", fontsize=9)
    leg = axes[5]
    leg.axis("off")
    handles = []
    if ref:
        handles.append(((Patch(color=REF_BAND), Line2D([], [], color=REF_LINE, lw=1.1)),
                        "reference mean $\\pm$2 SD"))
        if ref_to is not None:
            handles.append((Line2D([], [], color=REF_LINE, ls=":", lw=0.9),
                            "reference toe-off (vGRF < %g BW)" % REF_CONTACT_BW))
    for r in runs:
        handles.append((Line2D([], [], color=r.color, lw=1.4), r.name))
    handles.append((Line2D([], [], color="0.3", ls="--", lw=0.9), "toe-off (simulation colour)"))
    leg.legend([h for h, _ in handles], [t for _, t in handles], loc="center", frameon=False)
    fig.tight_layout(w_pad=1.2, h_pad=1.0)
    return fig
