"""Readers of stride's result files: YAML (PyYAML, with file and line in errors), the
CSV stride tables and OpenSim .sto files, a run's folder, the reference CSV, README blocks."""
import math
import os
import re
import sys

import numpy as np
import yaml

from .errors import InputError

# Threshold on the reference's mean vertical GRF for its toe-off and stance (the
# data README's heel-strike rule uses 0.05 BW).
REF_CONTACT_BW = 0.05


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader, reading numbers as YAML 1.2 does: 5.0e7 and 1e-3 are floats
    (YAML 1.1 needs a dot and a signed exponent, and would give strings)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                  |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                  |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def parse_yaml(text, path="<yaml>"):
    """The YAML document in text; a syntax error is an InputError naming path and line."""
    try:
        tree = yaml.load(text, Loader=_Loader)
        return {} if tree is None else tree
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = "%s:%d" % (path, mark.line + 1) if mark else path
        raise InputError("%s: %s" % (line, e.problem or e.context or "invalid YAML"))
    except yaml.YAMLError as e:
        raise InputError("%s: %s" % (path, e))


def read_yaml(path):
    return parse_yaml(_read_text(path), path)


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


def _read_text(path):
    """The file's text; an unreadable file is an InputError naming it."""
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        raise InputError("%s: cannot read (%s)" % (path, e.strerror))


def read_csv(path):
    raw = _read_text(path).splitlines()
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
# the OpenSim naming (docs/output_files.md); committed results keep the older
# "/jointset/trunk_x/value".
_OLD_STATE_LABELS = {"pelvis_tilt": "trunk_rotation", "pelvis_tx": "trunk_x", "pelvis_ty": "trunk_y"}


def state_column(states, coordinate, joint="ground_pelvis", what="value"):
    """A coordinate's column of states.sto under either labelling."""
    new = "/jointset/%s/%s/%s" % (joint, coordinate, what)
    if states.has(new):
        return states[new]
    return states["/jointset/%s/%s" % (_OLD_STATE_LABELS.get(coordinate, joint), what)]


def read_sto(path):
    raw = _read_text(path).splitlines()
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


class EmgOnOff:
    """Binary EMG timing over the stride: a CSV with pct_stride and one column per muscle
    group (0 off, 1 on; a '_r' or '_on' suffix is allowed), as `stride simulate` reads it."""

    def __init__(self, path):
        self.path, self.name = path, os.path.basename(path)
        table = read_csv(path)
        if not table.has("pct_stride"):
            raise InputError("%s: no column 'pct_stride'" % path)
        self.pct = table["pct_stride"]
        self.on = {}
        for name in table.names:
            if name == "pct_stride":
                continue
            group = re.sub(r"(_r)?(_on|_onoff)?$", "", name)
            values = table[name]
            if not np.all((values >= 0) & (values <= 1)):
                raise InputError("%s: column '%s': on/off values must lie in [0, 1]" % (path, name))
            self.on[group] = values > 0.5
        if not self.on:
            raise InputError("%s: no muscle columns after 'pct_stride'" % path)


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
        x, y = (state_column(self.states, c) for c in ("pelvis_tx", "pelvis_ty"))
        tau = self.pct / 100.0 * self.T
        full = t[-1] - t[0] > 0.75 * self.T
        if full:
            return np.interp(tau, t, x), np.interp(tau, t, y)
        half = tau > self.T / 2 + 1e-12
        ts = np.where(half, tau - self.T / 2, tau)
        step = np.interp(self.T / 2, t, x) - np.interp(0.0, t, x)
        return np.interp(ts, t, x) + np.where(half, step, 0.0), np.interp(ts, t, y)
