#!/usr/bin/python3
"""The figures of study 2 (maximum sprinting speed and the force-velocity relation).

usage:
  /usr/bin/python3 studies/study2/plot_study2.py --out studies/study2/figures \\
      --sprint studies/study2/results/sprint --sweeps studies/study2/results/sweeps \\
      --removal studies/study2/results/removal
  /usr/bin/python3 studies/study2/plot_study2.py --fv-points VMAX A_R C_ECC   # the curve as numbers

Run it with the system interpreter /usr/bin/python3 (Debian's python3-matplotlib
and python3-numpy). Every folder is optional; what is missing is left out.
--sweeps holds the variants of sweeps.yaml (vmax_4 ... vmax_14, aR_0.1 ...,
Cecc_1.25 ...), --removal those of removal.yaml; each variant folder is a
`stride optimize` result (summary.yaml, stride.csv).

Writes OUT/<name>.{png,pdf} (PNG at 300 dpi):
  fv_curves            F/Fo vs v/Lo for each vmax, a_R and C_ecc value (no simulation:
                       the documented curve, model.md 6.4, at a = 1 and L_CE = Lo)
  sweep_speed          speed, stride length and stride frequency vs vmax, a_R and C_ecc
  cc_velocity_<p>      CC velocity [Lo/s] vs % stride, one panel per muscle, one line per value of p
  cc_force_<p>         CC force [Fo] vs % stride, likewise
  mean_forces_<p>      mean force [Fo] per muscle over stance, the first and the second half of swing
  removal_speed        speed, stride length and frequency of the removal variants and the nominal sprint
  sprint_angles_grf, sprint_muscles   the nominal sprint's angles, GRF and excitations
                       (studies/plot_study.py's figures, without a reference)

The force-velocity curve is reimplemented here from model.md 6.4 (concentric
hyperbola, eccentric hyperbola with slope factor S_f and plateau C_ecc,
straight continuation beyond the break point); the ctest
`ForceVelocityFigure.PythonCurveEqualsTheModelsCurve` (test/test_removal.cpp)
compares --fv-points with the C++ model (musclemodel/hill_physics.cpp).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

import numpy as np  # noqa: E402

# studies/plot_study.py (readers, style, the sprint's figures) imports
# matplotlib; it is loaded only to draw, so that --fv-points starts fast.
ps = plt = Line2D = None


def _load_plotting():
    global ps, plt, Line2D
    if ps is None:
        import plot_study
        from matplotlib.lines import Line2D
        ps, plt = plot_study, plot_study.plt

# optimization.stop_reason values that mean the optimizer's own convergence test stopped it
# (optimize/optimizer.cpp: toString); "time budget used", "evaluation budget used" and
# "interrupted" do not.
CONVERGED_REASONS = ("converged", "target reached")
# The stride is the step and its mirror image (docs/simulation.md, 4): the right leg's second
# half is the left leg's step, so the curves of a step that is not exactly periodic jump there.
SEAM_PCT = 50.0
MUSCLES = ["ILP", "GLU", "VAS", "BF", "TA", "SOL", "RF", "HAM", "GAS"]
NOMINAL = {"vmax": 12.0, "a_R": 0.3, "C_ecc": 1.45}   # a_R "from FT": 0.1 + 0.4 FT at FT = 0.5
SLOPE_FACTOR, BREAK = 2.0, 0.95                         # S_f and the break point (models/runner2d.yaml)
PARAMETERS = [  # (sweep prefix, symbol, label, unit)
    ("vmax", "vmax", "vmax", "Lo/s"),
    ("aR", "a_R", "a_R", ""),
    ("Cecc", "C_ecc", "C_ecc", ""),
]
SWEEP_VALUES = {"vmax": [4, 6, 8, 10, 12, 14], "a_R": [0.1, 0.3, 0.5], "C_ecc": [1.25, 1.45, 1.65]}


# --------------------------------------------------------------------------- the curve

def fv_force(v_over_lo, vmax, a_rel, c_ecc, s_f=SLOPE_FACTOR, brk=BREAK):
    """F/Fo at CC velocity v/Lo (lengthening +), a = 1, L_CE = Lo (F_iso = 1), b_R = a_R vmax."""
    b = a_rel * vmax
    w = -v_over_lo
    if v_over_lo <= 0:
        return max(0.0, (1 + a_rel) * b / (b + w) - a_rel)
    k = 1 - c_ecc
    d = s_f * (1 + a_rel)
    c1, c2, c3 = b * k * k / d, -c_ecc, -b * k / d
    f_break = brk * c_ecc
    gap = f_break + c2
    v_break = -(c1 / gap + c3)
    if v_over_lo <= v_break:
        return c1 / (w - c3) - c2
    return f_break + (v_over_lo - v_break) * gap * gap / c1


def fv_grid():
    return np.concatenate([np.linspace(-14, 0, 141), np.linspace(0.01, 2.0, 100)])


def figure_fv_curves():
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.2), sharey=True)
    v = fv_grid()
    for ax, (symbol, values) in zip(axes, SWEEP_VALUES.items()):
        for i, value in enumerate(values):
            p = dict(NOMINAL)
            p[symbol] = value
            f = [fv_force(x, p["vmax"], p["a_R"], p["C_ecc"]) for x in v]
            nominal = value == NOMINAL[symbol]
            ax.plot(v, f, color=ps.RUN_COLORS[i % len(ps.RUN_COLORS)], lw=1.8 if nominal else 1.0,
                    label="%s = %g%s" % (symbol, value, " (nominal)" if nominal else ""))
        ax.axhline(1, color="0.7", lw=0.5)
        ax.axvline(0, color="0.7", lw=0.5)
        ax.set_xlabel("CC velocity v / Lo [1/s] (lengthening +)")
        ax.set_title(symbol, loc="left")
        ax.legend(fontsize=6.5, frameon=False)
    axes[0].set_ylabel("F / Fo  (a = 1, L_CE = Lo)")
    others = "nominal: vmax 12 Lo/s, a_R 0.3 (0.1 + 0.4 FT at FT 0.5), C_ecc 1.45; S_f 2, break 0.95 C_ecc"
    fig.text(0.01, 0.0, others, fontsize=6, color="0.35")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return fig


# --------------------------------------------------------------------------- result folders

class Result:
    """One `stride optimize` folder (summary.yaml, stride.csv)."""

    def __init__(self, name, directory):
        self.name, self.dir = name, directory
        self.summary_path = os.path.join(directory, "summary.yaml")
        self.summary = ps.read_yaml(self.summary_path)
        self.stride = ps.read_csv(os.path.join(directory, "stride.csv"))
        self.pct = self.stride["pct_stride"]

    def value(self, key):
        return ps.number(self.summary, key, self.summary_path)

    def converged(self):
        """True when the optimization stopped by its convergence test (or a target), False
        when a budget or an interruption stopped it (optimization.stop_reason)."""
        reason = ps.get(self.summary, "optimization.stop_reason", self.summary_path, "")
        return str(reason) in CONVERGED_REASONS

    def muscle(self, m, what):  # what: force_fo | velocity_lo_per_s
        column = "%s_r_%s" % (m, what)
        return self.stride[column] if self.stride.has(column) else None

    def phase_means(self, m):
        """Mean force [Fo] over stance, the first and the second half of swing (right leg)."""
        f = self.muscle(m, "force_fo")
        if f is None:
            return None
        to = 100 * self.value("toe_off_fraction")
        mid = 0.5 * (to + 100)
        out = []
        for lo, hi in ((0, to), (to, mid), (mid, 100.0001)):
            sel = (self.pct >= lo) & (self.pct < hi)
            out.append(float(np.mean(f[sel])) if sel.any() else float("nan"))
        return out


def sweep_results(directory):
    """{symbol: [(value, Result), ...]} from the variant folders of sweeps.yaml."""
    out = {}
    if not directory:
        return out
    if not os.path.isdir(directory):
        raise ps.InputError("%s: not a folder (--sweeps)" % directory)
    for prefix, symbol, _, _ in PARAMETERS:
        runs = []
        for entry in sorted(os.listdir(directory)):
            head, sep, tail = entry.partition("_")
            if head != prefix or not sep:
                continue
            try:
                value = float(tail)
            except ValueError:
                continue
            folder = os.path.join(directory, entry)
            if os.path.exists(os.path.join(folder, "summary.yaml")):
                runs.append((value, Result(entry, folder)))
        if runs:
            out[symbol] = sorted(runs, key=lambda r: r[0])
    return out


def figure_sweep_speed(sweeps):
    # One y scale per row, so that a parameter's effect is read against the others'
    # (C_ecc's 0.04 m/s would otherwise fill its panel as vmax's 2.6 m/s fills its).
    # A run whose optimization did not converge (stopped by its budget) is drawn hollow.
    fig, axes = plt.subplots(3, len(sweeps), figsize=(3.2 * len(sweeps), 6.8), squeeze=False, sharey="row")
    color = ps.RUN_COLORS[0]
    any_open = False
    for col, (symbol, runs) in enumerate(sweeps.items()):
        x = [v for v, _ in runs]
        done = [r.converged() for _, r in runs]
        any_open = any_open or not all(done)
        for row, (key, label) in enumerate((("speed_m_per_s", "speed [m/s]"),
                                            ("stride_length_m", "stride length [m]"),
                                            ("stride_frequency_hz", "stride frequency [Hz]"))):
            ax = axes[row][col]
            y = [r.value(key) for _, r in runs]
            ax.plot(x, y, "-", color=color, lw=1.0)
            for xi, yi, ok in zip(x, y, done):
                ax.plot([xi], [yi], "o", ms=5.5, color=color, mfc=color if ok else "white", mew=1.3)
            if symbol in NOMINAL:
                ax.axvline(NOMINAL[symbol] if symbol != "a_R" else 0.3, color="0.8", lw=0.8, ls=":")
            if col == 0:
                ax.set_ylabel(label)
            if row == 2:
                ax.set_xlabel(symbol + (" [Lo/s]" if symbol == "vmax" else ""))
    handles = [Line2D([], [], ls="none", marker="o", color=color, mfc=color, ms=5.5),
               Line2D([], [], ls="none", marker="o", color=color, mfc="white", ms=5.5, mew=1.3),
               Line2D([], [], color="0.8", lw=0.8, ls=":")]
    labels = ["converged", "unconverged (stopped by its budget)", "nominal value"]
    fig.legend(handles, labels, loc="lower center", ncol=3, frameon=False, bbox_to_anchor=(0.5, 0.0))
    if any_open:
        fig.suptitle("Sweeps: every hollow point is an unconverged optimization (summary.yaml "
                     "optimization.stop_reason)", fontsize=8, color="0.25")
    fig.tight_layout(rect=(0, 0.05, 1, 0.97 if any_open else 1))
    return fig


def figure_cc_profiles(symbol, runs, what, ylabel):
    """One panel per muscle, one line per parameter value. Each curve is drawn as its two
    halves, broken at the mirroring seam (50 %), so that a step that is not exactly periodic
    shows no false jump inside a line; each run's toe-off is a dashed line in its colour."""
    fig, axes = plt.subplots(3, 3, figsize=(7.2, 5.8), sharex=True)
    for k, m in enumerate(MUSCLES):
        ax = axes[k // 3][k % 3]
        ax.axvline(SEAM_PCT, color="0.75", lw=0.8, ls=":", zorder=0)
        for i, (value, r) in enumerate(runs):
            y = r.muscle(m, what)
            if y is None:
                continue
            color = ps.RUN_COLORS[i % len(ps.RUN_COLORS)]
            first = r.pct <= SEAM_PCT
            ax.plot(r.pct[first], y[first], color=color, lw=1, label="%s = %g" % (symbol, value))
            ax.plot(r.pct[~first], y[~first], color=color, lw=1)
            to = r.value("toe_off_fraction")
            if np.isfinite(to):
                ax.axvline(100 * to, color=color, lw=0.7, ls="--", alpha=0.8)
        ax.set_title(m, loc="left", fontsize=8)
        ax.set_xlim(0, 100)
        if k // 3 == 2:
            ax.set_xlabel("% stride")
        if k % 3 == 0:
            ax.set_ylabel(ylabel)
    handles, labels = axes[0][0].get_legend_handles_labels()
    handles += [Line2D([], [], color="0.3", lw=0.7, ls="--"), Line2D([], [], color="0.75", lw=0.8, ls=":")]
    labels += ["toe-off (run colour)", "seam: step | mirrored step"]
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 4), frameon=False, fontsize=6.5,
               bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig


