"""Matplotlib (Agg), the colours and the shared look of every figure, and saving."""
import os
import sys

try:
    import matplotlib
except ImportError as e:
    sys.exit("stride_plots: %s (%s): run it with /usr/bin/python3 and Debian's python3-matplotlib"
             % (e, sys.executable))

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUN_COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"]


REF_BAND = "0.82"


REF_LINE = "0.15"


MUSCLE_NAMES = {"ILP": "iliopsoas", "GLU": "glutei", "VAS": "vasti", "BF": "biceps femoris s.h.",
                "TA": "tibialis anterior", "SOL": "soleus", "RF": "rectus femoris",
                "HAM": "hamstrings", "GAS": "gastrocnemius"}


def _lighter(color, f=0.5):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (r + (1 - r) * f, g + (1 - g) * f, b + (1 - b) * f)


def _darker(color, f=0.3):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (r * (1 - f), g * (1 - f), b * (1 - f))


def _style():
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 8.5, "axes.labelsize": 8,
                         "legend.fontsize": 7.5, "xtick.labelsize": 7.5, "ytick.labelsize": 7.5,
                         "axes.spines.top": False, "axes.spines.right": False,
                         "axes.linewidth": 0.7, "lines.linewidth": 1.3, "pdf.fonttype": 42,
                         "savefig.dpi": 300, "font.family": "DejaVu Sans"})


def _compact_png(path):
    """The PNG as a 256-colour palette image (Pillow, which matplotlib depends on), 300 dpi
    kept: line art loses nothing visible and the file shrinks about three times."""
    from PIL import Image
    with Image.open(path) as im:
        dpi = im.info.get("dpi", (300, 300))
        q = im.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    q.save(path, optimize=True, dpi=dpi)


def _save(fig, out, name, formats):
    written = []
    for fmt in formats:
        path = os.path.join(out, "%s.%s" % (name, fmt))
        # No creation date in the PDF: re-running on the same results gives the same bytes.
        fig.savefig(path, dpi=300, metadata={"CreationDate": None} if fmt == "pdf" else None)
        if fmt == "png":
            _compact_png(path)
        written.append(path)
    plt.close(fig)
    return written


def _stride_axis(ax, bottom=True):
    ax.set_xlim(0, 100)
    ax.set_xticks(range(0, 101, 20))
    if bottom:
        ax.set_xlabel("Stride [%] (0 = right heel strike)")
