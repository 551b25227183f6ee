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
  muscles     excitation (thin) and activation (thick) of each muscle group, right leg
  bars        speed, stride length, stride frequency, CoT (reference where it has one),
              RMSE per variable in SD units, metabolic energy per muscle
  sticks      stick figures every 10 % of the stride, one row per run (and the
              reference, reconstructed: see reference_pose_series)
Bad input: a message naming the file (and line or key), exit status 2.
"""
import argparse
import math
import os
import re
import sys
import textwrap

try:
    import numpy as np
    import matplotlib
except ImportError as e:
    sys.exit("plot_study: %s (%s): run it with /usr/bin/python3 and Debian's python3-matplotlib"
             % (e, sys.executable))

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

# Okabe-Ito colours (colour-blind safe); run k gets RUN_COLORS[k]; the reference is grey/black.
RUN_COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442"]
REF_BAND = "0.82"
REF_LINE = "0.15"
FIGURES = ("angles_grf", "muscles", "bars", "sticks")
MUSCLE_NAMES = {"ILP": "iliopsoas", "GLU": "glutei", "VAS": "vasti", "BF": "biceps femoris s.h.",
                "TA": "tibialis anterior", "SOL": "soleus", "RF": "rectus femoris",
                "HAM": "hamstrings", "GAS": "gastrocnemius"}
# Threshold on the reference's mean vertical GRF for its toe-off and stance (the
# data README's heel-strike rule uses 0.05 BW).
REF_CONTACT_BW = 0.05
# Reference stick figures: the reference has no trunk angle; the study's initial guess uses -5 deg.
REF_TRUNK_DEG = -5.0
REF_STRIDE_TIME_S = 0.72  # only shapes the reference's flight arc when its file gives no stride time
GRAVITY = 9.81


class InputError(Exception):
    """Bad input; the message names the file and, where known, the line or key."""


# --------------------------------------------------------------------------- YAML subset
# stride writes plain YAML: block mappings and sequences, flow [..] and {..}, quoted
# strings, numbers, true/false, .nan/.inf. This reader covers that subset (no PyYAML:
# only python3-matplotlib is a dependency).

def _strip_comment(line):
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i].rstrip()
    return line.rstrip()


def _scalar(text):
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "\"'":
        return t[1:-1]
    low = t.lower()
    if low in ("", "~", "null"):
        return None
    if low == "true":
        return True
    if low == "false":
        return False
    if low in (".nan", "nan"):
        return float("nan")
    if low in (".inf", "+.inf", "inf"):
        return float("inf")
    if low in ("-.inf", "-inf"):
        return float("-inf")
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def _flow(text, pos, where):
    """Value of the flow expression at text[pos:] and the position after it."""
    while pos < len(text) and text[pos] == " ":
        pos += 1
    if pos >= len(text):
        raise InputError("%s: flow value ends early" % where)
    if text[pos] in "[{":
        closing = "]" if text[pos] == "[" else "}"
        items = [] if closing == "]" else {}
        pos += 1
        while True:
            while pos < len(text) and text[pos] in " ,":
                pos += 1
            if pos >= len(text):
                raise InputError("%s: missing '%s'" % (where, closing))
            if text[pos] == closing:
                return items, pos + 1
            if closing == "]":
                value, pos = _flow(text, pos, where)
                items.append(value)
            else:
                colon = text.find(":", pos)
                if colon < 0:
                    raise InputError("%s: flow mapping entry without ':'" % where)
                key = _scalar(text[pos:colon])
                value, pos = _flow(text, colon + 1, where)
                items[key] = value
    end, quote = pos, None
    while end < len(text):
        ch = text[end]
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch in ",]}":
            break
        end += 1
    return _scalar(text[pos:end]), end


def _balance(text):
    depth, quote = 0, None
    for ch in text:
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
    return depth


_KEY = re.compile(r"^([A-Za-z0-9_.\-/ ]+?):(?:\s+(.*)|)$")


def parse_yaml(text, path="<yaml>"):
    """The YAML subset stride writes, as dicts, lists and scalars."""
    lines = []
    raw = text.splitlines()
    i = 0
    while i < len(raw):
        lineno, content = i + 1, _strip_comment(raw[i])
        i += 1
        if not content.strip() or content.strip() == "---":
            continue
        while _balance(content) > 0 and i < len(raw):  # a flow value over several lines
            content += " " + _strip_comment(raw[i]).strip()
            i += 1
        indent = len(content) - len(content.lstrip(" "))
        lines.append([lineno, indent, content.strip()])
    if not lines:
        return {}
    value, end = _block(lines, 0, lines[0][1], path)
    if end != len(lines):
        raise InputError("%s:%d: unexpected indentation" % (path, lines[end][0]))
    return value


def _is_item(content):
    return content == "-" or content.startswith("- ")


def _value(lines, i, indent, rest, path, lineno):
    """The value after 'key:' or '- ' (rest), and the next line index."""
    if rest:
        if rest[0] in "[{":
            return _flow(rest, 0, "%s:%d" % (path, lineno))[0], i + 1
        return _scalar(rest), i + 1
    if i + 1 < len(lines) and (lines[i + 1][1] > indent or
                               (lines[i + 1][1] == indent and _is_item(lines[i + 1][2]))):
        return _block(lines, i + 1, lines[i + 1][1], path)
    return None, i + 1


def _block(lines, i, indent, path):
    if _is_item(lines[i][2]):
        out = []
        while i < len(lines) and lines[i][1] == indent and _is_item(lines[i][2]):
            lineno, _, content = lines[i]
            rest = content[1:].strip()
            if rest and rest[0] not in "[{\"'" and _KEY.match(rest):
                lines[i] = [lineno, indent + 2, rest]  # '- key: v' starts a mapping
                value, i = _block(lines, i, indent + 2, path)
            else:
                value, i = _value(lines, i, indent, rest, path, lineno)
            out.append(value)
        return out, i
    out = {}
    while i < len(lines) and lines[i][1] == indent and not _is_item(lines[i][2]):
        lineno, _, content = lines[i]
        m = _KEY.match(content)
        if not m:
            raise InputError("%s:%d: expected 'key: value', got '%s'" % (path, lineno, content))
        key = m.group(1).strip()
        out[key], i = _value(lines, i, indent, (m.group(2) or "").strip(), path, lineno)
        if i < len(lines) and lines[i][1] > indent:
            raise InputError("%s:%d: unexpected indentation" % (path, lines[i][0]))
    return out, i


def read_yaml(path):
    try:
        with open(path) as f:
            return parse_yaml(f.read(), path)
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))


def get(tree, keys, path, default=KeyError):
    """tree[k1][k2]...; a missing key is an InputError naming file and key unless a default is given."""
    node = tree
    for k in keys.split("."):
        if not isinstance(node, dict) or k not in node:
            if default is KeyError:
                raise InputError("%s: missing key '%s'" % (path, keys))
            return default
        node = node[k]
    return node


def number(tree, keys, path, default=float("nan")):
    """A numeric entry as a float; default when missing or not a number, or with
    default=KeyError an InputError naming file and key."""
    v = get(tree, keys, path, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        if default is KeyError:
            raise InputError("%s: key '%s' is not a number" % (path, keys))
        return default
    return float(v)


def replace_block(path, begin, end, text):
    """Rewrites the markdown file at path with text between its marker lines begin and end
    (e.g. '<!-- study1-table:begin -->'), the markers and the rest of the file kept."""
    try:
        with open(path) as f:
            content = f.read()
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    head, found, rest = content.partition(begin)
    if not found or end not in rest:
        raise InputError("%s: no '%s' ... '%s' block to replace" % (path, begin, end))
    tail = rest.split(end, 1)[1]
    body = text if text.endswith("\n") else text + "\n"
    try:
        with open(path, "w") as f:
            f.write(head + begin + "\n" + body + end + tail)
    except OSError as e:
        raise InputError("%s: cannot write (%s)" % (path, e.strerror))


def write_table(text, readme, begin, end):
    """A table script's output: text into readme's begin ... end block (returns [readme]),
    or on stdout without a readme (returns [])."""
    if readme:
        replace_block(readme, begin, end, text)
        return [readme]
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    return []


class Summary:
    """One run's summary.yaml, named as a table row (NAME=DIR)."""

    def __init__(self, name, directory):
        self.name, self.dir = name, directory
        self.path = os.path.join(directory, "summary.yaml")
        if not os.path.isfile(self.path):
            raise InputError("%s: no summary.yaml (run '%s')" % (self.path, name))
        self.summary = read_yaml(self.path)

    def value(self, key, factor=1.0):
        """The number at key (a 'a.b' path); a missing key is an InputError naming it."""
        return factor * number(self.summary, key, self.path, KeyError)

    def optional(self, key):
        """The number at key, NaN when absent."""
        return number(self.summary, key, self.path)