def figure_mean_forces(symbol, runs):
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2), sharey=True)
    width = 0.8 / max(1, len(runs))
    x = np.arange(len(MUSCLES))
    for p, (ax, phase) in enumerate(zip(axes, ("stance", "swing, first half", "swing, second half"))):
        for i, (value, r) in enumerate(runs):
            means = [r.phase_means(m) for m in MUSCLES]
            y = [mm[p] if mm else np.nan for mm in means]
            ax.bar(x + (i - (len(runs) - 1) / 2) * width, y, width, color=ps.RUN_COLORS[i % len(ps.RUN_COLORS)],
                   label="%s = %g" % (symbol, value))
        ax.set_xticks(x)
        ax.set_xticklabels(MUSCLES, fontsize=7)
        ax.set_title(phase, loc="left", fontsize=8)
    axes[0].set_ylabel("mean CC force [Fo]")
    axes[0].legend(fontsize=6, frameon=False)
    fig.tight_layout()
    return fig


def figure_removal(nominal, removal):
    runs = ([("nominal", nominal)] if nominal else []) + removal
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2))
    names = [n for n, _ in runs]
    for ax, (key, label) in zip(axes, (("speed_m_per_s", "speed [m/s]"), ("stride_length_m", "stride length [m]"),
                                       ("stride_frequency_hz", "stride frequency [Hz]"))):
        ax.bar(range(len(runs)), [r.value(key) for _, r in runs],
               color=[ps.RUN_COLORS[i % len(ps.RUN_COLORS)] for i in range(len(runs))])
        ax.set_xticks(range(len(runs)))
        ax.set_xticklabels(names, rotation=30, ha="right", fontsize=7)
        ax.set_ylabel(label)
    fig.tight_layout()
    return fig


