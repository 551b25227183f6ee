#!/usr/bin/python3
"""The results tables of study 3 (markdown) from the three runs' summary.yaml.

usage:
  /usr/bin/python3 studies/study3/table_study3.py [--results studies/study3/results]
      [--young DIR] [--older DIR] [--strengthened DIR] [--readme studies/study3/README.md]

Prints two markdown tables: the gait measures (stride length and frequency, knee
flexion at heel-strike, knee range in stance and swing, impact peak, loading rate,
external work, vertical CoM excursion, metabolic power, CoT, peak knee contact force,
speed and the checks: status, periodicity, speed against young) and, per muscle
group, peak CC stress and peak SEC strain. Columns: young, older, strengthened, and
the changes older - young and strengthened - older. With --readme the tables replace
the text between the lines '<!-- study3-table:begin -->' and '<!-- study3-table:end -->'
of that file instead of being printed. A missing strengthened run is shown as '-'.
Uses studies/plot_study.py's YAML reader (so the same /usr/bin/python3 with matplotlib).
Bad input: a message naming the file and key, exit status 2.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
# plot_study: its YAML-subset reader, summary lookup and README blocks (exits with a
# message without matplotlib)
import plot_study as ps  # noqa: E402

RUN_NAMES = ("young", "older", "strengthened")
MUSCLE_ORDER = ("ILP", "GLU", "VAS", "BF", "TA", "SOL", "RF", "HAM", "GAS")  # models/runner2d.yaml
BEGIN, END = "<!-- study3-table:begin -->", "<!-- study3-table:end -->"


# Rows of the gait table: (label, summary key, factor, decimals).
GAIT_ROWS = [
    ("speed [m/s]", "speed_m_per_s", 1, 3),
    ("stride length [m]", "stride_length_m", 1, 3),
    ("stride frequency [Hz]", "stride_frequency_hz", 1, 3),
    ("knee flexion at heel-strike [deg]", "knee_flexion_heelstrike_deg", 1, 1),
    ("knee range, stance [deg]", "knee_rom_stance_deg", 1, 1),
    ("knee range, swing [deg]", "knee_rom_swing_deg", 1, 1),
    ("vertical impact peak [BW]", "impact_peak_bw", 1, 2),
    ("loading rate [BW/s]", "loading_rate_bw_per_s", 1, 1),
    ("external work [J/(m kg)]", "external_work_j_per_m_kg", 1, 3),
    ("vertical CoM excursion [cm]", "com_vertical_excursion_m", 100, 2),
    ("metabolic power [W/kg]", "metabolic_power_w_per_kg", 1, 2),
    ("CoT [J/(m kg)]", "cot_j_per_m_kg", 1, 2),
    ("peak knee contact force [BW]", "peak_knee_contact_bw", 1, 2),
    ("peak vertical GRF [BW]", "peak_vgrf_bw", 1, 2),
    ("stance fraction [%]", "stance_fraction", 100, 1),
    ("flight fraction [%]", "flight_fraction", 100, 1),
]


def fmt(v, decimals):
    if v is None or not math.isfinite(v):
        return "-"
    return "%.*f" % (decimals, v)


def change(a, b, decimals):
    """b - a and the relative change, e.g. '+0.12 (+4 %)'."""
    if a is None or b is None or not (math.isfinite(a) and math.isfinite(b)):
        return "-"
    d = b - a
    text = "%+.*f" % (decimals, d)
    if a != 0:
        text += " (%+.0f %%)" % (100 * d / abs(a))
    return text


def gait_table(runs):
    young, older, strong = (runs.get(n) for n in RUN_NAMES)
    lines = ["| measure | young | older | strengthened | older - young | strengthened - older |",
             "|---|---:|---:|---:|---:|---:|"]

    def val(run, key, factor):
        return run.value(key, factor) if run else None

    for label, key, factor, dec in GAIT_ROWS:
        y, o, s = (val(r, key, factor) for r in (young, older, strong))
        cells = [fmt(y, dec), fmt(o, dec), fmt(s, dec), change(y, o, dec), change(o, s, dec)]
        if key == "impact_peak_bw":  # no distinct impact peak: the value is the first local maximum
            for i, r in enumerate((young, older, strong)):
                if r and r.summary.get("impact_peak_distinct") is False:
                    cells[i] += " (not distinct)"
        lines.append("| %s | %s |" % (label, " | ".join(cells)))
    # Checks: status, periodicity (study 1's bars), speed against the young run.
    status = [r.summary.get("status", "?") if r else "-" for r in (young, older, strong)]
    lines.append("| status | %s | | |" % " | ".join(str(s) for s in status))
    per = []
    for r in (young, older, strong):
        if not r:
            per.append("-")
            continue
        p = r.summary.get("periodicity", {}) or {}
        per.append("%s (%s / %s)" % ("yes" if p.get("ok") else "no", fmt(_num(p.get("eps_theta")), 2),
                                     fmt(_num(p.get("eps_omega")), 2)))
    lines.append("| periodic (eps_theta / eps_omega) | %s | | |" % " | ".join(per))
    v0 = young.value("speed_m_per_s")
    rel = ["0 %"] + ["%+.2f %%" % (100 * (r.value("speed_m_per_s") - v0) / v0) if r else "-"
                     for r in (older, strong)]
    lines.append("| speed against young | %s | | |" % " | ".join(rel))
    opt = []
    for r in (young, older, strong):
        o = (r.summary.get("optimization") if r else None) or {}
        if o:
            opt.append("%s evaluations, %.0f min" % (o.get("evaluations", "?"), _num(o.get("wall_time_s")) / 60))
        else:
            opt.append("-")
    lines.append("| optimization | %s | | |" % " | ".join(opt))
    return "\n".join(lines)


def _num(v):
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else float("nan")


def muscle_table(runs, restored):
    young, older, strong = (runs.get(n) for n in RUN_NAMES)
    listed = list((older.summary.get("muscles") or {}).keys())
    muscles = [m for m in MUSCLE_ORDER if m in listed] + [m for m in listed if m not in MUSCLE_ORDER]
    if not muscles:
        raise ps.InputError("%s: key 'muscles': no per-muscle measures" % older.path)
    lines = ["| muscle | stress young | stress older | stress strengthened | strain young [%] | "
             "strain older [%] | strain strengthened [%] |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for m in muscles:
        cells = []
        for key, factor, dec in (("peak_stress_n_per_cm2", 1, 1), ("peak_sec_strain", 100, 2)):
            for r in (young, older, strong):
                cells.append(fmt(r.value("muscles.%s.%s" % (m, key), factor), dec) if r else "-")
        name = "**%s** (restored)" % m if m in restored else m
        lines.append("| %s | %s |" % (name, " | ".join(cells)))
    return "\n".join(lines)


def tables(runs, restored):
    return ("Gait measures (summary.yaml of each run):\n\n" + gait_table(runs) +
            "\n\nPeak CC stress (max F_CE / PCSA, N/cm^2) and peak SEC strain ((L_SE - Ls) / Ls) per muscle "
            "group, over the stride and both legs:\n\n" + muscle_table(runs, restored) + "\n")


def main(argv=None):
    p = ps.cli_parser(__doc__)
    p.add_argument("--results", default=os.path.join(HERE, "results"))
    for name in RUN_NAMES:
        p.add_argument("--" + name, help="the %s run's folder (default RESULTS/%s)" % (name, name))
    p.add_argument("--restored", default="HAM,SOL,GAS")
    p.add_argument("--readme", help="replace the table block of this markdown file")
    a = p.parse_args(argv)

    def write():
        dirs = {name: getattr(a, name) or os.path.join(a.results, name) for name in RUN_NAMES}
        for name in ("young", "older"):  # both required: say so before reading any folder
            if not os.path.isdir(dirs[name]):
                raise ps.InputError("%s: no result folder for the %s run" % (dirs[name], name))
        runs = {name: ps.Summary(name, d) for name, d in dirs.items() if os.path.isdir(d)}
        return ps.write_table(tables(runs, tuple(m.strip() for m in a.restored.split(","))), a.readme, BEGIN, END)

    return ps.run_cli("table_study3", write)


if __name__ == "__main__":
    sys.exit(main())
