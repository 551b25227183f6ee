#!/usr/bin/python3
"""The results table of study 2 (markdown) from each run's summary.yaml.

usage:
  /usr/bin/python3 studies/study2/table_study2.py [--readme studies/study2/README.md]
      [--block NAME] [--nominal NAME] NAME=DIR [NAME=DIR ...]

One row per run, in the order given: speed, its change against the nominal run
(--nominal, default the first NAME), the initial forward speed (a decision variable,
marked when it sits on a bound), stride length and frequency, stance (ms and
% of the stride), flight, CoT, peak vertical GRF, horizontal impulse imbalance,
the CoM's vertical velocity change over the step (0 for a steady gait; the
segment periodicity does not see it), periodicity, simulation status, and the optimization (evaluations, minutes,
stop reason). A sweep's folder holds its final attempt's results (summary.yaml's
bound_rule says which attempt). With --readme the table replaces the text between
the lines '<!-- study2-table:begin -->' and '<!-- study2-table:end -->' of that
file instead of being printed (--block B: between '<!-- B:begin -->' and
'<!-- B:end -->', for a second table in the same file). Uses studies/plot_study.py's YAML reader (so the
same /usr/bin/python3 with matplotlib). Bad input: a message naming the file and
key, exit status 2.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import plot_study as ps  # noqa: E402  (its YAML reader and README blocks)

BLOCK = "study2-table"


def markers(block):
    return "<!-- %s:begin -->" % block, "<!-- %s:end -->" % block


BEGIN, END = markers(BLOCK)
HEADER = ("| run | speed [m/s] | vs nominal | initial forward speed [m/s] | stride length [m] | "
          "stride frequency [Hz] | stance [ms] (%) | "
          "flight [%] | CoT [J/(m kg)] | peak vGRF [BW] | impulse imbalance | CoM vy change [m/s] | periodic | "
          "status | "
          "optimization |")


def fmt(v, decimals):
    return "-" if v is None or not math.isfinite(v) else "%.*f" % (decimals, v)


def initial_speed(run):
    """The bound rule's final attempt: its optimum of the initial forward speed, marked
    when it sits on a bound (within 0.5 % of the bounds' range)."""
    rule = run.summary.get("bound_rule") or {}
    attempts = rule.get("attempts") or []
    if not attempts:
        return "-"
    final = [a for a in attempts if a.get("folder") == rule.get("final")] or attempts[-1:]
    a = final[0]
    lo, hi, x = (ps.number(a, k, run.path) for k in ("lower", "upper", "optimum"))
    if not all(math.isfinite(v) for v in (lo, hi, x)):
        return "-"
    edge = 0.005 * (hi - lo)
    mark = " (lower bound)" if x - lo <= edge else " (upper bound)" if hi - x <= edge else ""
    return "%s in [%g, %g]%s" % (fmt(x, 2), lo, hi, mark)


def vertical_velocity_change(run):
    """The CoM's vertical velocity at the end of the step minus its start: summary.yaml's
    key, or (for summaries written before it) the first and last rows of outputs.sto."""
    v = run.optional("com_vertical_velocity_change_m_per_s")
    if math.isfinite(v):
        return v
    sto = os.path.join(run.dir, "outputs.sto")
    if not os.path.isfile(sto):
        return float("nan")
    vy = ps.read_sto(sto)["com_vy"]
    return float(vy[-1] - vy[0]) if len(vy) > 1 else float("nan")


def row(run, nominal_speed):
    v = run.value("speed_m_per_s")
    f = run.value("stride_frequency_hz")
    stance = run.value("stance_fraction")
    dvy = vertical_velocity_change(run)  # (reads outputs.sto for older summaries: once)
    change = "%+.1f %%" % (100 * (v - nominal_speed) / nominal_speed) if nominal_speed else "-"
    per = run.summary.get("periodicity") or {}
    periodic = "yes" if per.get("ok") is True else "no"
    opt = run.summary.get("optimization") or {}
    if opt:
        minutes = ps.number(run.summary, "optimization.wall_time_s", run.path) / 60
        optimization = "%s evaluations, %s min, %s" % (opt.get("evaluations", "?"), fmt(minutes, 0),
                                                       opt.get("stop_reason", "?"))
    else:
        optimization = "-"
    cells = [run.name, fmt(v, 3), change, initial_speed(run), fmt(run.value("stride_length_m"), 3), fmt(f, 3),
             "%s (%s)" % (fmt(1000 * stance / f if f else float("nan"), 0), fmt(100 * stance, 1)),
             fmt(100 * run.value("flight_fraction"), 1), fmt(run.value("cot_j_per_m_kg"), 2),
             fmt(run.value("peak_vgrf_bw"), 2), fmt(run.optional("criteria.grf_impulse_imbalance"), 3),
             "%+.2f" % dvy if math.isfinite(dvy) else "-",
             periodic, str(run.summary.get("status", "?")), optimization]
    return "| " + " | ".join(cells) + " |"


def table(runs, nominal):
    v0 = nominal.value("speed_m_per_s")
    lines = [HEADER, "|" + "---|" * HEADER.count(" | ") + "---|"]
    lines += [row(r, v0) for r in runs]
    return "\n".join(lines) + "\n"


def main(argv=None):
    p = ps.cli_parser(__doc__)
    p.add_argument("runs", nargs="+", metavar="NAME=DIR")
    p.add_argument("--nominal", help="the run the speed change is against (default: the first)")
    p.add_argument("--readme", help="replace the table block of this markdown file")
    p.add_argument("--block", default=BLOCK, help="the block's name in --readme (default %(default)s)")
    a = p.parse_args(argv)

    def write():
        runs = [ps.Summary(name, directory) for name, directory in ps.named_dirs(a.runs)]
        names = [r.name for r in runs]
        nominal_name = a.nominal or names[0]
        if nominal_name not in names:
            raise ps.InputError("--nominal '%s': not one of the runs (%s)" % (nominal_name, ", ".join(names)))
        return ps.write_table(table(runs, runs[names.index(nominal_name)]), a.readme, *markers(a.block))

    return ps.run_cli("table_study2", write)


if __name__ == "__main__":
    sys.exit(main())
