"""The command line shared by the study scripts, and the study figure set."""
import argparse
import os
import sys

from .angles_grf import figure_angles_grf
from .bars import figure_bars
from .errors import InputError
from .kinematics import Skeleton
from .muscles import figure_muscles
from .readers import Run, read_yaml
from .sticks import figure_sticks
from .style import RUN_COLORS, _save, _style

FIGURES = ("angles_grf", "muscles", "bars", "sticks")
REF_STRIDE_TIME_S = 0.72  # only shapes the reference's flight arc when its file gives no stride time


def cli_parser(doc):
    """An argument parser whose description is doc's first line and whose epilog is the rest after it."""
    lines = doc.split("\n")
    return argparse.ArgumentParser(description=lines[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                   epilog="\n".join(lines[2:]))


def split_formats(text):
    """--formats 'png, pdf' as ['png', 'pdf']."""
    return [f.strip() for f in text.split(",") if f.strip()]


def run_cli(program, write):
    """Exit status of write(), which returns the paths it wrote: 0 after a 'wrote PATH' line per
    path; 2 after 'PROGRAM: error: ...' on stderr when it raises InputError."""
    try:
        written = write()
    except InputError as e:
        print("%s: error: %s" % (program, e), file=sys.stderr)
        return 2
    for w in written:
        print("wrote", w)
    return 0


def parse_runs(args, default_model):
    runs = []
    for k, spec in enumerate(args):
        name, sep, directory = spec.partition("=")
        if not sep or not name or not directory:
            raise InputError("argument '%s': expected NAME=RESULT_DIR" % spec)
        if any(r.name == name for r in runs):
            raise InputError("argument '%s': the name '%s' is used twice" % (spec, name))
        runs.append(Run(name, directory, RUN_COLORS[k % len(RUN_COLORS)], default_model))
    return runs


def make_figures(runs, ref, out, formats=("png", "pdf"), default_model=None, ref_stride_time=None, emg=None):
    """Writes the four figures; returns the paths written. emg: EMG on/off timing (readers.EmgOnOff)."""
    os.makedirs(out, exist_ok=True)
    _style()
    if ref_stride_time is None:
        st = ref.scalars.get("stride_time") if ref else None
        ref_stride_time = st[0] if st else REF_STRIDE_TIME_S
    model_path = default_model or runs[0].model_path
    skel_ref = Skeleton(read_yaml(model_path), model_path) if ref else None
    written = []
    written += _save(figure_angles_grf(runs, ref), out, "angles_grf", formats)
    written += _save(figure_muscles(runs, emg), out, "muscles", formats)
    written += _save(figure_bars(runs, ref), out, "bars", formats)
    written += _save(figure_sticks(runs, ref, skel_ref, ref_stride_time), out, "sticks", formats)
    return written
