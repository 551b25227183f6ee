#!/usr/bin/python3
"""The figure set of a study from stride result folders.

usage:
  /usr/bin/python3 studies/plot_study.py --reference data/reference/running_3.5ms_4subjects_mean_sd.csv \\
      --out studies/study1/figures NAME=RESULT_DIR [NAME=RESULT_DIR ...]

Run it with the system interpreter /usr/bin/python3 (Debian's python3-matplotlib
and python3-numpy); a python3 found earlier on PATH may lack matplotlib.

RESULT_DIR is a folder written by `stride optimize` or `stride simulate`: it
needs summary.yaml, stride.csv and states.sto; the model comes from best.yaml's
`model:` (or DIR/model.yaml, else --model). NAME labels the run in the figures;
the order of the arguments fixes each run's colour in every figure.

Writes OUT/{angles_grf,muscles,bars,sticks}.{png,pdf} (PNG at 300 dpi):
  angles_grf  hip, knee, ankle angles and horizontal, vertical GRF vs % stride:
              reference mean +-2 SD (grey), each run a coloured line, toe-off dashed
  muscles     excitation (thin) and activation (thick) of each muscle group, right leg,
              one column per run; EMG on/off bars with --emg-onoff FILE
  bars        speed, stride length, stride frequency, CoT (reference where it has one),
              RMSE per variable in SD units, metabolic energy per muscle
  sticks      stick figures every 10 % of the stride, one row per run (and the
              reference, reconstructed: see reference_pose_series)
Bad input: a message naming the file (and line or key), exit status 2.
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

# The package's names, as the study scripts use them (ps.read_yaml, ps.Run, ps._save, ...).
from stride_plots.angles_grf import figure_angles_grf  # noqa: E402,F401
from stride_plots.bars import figure_bars  # noqa: E402,F401
from stride_plots.cli import (FIGURES, REF_STRIDE_TIME_S, cli_parser, make_figures,  # noqa: E402,F401
                              parse_runs, run_cli, split_formats)
from stride_plots.errors import InputError  # noqa: E402,F401
from stride_plots.kinematics import (GRAVITY, REF_TRUNK_DEG, Skeleton,  # noqa: E402,F401
                                     reference_pose_series, run_pose_series)
from stride_plots.muscles import figure_muscles  # noqa: E402,F401
from stride_plots.readers import (REF_CONTACT_BW, EmgOnOff, Reference, Run, Summary, Table,  # noqa: E402,F401
                                  get, named_dirs, number, parse_yaml, read_csv, read_sto,
                                  read_yaml, replace_block, write_table)
from stride_plots.sticks import draw_stick, figure_sticks  # noqa: E402,F401
from stride_plots.style import (MUSCLE_NAMES, REF_BAND, REF_LINE, RUN_COLORS, _save,  # noqa: E402,F401
                                _stride_axis, _style, plt)


def main(argv=None):
    here = HERE
    p = cli_parser(__doc__)
    p.add_argument("--reference", help="reference CSV (mean and SD per variable, 101 points)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--model", default=os.path.join(here, "..", "models", "runner2d.yaml"),
                   help="model file for folders without best.yaml or model.yaml (default: models/runner2d.yaml)")
    p.add_argument("--formats", default="png,pdf", help="comma-separated, default png,pdf")
    p.add_argument("--reference-stride-time", type=float, default=None,
                   help="stride time [s] for the reference's flight arc in the stick figures "
                        "(default: the reference header's, else %g)" % REF_STRIDE_TIME_S)
    p.add_argument("--emg-onoff", metavar="FILE",
                   help="EMG on/off timing (CSV: pct_stride and one 0/1 column per muscle group) drawn as "
                        "bars in the muscles figure; the repository ships none (data/README.md)")
    p.add_argument("runs", nargs="+", metavar="NAME=RESULT_DIR")
    a = p.parse_args(argv)

    def write():
        model = os.path.normpath(a.model)
        runs = parse_runs(a.runs, model)
        ref = Reference(a.reference) if a.reference else None
        emg = EmgOnOff(a.emg_onoff) if a.emg_onoff else None
        return make_figures(runs, ref, a.out, split_formats(a.formats), None, a.reference_stride_time, emg)
    return run_cli("plot_study", write)


if __name__ == "__main__":
    sys.exit(main())