def named_dirs(specs):
    """NAME=DIR arguments as (name, dir) pairs."""
    pairs = []
    for spec in specs:
        name, sep, directory = spec.partition("=")
        if not sep or not name or not directory:
            raise InputError("argument '%s': expected NAME=DIR" % spec)
        pairs.append((name, directory))
    return pairs


# --------------------------------------------------------------------------- tables

class Table:
    """Columns of a CSV (comment lines '#') or an OpenSim .sto file."""

    def __init__(self, path, names, data, comments):
        self.path, self.names, self.comments = path, names, comments
        self.data = data

    def has(self, name):
        return name in self.names

    def __getitem__(self, name):
        if name not in self.names:
            raise InputError("%s: no column '%s'" % (self.path, name))
        return self.data[:, self.names.index(name)]


def _numeric_rows(path, rows, first_lineno, ncols):
    data = []
    for k, r in enumerate(rows):
        if len(r) != ncols:
            raise InputError("%s:%d: %d values, the header has %d" % (path, first_lineno + k, len(r), ncols))
        try:
            data.append([float(v) for v in r])
        except ValueError:
            raise InputError("%s:%d: a value is not a number" % (path, first_lineno + k))
    return np.array(data, dtype=float).reshape(len(data), ncols)


def read_csv(path):
    try:
        with open(path) as f:
            raw = f.read().splitlines()
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    comments, header, rows, first = [], None, [], 0
    for n, line in enumerate(raw, 1):
        if line.startswith("#"):
            comments.append(line[1:].strip())
        elif not line.strip():
            continue
        elif header is None:
            header = [h.strip() for h in line.split(",")]
        else:
            first = first or n
            rows.append(line.split(","))
    if header is None:
        raise InputError("%s: no header line" % path)
    return Table(path, header, _numeric_rows(path, rows, first, len(header)), comments)


