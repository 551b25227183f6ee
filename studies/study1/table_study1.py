#!/usr/bin/python3
"""The results table of study 1 (markdown) from the runs' summary.yaml, with the
issue's bars checked.

usage:
  /usr/bin/python3 studies/study1/table_study1.py [--readme studies/study1/README.md]
      [--reference-speed 3.5] NAME=DIR [NAME=DIR ...]

One column per run (NAME=DIR, DIR holding summary.yaml). Rows: the gait
(speed, stride length and frequency, stance and flight fractions, peak vertical
GRF, knee flexion in swing, CoT), the tracking errors (RMSE of the angles in
reference-SD units and of the GRF in BW), the steadiness checks (periodicity,
horizontal impulse imbalance) and the optimization (evaluations, wall time,
threads). A value outside its bar is marked with a cross (the running bars
apply to runs whose name does not start with 'tracking'; the tracking bars to
the others). With --readme the table replaces the text between
'<!-- study1-table:begin -->' and '<!-- study1-table:end -->' in that file.
Bad input: a message naming the file and key, exit status 2.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import plot_study as ps  # noqa: E402  (its YAML-subset reader, summary lookup, README blocks)

BEGIN, END = "<!-- study1-table:begin -->", "<!-- study1-table:end -->"

# (label, key, factor, decimals, running bar (lo, hi) or None, tracking bar or None)
ROWS = [
    ("speed [m/s]", "speed_m_per_s", 1, 2, (3.0, 4.5), None),
    ("stride length [m]", "stride_length_m", 1, 2, None, None),
    ("stride frequency [Hz]", "stride_frequency_hz", 1, 2, None, None),
    ("stance [% stride]", "stance_fraction", 100, 1, (25, 40), None),
    ("flight [% stride]", "flight_fraction", 100, 1, (5, None), None),
    ("peak vertical GRF [BW]", "peak_vgrf_bw", 1, 2, (2.0, 3.5), None),
    ("knee flexion in swing [deg]", "knee_flexion_swing_max_deg", 1, 0, (70, None), None),
    ("CoT [J/(m kg)]", "cot_j_per_m_kg", 1, 2, (3.0, 6.5), None),
    ("RMSE hip [SD]", "rmse_sd.hip", 1, 2, None, (None, 1.5)),
    ("RMSE knee [SD]", "rmse_sd.knee", 1, 2, None, (None, 1.5)),
    ("RMSE ankle [SD]", "rmse_sd.ankle", 1, 2, None, (None, 1.5)),
    ("RMSE horizontal GRF [BW]", "rmse_abs.grf_x_bw", 1, 3, None, (None, 0.06)),
    ("RMSE vertical GRF [BW]", "rmse_abs.grf_y_bw", 1, 3, None, (None, 0.20)),
    ("horizontal impulse imbalance", "criteria.grf_impulse_imbalance", 1, 2, None, None),
    ("evaluations", "optimization.evaluations", 1, 0, None, None),
    ("wall time [min]", "optimization.wall_time_s", 1 / 60.0, 0, None, None),
    ("threads", "optimization.threads", 1, 0, None, None),
]


def outside(v, bar):
    lo, hi = bar
    return (lo is not None and v < lo) or (hi is not None and v > hi)


def cell(v, factor, decimals, bar):
    if v is None or not math.isfinite(v):
        return "-"
    v *= factor
    text = "%.*f" % (decimals, v)
    if bar is not None and outside(v, bar):
        text += " ✗"
    return text


def table(runs, reference_speed):
    head = "| | reference | " + " | ".join(n for n, _, _ in runs) + " |"
    lines = [head, "|---|---:|" + "---:|" * len(runs)]
    for label, key, factor, dec, running_bar, tracking_bar in ROWS:
        ref = "%.2f" % reference_speed if key == "speed_m_per_s" else ""
        cells = []
        for name, path, s in runs:
            bar = tracking_bar if name.startswith("tracking") else running_bar
            cells.append(cell(ps.number(s, key, path, None), factor, dec, bar))
        lines.append("| %s | %s | %s |" % (label, ref, " | ".join(cells)))
    periodic = []
    for _, _, s in runs:
        p = s.get("periodicity")
        ok = isinstance(p, dict) and p.get("ok") is True
        periodic.append("yes" if ok else "no ✗")
    lines.append("| periodic (3 deg, 20 deg/s) | | %s |" % " | ".join(periodic))
    status = [str(s.get("status", "?")) for _, _, s in runs]
    lines.append("| status | | %s |" % " | ".join(status))
    return "\n".join(lines)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", metavar="NAME=DIR")
    ap.add_argument("--readme")
    ap.add_argument("--reference-speed", type=float, default=3.5)
    a = ap.parse_args(argv)

    def write():
        runs = []
        for name, d in ps.named_dirs(a.runs):
            r = ps.Summary(name, d)
            runs.append((name, r.path, r.summary))
        return ps.write_table(table(runs, a.reference_speed), a.readme, BEGIN, END)

    return ps.run_cli("table_study1", write)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
