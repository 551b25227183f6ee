#!/usr/bin/env python3
"""Simulate the default gait (the shipped tracking solution the quickstart
starts from) and plot its joint angles and ground reaction forces over the
stride, against the reference data.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/simulate_default_gait.py [OUT.png]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import stride  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOLUTION = ROOT / "studies/study1/results/tracking_lowact/best.yaml"
REFERENCE = ROOT / "data/reference/running_3.5ms_4subjects_mean_sd.csv"


def main(out):
    sim = stride.simulate(SOLUTION, reference=REFERENCE)
    s = sim.summary
    print(f"status {sim.status}: {s['speed_m_per_s']:.2f} m/s, stride {s['stride_length_m']:.2f} m, "
          f"CoT {s['cot_j_per_m_kg']:.2f} J/(m kg), peak vGRF {s['peak_vgrf_bw']:.2f} BW")
    t = sim.stride
    ref = stride.read_table(REFERENCE)
    # (simulated column, reference column prefix, title)
    panels = [("hip_flexion_r_deg", "hip_flexion_r_deg", "hip flexion [deg]"),
              ("knee_flexion_r_deg", "knee_angle_r_deg", "knee flexion [deg]"),
              ("ankle_dorsiflexion_r_deg", "ankle_angle_r_deg", "ankle dorsiflexion [deg]"),
              ("GRF_x_r_bw", "GRF_x_r_bw", "GRF x [BW]"), ("GRF_y_r_bw", "GRF_y_r_bw", "GRF y [BW]")]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3), constrained_layout=True)
    for ax, (col, r, label) in zip(axes, panels):
        mean, sd = ref[r + "_mean"], ref[r + "_sd_between"]
        ax.fill_between(ref["pct_stride"], mean - sd, mean + sd, color="0.85", label="reference +-1 SD")
        ax.plot(t["pct_stride"], t[col], label="simulated")
        ax.set_xlabel("% stride")
        ax.set_title(label)
    axes[0].legend(fontsize=7)
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "default_gait.png")