# states.sto labels: OpenSim's "/jointset/ground_pelvis/pelvis_tx/value" since
# the OpenSim naming; committed results keep the older "/jointset/trunk_x/value".
_OLD_STATE_LABELS = {"pelvis_tilt": "trunk_rotation", "pelvis_tx": "trunk_x", "pelvis_ty": "trunk_y"}


def _state_column(states, coordinate, joint="ground_pelvis", what="value"):
    """A coordinate's column of states.sto under either labelling."""
    new = "/jointset/%s/%s/%s" % (joint, coordinate, what)
    if states.has(new):
        return states[new]
    return states["/jointset/%s/%s" % (_OLD_STATE_LABELS.get(coordinate, joint), what)]


def read_sto(path):
    try:
        with open(path) as f:
            raw = f.read().splitlines()
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))
    try:
        end = next(i for i, l in enumerate(raw) if l.strip() == "endheader")
    except StopIteration:
        raise InputError("%s: no 'endheader' line" % path)
    if end + 1 >= len(raw):
        raise InputError("%s: no column header after 'endheader'" % path)
    comments = [l[1:].strip() for l in raw[:end] if l.startswith("#")]
    names = raw[end + 1].split("\t")
    rows = [l.split("\t") for l in raw[end + 2:] if l.strip()]
    return Table(path, names, _numeric_rows(path, rows, end + 3, len(names)), comments)


# --------------------------------------------------------------------------- model geometry