def removal_results(directory):
    if not directory:
        return []
    if not os.path.isdir(directory):
        raise ps.InputError("%s: not a folder (--removal)" % directory)
    out = []
    for name in ("no_fv", "no_activation_dynamics", "no_fl", "rigid_sec", "torque_driven"):
        folder = os.path.join(directory, name)
        if os.path.exists(os.path.join(folder, "summary.yaml")):
            out.append((name, Result(name, folder)))
    return out


def make_figures(out, sprint=None, sweeps=None, removal=None, formats=("png", "pdf"), model=None):
    os.makedirs(out, exist_ok=True)
    ps._style()
    written = ps._save(figure_fv_curves(), out, "fv_curves", formats)
    swept = sweep_results(sweeps)
    if swept:
        written += ps._save(figure_sweep_speed(swept), out, "sweep_speed", formats)
        for prefix, symbol, _, _ in PARAMETERS:
            if symbol not in swept:
                continue
            runs = swept[symbol]
            written += ps._save(figure_cc_profiles(symbol, runs, "velocity_lo_per_s", "CC velocity [Lo/s]"), out,
                                "cc_velocity_" + prefix, formats)
            written += ps._save(figure_cc_profiles(symbol, runs, "force_fo", "CC force [Fo]"), out,
                                "cc_force_" + prefix, formats)
            written += ps._save(figure_mean_forces(symbol, runs), out, "mean_forces_" + prefix, formats)
    nominal = Result("sprint", sprint) if sprint else None
    removed = removal_results(removal)
    if removed:
        written += ps._save(figure_removal(nominal, removed), out, "removal_speed", formats)
    if sprint:
        run = ps.Run("sprint", sprint, ps.RUN_COLORS[0], model)
        written += ps._save(ps.figure_angles_grf([run], None), out, "sprint_angles_grf", formats)
        written += ps._save(ps.figure_muscles([run]), out, "sprint_muscles", formats)
    return written


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="\n".join(__doc__.split("\n")[2:]))
    p.add_argument("--out", help="output folder")
    p.add_argument("--sprint", help="the nominal sprint's result folder (results/sprint)")
    p.add_argument("--sweeps", help="the folder of sweeps.yaml's variants (results/sweeps)")
    p.add_argument("--removal", help="the folder of removal.yaml's variants (results/removal)")
    p.add_argument("--model", default=os.path.join(HERE, "..", "..", "models", "runner2d.yaml"),
                   help="model file for a sprint folder without best.yaml or model.yaml")
    p.add_argument("--formats", default="png,pdf")
    p.add_argument("--fv-points", nargs=3, type=float, metavar=("VMAX", "A_R", "C_ECC"),
                   help="print 'v/Lo F/Fo' on the figure's velocity grid and exit")
    a = p.parse_args(argv)
    if a.fv_points:
        vmax, a_rel, c_ecc = a.fv_points
        for v in fv_grid():
            print("%.17g %.17g" % (v, fv_force(v, vmax, a_rel, c_ecc)))
        return 0
    if not a.out:
        p.error("--out is required")
    _load_plotting()
    return ps.run_cli("plot_study2", lambda: make_figures(a.out, a.sprint, a.sweeps, a.removal,
                                                           ps.split_formats(a.formats), os.path.normpath(a.model)))


if __name__ == "__main__":
    sys.exit(main())
