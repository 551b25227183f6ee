#!/usr/bin/env python3
"""Figures of `stride stability`: return_map.png and com_height.png.

usage: python3 plot_stability.py DIR   (DIR holds return_map.csv and com_height.csv)
The stride command writes this script into DIR and runs it; run it again to restyle.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Columns of a stride CSV (comment lines start with '#') and its comments."""
    comments, lines = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                comments.append(line[1:].strip())
            elif line.strip():
                lines.append(line)
    rows = list(csv.reader(lines))
    header, data = rows[0], rows[1:]
    cols = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    return cols, comments


def perturbed_variable(comments):
    for c in comments:
        if c.startswith("perturbed variable:"):
            return c.split(":", 1)[1].strip()
    return "perturbation"


def stops(comments):
    """{size: 'step K'} for the runs that stopped early ('run SIZE stopped in step K: reason')."""
    out = {}
    for c in comments:
        if c.startswith("run ") and " stopped in " in c:
            head, _, rest = c.partition(" stopped in ")
            out[float(head[4:])] = rest.split(":", 1)[0]
    return out


def label(size, variable, stopped=None):
    if size == 0:
        text = "unperturbed"
    else:
        name, _, unit = variable.partition(" [")
        text = "$\\Delta$ %s = %+g %s" % (name, size, unit.rstrip("]"))
    if stopped and size in stopped:
        text += " (fell in %s)" % stopped[size]
    return text


def main(directory):
    rm, comments = read_csv(directory + "/return_map.csv")
    variable = perturbed_variable(comments)
    stopped = stops(comments)
    sizes = sorted(set(rm["perturbation"]))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    plt.rcParams.update({"font.size": 10, "axes.spines.top": False, "axes.spines.right": False})

    fig, ax = plt.subplots(figsize=(5.2, 4.6))
    all_h = []
    for n, size in enumerate(sizes):
        idx = [i for i, s in enumerate(rm["perturbation"]) if s == size]
        hk = [rm["com_height_m"][i] for i in idx]
        hk1 = [rm["next_com_height_m"][i] for i in idx]
        all_h += hk + hk1
        c = "k" if size == 0 else colors[n % len(colors)]
        ax.plot(hk, hk1, "-", color=c, lw=1, alpha=0.6)
        ax.plot(hk, hk1, "o", color=c, ms=5, label=label(size, variable, stopped))
        if hk:
            ax.plot(hk[:1], hk1[:1], "s", color=c, ms=7, mfc="none")
    if all_h:
        lo, hi = min(all_h), max(all_h)
        pad = 0.05 * (hi - lo) if hi > lo else 0.005
        ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k--", lw=0.8, label="fixed points ($h_{k+1} = h_k$)")
        ax.set_xlim(lo - pad, hi + pad)
        ax.set_ylim(lo - pad, hi + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("CoM height at heel-strike $k$, $h_k$ [m]")
    ax.set_ylabel("CoM height at heel-strike $k+1$, $h_{k+1}$ [m]")
    ax.set_title("First-return map of the CoM height (square: first step)", fontsize=10)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(directory + "/return_map.png", dpi=150)
    plt.close(fig)

    ch, _ = read_csv(directory + "/com_height.csv")
    ncols = min(3, len(sizes))
    nrows = (len(sizes) + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.3 * ncols + 0.5, 2.9 * nrows + 0.4), sharex=True, sharey=True,
                             squeeze=False)
    cmap = plt.get_cmap("viridis")
    steps = sorted(set(ch["step"])) if ch["step"] else [0]
    for n in range(len(sizes), nrows * ncols):
        axes[n // ncols][n % ncols].set_visible(False)
    for n, size in enumerate(sizes):
        ax = axes[n // ncols][n % ncols]
        for step in steps:
            idx = [i for i in range(len(ch["step"])) if ch["perturbation"][i] == size and ch["step"][i] == step]
            if not idx:
                continue
            shade = cmap(step / max(1.0, max(steps)))
            ax.plot([ch["time_s"][i] for i in idx], [ch["com_height_m"][i] for i in idx], color=shade, lw=1.2,
                    label="step %d" % (step + 1))
        ax.set_title(label(size, variable, stopped), fontsize=9)
        if n // ncols == nrows - 1 or n + ncols >= len(sizes):
            ax.set_xlabel("time since heel-strike [s]")
            ax.xaxis.set_tick_params(labelbottom=True)
        if n % ncols == 0:
            ax.set_ylabel("CoM height [m]")
    axes[0][0].legend(fontsize=8, frameon=False, loc="best")
    fig.tight_layout()
    fig.savefig(directory + "/com_height.png", dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