def _rot(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


class Skeleton:
    """Planar kinematics of the model file: segment frames from the trunk pose and user angles.

    Frames as in docs/model.md: x forward, y up, counter-clockwise +; each segment's origin
    is its proximal joint; q = user_sign * user angle; child angle = parent angle + q.
    """

    def __init__(self, model, path):
        self.path = path
        joints = get(model, "joints", path)
        if not isinstance(joints, list) or not joints:
            raise InputError("%s: 'joints' must be a non-empty list" % path)
        self.joints = []
        for k, j in enumerate(joints):
            where = "%s: joints[%d]" % (path, k)
            for key in ("name", "parent", "child", "location"):
                if not isinstance(j, dict) or key not in j:
                    raise InputError("%s: missing key '%s'" % (where, key))
            loc = j["location"]
            if not (isinstance(loc, list) and len(loc) == 2):
                raise InputError("%s: 'location' must be [x, y]" % where)
            self.joints.append({"name": j["name"], "parent": j["parent"], "child": j["child"],
                                "location": np.array(loc, dtype=float),
                                "user_name": j.get("user_name", j["name"]),
                                "user_sign": float(j.get("user_sign", 1))})
        children = {j["child"] for j in self.joints}
        roots = [j["parent"] for j in self.joints if j["parent"] not in children]
        self.root = roots[0]
        seg = get(model, "segments", path)
        shoulder = get(seg, self.root + ".shoulder", path, None) if isinstance(seg, dict) else None
        self.shoulder = np.array(shoulder, dtype=float) if shoulder else np.array([0.0, 0.5])
        self.contacts = []  # (body, station)
        self.sides = ["r", "l"]
        for f in get(model, "forces", path, []) or []:
            if isinstance(f, dict) and f.get("type") == "FootContact":
                self.sides = list(f.get("sides", self.sides))
                for p in f.get("points", []):
                    self.contacts.append((p["body"], np.array(p["station"], dtype=float)))
        if not self.contacts:
            raise InputError("%s: no FootContact points (forces[].points) for the stick figures" % path)

    def column(self, joint, side):
        """stride.csv column of a joint's user angle (e.g. knee_flexion_r_deg)."""
        return "%s_%s_deg" % (joint["user_name"], side)

    def frames(self, trunk_deg, angles_deg, hip):
        """{segment key: (origin, angle rad)}; keys: root, then '<segment>_<side>'.
        angles_deg[(joint name, side)] is the joint's user angle in degrees."""
        out = {self.root: (np.asarray(hip, dtype=float), math.radians(trunk_deg))}
        for side in self.sides:
            for j in self.joints:  # parents come first in the model file
                pkey = j["parent"] if j["parent"] == self.root else j["parent"] + "_" + side
                po, pa = out[pkey]
                q = j["user_sign"] * math.radians(angles_deg[(j["name"], side)])
                out[j["child"] + "_" + side] = (po + _rot(pa) @ j["location"], pa + q)
        return out

    def contact_points(self, frames, side):
        pts = []
        for body, station in self.contacts:
            o, a = frames[body + "_" + side]
            pts.append(o + _rot(a) @ station)
        return np.array(pts)

    def polylines(self, frames, side):
        """Point lists to draw one leg: each segment from its origin to its child joints,
        and the foot as the polygon of its origin and contact points."""
        lines = []
        for j in self.joints:
            key = j["child"] + "_" + side
            o, a = frames[key]
            ends = [frames[c["child"] + "_" + side][0] for c in self.joints if c["parent"] == j["child"]]
            stations = sorted((s for b, s in self.contacts if b == j["child"]), key=lambda s: s[0])
            pts = [o + _rot(a) @ s for s in stations]
            if len(pts) >= 2:
                lines.append([o] + pts + [o])
                pts = []
            for p in ends + pts:
                lines.append([o, p])
        return lines

    def trunk_line(self, frames):
        o, a = frames[self.root]
        return [o, o + _rot(a) @ self.shoulder], o + _rot(a) @ (self.shoulder * 1.22)


# --------------------------------------------------------------------------- inputs

class Reference:
    """The reference CSV: mean and SD per variable (OpenSim signs), and the scalars its header gives."""

    VARS = {"hip": "hip_flexion_r_deg", "knee": "knee_angle_r_deg", "ankle": "ankle_angle_r_deg",
            "grf_x": "GRF_x_r_bw", "grf_y": "GRF_y_r_bw"}

    def __init__(self, path):
        self.path = path
        self.table = read_csv(path)
        self.pct = self.table["pct_stride"]
        self.mean, self.sd = {}, {}
        for key, base in self.VARS.items():
            if not self.table.has(base + "_mean"):
                continue
            self.mean[key] = self.table[base + "_mean"]
            sd = [n for n in self.table.names if n.startswith(base + "_sd")]
            self.sd[key] = self.table[sd[0]] if sd else None
        self.scalars = self._scalars(" ".join(self.table.comments))

    @staticmethod
    def _scalars(text):
        """speed [m/s] and stride time [s] (value, sd or None) where the header states them."""
        out = {}
        m = re.search(r"(?:speed|at about|treadmill|overground)\s+([0-9.]+)(?:\s*\+-\s*([0-9.]+))?\s*m/s", text)
        if m:
            out["speed"] = (float(m.group(1)), float(m.group(2)) if m.group(2) else None)
        m = re.search(r"stride time\s+([0-9.]+)(?:\s*\+-\s*([0-9.]+))?\s*s\b", text)
        if m:
            out["stride_time"] = (float(m.group(1)), float(m.group(2)) if m.group(2) else None)
        if "speed" in out and "stride_time" in out:
            out["stride_length"] = (out["speed"][0] * out["stride_time"][0], None)
        if "stride_time" in out:
            out["stride_frequency"] = (1.0 / out["stride_time"][0], None)
        return out

    def user(self, key):
        """Mean in stride's user convention (knee flexion +)."""
        return -self.mean[key] if key == "knee" else self.mean[key]

    def toe_off_pct(self):
        fy = self.mean.get("grf_y")
        return None if fy is None else _first_contact_end(self.pct, fy, REF_CONTACT_BW)


def _first_contact_end(pct, fy, threshold):
    """% stride where the first contact (from 0 %) ends: first fall below threshold after contact."""
    on = np.nonzero(fy > threshold)[0]
    if len(on) == 0:
        return None
    off = np.nonzero(fy[on[0]:] <= threshold)[0]
    if len(off) == 0:
        return None
    k = on[0] + off[0]  # interpolate the crossing between k-1 and k
    f0, f1 = fy[k - 1], fy[k]
    w = (f0 - threshold) / (f0 - f1) if f0 != f1 else 0.0
    return pct[k - 1] + w * (pct[k] - pct[k - 1])


class Run:
    """One result folder."""

    def __init__(self, name, directory, color, default_model):
        self.name, self.dir, self.color = name, directory, color
        if not os.path.isdir(directory):
            raise InputError("%s: not a folder (argument %s=%s)" % (directory, name, directory))
        self.summary_path = os.path.join(directory, "summary.yaml")
        self.summary = read_yaml(self.summary_path)
        self.stride = read_csv(os.path.join(directory, "stride.csv"))
        self.states = read_sto(os.path.join(directory, "states.sto"))
        self.pct = self.stride["pct_stride"]
        self.model_path = self._model_path(default_model)
        self.model = read_yaml(self.model_path)
        freq = number(self.summary, "stride_frequency_hz", self.summary_path)
        if not freq > 0:
            raise InputError("%s: key 'stride_frequency_hz' must be a positive number" % self.summary_path)
        self.T = 1.0 / freq

    def _model_path(self, default_model):
        best = os.path.join(self.dir, "best.yaml")
        if os.path.exists(best):
            model = os.path.normpath(os.path.join(self.dir, str(get(read_yaml(best), "model", best))))
            if not os.path.exists(model):
                raise InputError("%s: key 'model': no model file %s" % (best, model))
            return model
        own = os.path.join(self.dir, "model.yaml")
        return own if os.path.exists(own) else default_model

    def value(self, keys):
        return number(self.summary, keys, self.summary_path)

    def toe_off_pct(self):
        f = self.value("toe_off_fraction")
        if math.isfinite(f):
            return 100.0 * f
        threshold = get(self.model, "simulation.contact_threshold_bw", self.model_path, 0.01)
        return _first_contact_end(self.pct, self.stride["GRF_y_r_bw"], float(threshold))

    def hip_position(self):
        """Hip (trunk origin) x, y at the stride.csv points, mapped as stride.csv maps the step:
        past half the stride, the step half a stride earlier (the other leg's record)."""
        t = self.states["time"]
        x, y = (_state_column(self.states, c) for c in ("pelvis_tx", "pelvis_ty"))
        tau = self.pct / 100.0 * self.T
        full = t[-1] - t[0] > 0.75 * self.T
        if full:
            return np.interp(tau, t, x), np.interp(tau, t, y)
        half = tau > self.T / 2 + 1e-12
        ts = np.where(half, tau - self.T / 2, tau)
        step = np.interp(self.T / 2, t, x) - np.interp(0.0, t, x)
        return np.interp(ts, t, x) + np.where(half, step, 0.0), np.interp(ts, t, y)


# --------------------------------------------------------------------------- stick figures

def run_pose_series(run, skel):
    """Frames of the stride.csv points: [(pct, frames)]."""
    hx, hy = run.hip_position()
    trunk = run.stride["trunk_angle_deg"]
    cols = {(j["name"], s): run.stride[skel.column(j, s)] if run.stride.has(skel.column(j, s)) else None
            for j in skel.joints for s in skel.sides}
    out = []
    for k, p in enumerate(run.pct):
        ang = {key: (0.0 if c is None else c[k]) for key, c in cols.items()}
        out.append((p, skel.frames(trunk[k], ang, (hx[k], hy[k]))))
    return out


def reference_pose_series(ref, skel, stride_time):
    """Reference stick figures, reconstructed: hip, knee, ankle from the reference (right leg;
    left = right half a stride later), MTP 0, trunk REF_TRUNK_DEG (not in the reference).
    Hip height: in stance (vertical GRF > REF_CONTACT_BW) the stance foot's lowest contact
    point is on the ground; in flight a ballistic arc (g) joins the ends of the stances."""
    n = len(ref.pct) - 1  # the last point repeats the first (100 % = 0 %)
    need = {"hip", "knee", "ankle", "grf_y"}
    if not need <= set(ref.mean):
        return None
    user = {"hip": ref.user("hip"), "knee": ref.user("knee"), "ankle": ref.user("ankle")}
    joint_of = {}
    for j in skel.joints:
        for key in user:
            if j["user_name"].startswith(key):
                joint_of[j["name"]] = key

    def angles(k):
        a = {}
        for j in skel.joints:
            for s in skel.sides:
                idx = k if s == skel.sides[0] else (k + n // 2) % n
                a[(j["name"], s)] = user[joint_of[j["name"]]][idx] if j["name"] in joint_of else 0.0
        return a

    fy = ref.mean["grf_y"][:n]
    stance = {skel.sides[0]: fy > REF_CONTACT_BW, skel.sides[1]: np.roll(fy, -(n // 2)) > REF_CONTACT_BW}
    h = np.full(n, np.nan)
    for k in range(n):
        fr = skel.frames(REF_TRUNK_DEG, angles(k), (0.0, 0.0))
        for s in skel.sides:
            if stance[s][k]:
                h[k] = -skel.contact_points(fr, s)[:, 1].min()
    if np.all(np.isnan(h)):
        return None
    dt = stride_time / n
    known = np.nonzero(~np.isnan(h))[0]
    for k in range(n):  # flight: y(t) = linear between the stance ends + g/2 (t - ta)(tb - t)
        if not np.isnan(h[k]):
            continue
        before = known[known < k]
        after = known[known > k]
        a = before[-1] if len(before) else known[-1] - n
        b = after[0] if len(after) else known[0] + n
        ta, tb, tk = a * dt, b * dt, k * dt
        ha, hb = h[a % n], h[b % n]
        h[k] = ha + (hb - ha) * (tk - ta) / (tb - ta) + 0.5 * GRAVITY * (tk - ta) * (tb - tk)
    out = []
    for k in range(n + 1):
        out.append((ref.pct[k], skel.frames(REF_TRUNK_DEG, angles(k % n), (0.0, h[k % n]))))
    return out


def _lighter(color, f=0.5):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (r + (1 - r) * f, g + (1 - g) * f, b + (1 - b) * f)


def _darker(color, f=0.3):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (r * (1 - f), g * (1 - f), b * (1 - f))


def draw_stick(ax, skel, frames, dx, color):
    """One stick figure shifted by dx (hip-centred frames); right leg solid dark, left lighter."""
    hip = frames[skel.root][0]
    shift = np.array([dx - hip[0], 0.0])
    dark, light = _darker(color), _lighter(color, 0.55)
    for side, c, z, ls in ((skel.sides[1], light, 1, "-"), (skel.sides[0], dark, 3, "-")):
        for line in skel.polylines(frames, side):
            p = np.array(line) + shift
            ax.plot(p[:, 0], p[:, 1], ls, color=c, lw=1.3, solid_capstyle="round", zorder=z)
    trunk, head = skel.trunk_line(frames)
    p = np.array(trunk) + shift
    ax.plot(p[:, 0], p[:, 1], "-", color=dark, lw=1.8, solid_capstyle="round", zorder=2)
    head = head + shift
    ax.add_patch(matplotlib.patches.Circle(head, 0.075, fill=False, ec=dark, lw=1.2, zorder=2))
    ax.plot([hip[0] + shift[0]], [hip[1]], "o", color=dark, ms=2.2, zorder=4)


# --------------------------------------------------------------------------- figures

def _style():
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 8.5, "axes.labelsize": 8,
                         "legend.fontsize": 7.5, "xtick.labelsize": 7.5, "ytick.labelsize": 7.5,
                         "axes.spines.top": False, "axes.spines.right": False,
                         "axes.linewidth": 0.7, "lines.linewidth": 1.3, "pdf.fonttype": 42,
                         "savefig.dpi": 300, "font.family": "DejaVu Sans"})


def _save(fig, out, name, formats):
    written = []
    for fmt in formats:
        path = os.path.join(out, "%s.%s" % (name, fmt))
        # No creation date in the PDF: re-running on the same results gives the same bytes.
        fig.savefig(path, dpi=300, metadata={"CreationDate": None} if fmt == "pdf" else None)
        written.append(path)
    plt.close(fig)
    return written


def _stride_axis(ax, bottom=True):
    ax.set_xlim(0, 100)
    ax.set_xticks(range(0, 101, 20))
    if bottom:
        ax.set_xlabel("Stride [%] (0 = right heel strike)")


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


def figure_muscles(runs):
    groups = [n[:-len("_r_excitation")] for n in runs[0].stride.names if n.endswith("_r_excitation")]
    if not groups:
        raise InputError("%s: no '<muscle>_r_excitation' columns" % runs[0].stride.path)
    rows = int(math.ceil(len(groups) / 3.0))
    fig, axes = plt.subplots(rows, 3, figsize=(7.2, 1.75 * rows + 0.5), sharex=True, sharey=True, squeeze=False)
    axes = axes.ravel()
    for ax, g in zip(axes, groups):
        for r in runs:
            ax.plot(r.pct, r.stride[g + "_r_excitation"], color=r.color, lw=0.7, alpha=0.9)
            ax.plot(r.pct, r.stride[g + "_r_activation"], color=r.color, lw=2.0)
            to = r.toe_off_pct()
            if to is not None:
                ax.axvline(to, color=r.color, ls="--", lw=0.7, alpha=0.8)
        ax.set_title("%s (%s)" % (g, MUSCLE_NAMES.get(g, g)), loc="left")
        ax.set_ylim(0, 1.02)
        _stride_axis(ax, bottom=False)
    for ax in axes[len(groups):]:
        ax.axis("off")
    for k, ax in enumerate(axes[:len(groups)]):
        if k % 3 == 0:
            ax.set_ylabel("Excitation, activation [-]")
        if k >= len(groups) - 3:
            ax.set_xlabel("Stride [%]")
    handles = [Line2D([], [], color=r.color, lw=2.0) for r in runs]
    labels = [r.name for r in runs]
    handles += [Line2D([], [], color="0.3", lw=0.7), Line2D([], [], color="0.3", lw=2.0),
                Line2D([], [], color="0.3", ls="--", lw=0.7)]
    labels += ["excitation (thin)", "activation (thick)", "toe-off"]
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.06, 1, 1), h_pad=0.8, w_pad=0.6)
    return fig


def figure_bars(runs, ref):
    fig = plt.figure(figsize=(7.2, 6.6))
    gs = fig.add_gridspec(3, 4, height_ratios=[1, 1.1, 1.1])
    scalars = [("speed", "speed_m_per_s", "Speed [m/s]"),
               ("stride_length", "stride_length_m", "Stride length [m]"),
               ("stride_frequency", "stride_frequency_hz", "Stride frequency [Hz]"),
               ("cot", "cot_j_per_m_kg", "CoT [J/(kg m)]")]
    x = np.arange(len(runs))
    ref_scalars = ref.scalars if ref else {}
    panels = []
    for k, (key, skey, label) in enumerate(scalars):
        ax = fig.add_subplot(gs[0, k])
        panels.append((ax, -0.3))
        vals = [r.value(skey) for r in runs]
        ax.bar(x, [v if math.isfinite(v) else 0 for v in vals], color=[r.color for r in runs], width=0.72)
        for xi, v in zip(x, vals):
            if math.isfinite(v):
                ax.text(xi, 0.5 * v, "%.3g" % v, ha="center", va="center", fontsize=6.5, color="white",
                        rotation=90 if len(runs) > 3 else 0)
            else:
                ax.text(xi, 0, "n/a", ha="center", va="bottom", fontsize=6.5)
        ax.set_xticks([])
        ax.spines["bottom"].set_visible(True)
        ax.set_title(label, loc="left")
        top = max([v for v in vals if math.isfinite(v)] + [0])
        if key in ref_scalars:
            v, sd = ref_scalars[key]
            if sd:
                ax.axhspan(v - sd, v + sd, color=REF_BAND, lw=0, zorder=0)
            ax.axhline(v, color=REF_LINE, ls="--", lw=1.0, zorder=3)
            ax.text(0.5, 0.98, "reference %.3g" % v + (" $\\pm$ %.2g" % sd if sd else ""),
                    transform=ax.transAxes, ha="center", va="top", fontsize=6.5, color=REF_LINE)
            top = max(top, v + (sd or 0))
        else:
            ax.text(0.5, 0.98, "no reference", transform=ax.transAxes, ha="center", va="top",
                    fontsize=6.5, style="italic", color="0.4")
        ax.set_ylim(0, top * 1.22 if top > 0 else 1)
        ax.set_xlim(-0.6, len(runs) - 0.4)

    width = 0.8 / max(len(runs), 1)

    def grouped(ax, cats, value):
        xc = np.arange(len(cats))
        for i, r in enumerate(runs):
            vals = [value(r, c) for c in cats]
            ax.bar(xc - 0.4 + width * (i + 0.5), [v if math.isfinite(v) else 0 for v in vals], width * 0.92,
                   color=r.color, label=r.name)
        ax.set_xticks(xc)
        ax.set_xlim(-0.6, len(cats) - 0.4)
        return xc

    ax = fig.add_subplot(gs[1, :])
    panels.append((ax, -0.07))
    rmse_keys = [("hip", "hip"), ("knee", "knee"), ("ankle", "ankle"), ("grf_x", "GRF x"),
                 ("grf_y", "GRF y"), ("mean", "mean of 5")]
    grouped(ax, rmse_keys, lambda r, c: r.value("rmse_sd." + c[0]))
    ax.set_xticklabels([c[1] for c in rmse_keys])
    ax.axhline(1.0, color=REF_LINE, ls=":", lw=0.9)
    ax.text(1.0, 1.0, " 1 SD", transform=ax.get_yaxis_transform(), va="center", fontsize=6.5)
    ax.set_ylabel("RMSE [reference SD]")
    used = sorted({os.path.basename(str(get(r.summary, "reference", r.summary_path, ""))) for r in runs} - {""})
    ax.set_title("RMSE to the reference mean, in reference SD", loc="left")
    ax.set_title("summary.yaml, against %s" % (", ".join(used) or "no reference"), loc="right",
                 fontsize=6.5, color="0.4")
    if ref and used and used != [os.path.basename(ref.path)]:
        print("plot_study: note: the RMSE panel is from summary.yaml (%s), not from %s"
              % (", ".join(used), ref.path), file=sys.stderr)
    if not any(math.isfinite(r.value("rmse_sd.mean")) for r in runs):
        ax.text(0.5, 0.5, "no rmse_sd in summary.yaml (simulated without --reference)",
                transform=ax.transAxes, ha="center", color="0.4")

    ax = fig.add_subplot(gs[2, :])
    panels.append((ax, -0.07))
    muscles = list(get(runs[0].summary, "muscles", runs[0].summary_path, {}) or {})
    order = [n[:-len("_r_excitation")] for n in runs[0].stride.names if n.endswith("_r_excitation")]
    muscles = [m for m in order if m in muscles] + [m for m in muscles if m not in order]
    grouped(ax, muscles, lambda r, m: r.value("muscles.%s.energy_j" % m))
    ax.set_xticklabels(muscles)
    ax.set_ylabel("Metabolic energy [J]")
    ax.set_title("Metabolic energy per muscle (one muscle, one stride)", loc="left")
    for (a, dx), letter in zip(panels, "abcdefg"):
        a.text(dx, 1.045, letter, transform=a.transAxes, fontweight="bold", fontsize=9, va="bottom")
    handles = [Patch(color=r.color) for r in runs]
    labels = [r.name for r in runs]
    if ref_scalars:
        handles.append(Line2D([], [], color=REF_LINE, ls="--", lw=1.0))
        labels.append("reference")
    fig.legend(handles, labels, loc="upper center", ncol=len(labels),
               frameon=False, bbox_to_anchor=(0.5, 1.0))
    fig.tight_layout(rect=(0, 0, 1, 0.96), h_pad=1.2, w_pad=1.6)
    return fig


def figure_sticks(runs, ref, skel_ref, ref_stride_time):
    rows = []
    if ref and skel_ref is not None:
        series = reference_pose_series(ref, skel_ref, ref_stride_time)
        if series:
            rows.append(("reference (reconstructed)", series, skel_ref, REF_LINE, ref.toe_off_pct()))
    for r in runs:
        skel = Skeleton(r.model, r.model_path)
        rows.append((r.name, run_pose_series(r, skel), skel, r.color, r.toe_off_pct()))
    pcts = list(range(0, 101, 10))
    spacing = 0.86
    fig, axes = plt.subplots(len(rows), 1, figsize=(7.2, 1.55 * len(rows) + 0.35), squeeze=False)
    for ax, (name, series, skel, color, to) in zip(axes[:, 0], rows):
        by_pct = {int(round(p)): fr for p, fr in series}
        for i, p in enumerate(pcts):
            if p not in by_pct:
                continue
            draw_stick(ax, skel, by_pct[p], i * spacing, color)
        ax.axhline(0, color="0.35", lw=0.8, zorder=0)
        ax.set_aspect("equal")
        ax.set_xlim(-0.8, (len(pcts) - 1) * spacing + 0.65)
        ax.set_ylim(-0.17, 1.72)
        ax.set_xticks([])
        ax.set_yticks([])
        for s in ax.spines.values():
            s.set_visible(False)
        title = name
        if to is not None:
            title += "  (toe-off %.0f %%)" % to
        ax.set_title(title, loc="left", color=_darker(color), fontsize=8)
        for i, p in enumerate(pcts):
            ax.text(i * spacing, -0.04, "%d %%" % p, ha="center", va="top", fontsize=6.5, color="0.3")
    note = ("Right leg dark, left leg light; every 10 % of the stride, each figure centred on its hip. ")
    if rows and rows[0][0].startswith("reference"):
        note += ("Reference: measured hip, knee, ankle angles; trunk %g deg and MTP 0 assumed; hip height "
                 "from the stance foot on the ground and a ballistic flight." % REF_TRUNK_DEG)
    fig.text(0.01, 0.0, "\n".join(textwrap.wrap(note, 150)), fontsize=6, color="0.35", ha="left", va="bottom")
    fig.tight_layout(rect=(0, 0.035, 1, 1), h_pad=0.2)
    return fig


# --------------------------------------------------------------------------- command line
# Shared by the study scripts (study2/plot_study2.py, study3/plot_study3.py).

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


# --------------------------------------------------------------------------- main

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


def make_figures(runs, ref, out, formats=("png", "pdf"), default_model=None, ref_stride_time=None):
    """Writes the four figures; returns the paths written."""
    os.makedirs(out, exist_ok=True)
    _style()
    if ref_stride_time is None:
        st = ref.scalars.get("stride_time") if ref else None
        ref_stride_time = st[0] if st else REF_STRIDE_TIME_S
    model_path = default_model or runs[0].model_path
    skel_ref = Skeleton(read_yaml(model_path), model_path) if ref else None
    written = []
    written += _save(figure_angles_grf(runs, ref), out, "angles_grf", formats)
    written += _save(figure_muscles(runs), out, "muscles", formats)
    written += _save(figure_bars(runs, ref), out, "bars", formats)
    written += _save(figure_sticks(runs, ref, skel_ref, ref_stride_time), out, "sticks", formats)
    return written


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    p = cli_parser(__doc__)
    p.add_argument("--reference", help="reference CSV (mean and SD per variable, 101 points)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--model", default=os.path.join(here, "..", "models", "runner2d.yaml"),
                   help="model file for folders without best.yaml or model.yaml (default: models/runner2d.yaml)")
    p.add_argument("--formats", default="png,pdf", help="comma-separated, default png,pdf")
    p.add_argument("--reference-stride-time", type=float, default=None,
                   help="stride time [s] for the reference's flight arc in the stick figures "
                        "(default: the reference header's, else %g)" % REF_STRIDE_TIME_S)
    p.add_argument("runs", nargs="+", metavar="NAME=RESULT_DIR")
    a = p.parse_args(argv)

    def write():
        model = os.path.normpath(a.model)
        runs = parse_runs(a.runs, model)
        ref = Reference(a.reference) if a.reference else None
        return make_figures(runs, ref, a.out, split_formats(a.formats), None, a.reference_stride_time)
    return run_cli("plot_study", write)


if __name__ == "__main__":
    sys.exit(main())
