#!/usr/bin/python3
"""The start of the torque-driven runner (removal.yaml, variant torque_driven).

Its excitation channels are the joint torque actuators, not muscle groups, so
a muscle solution cannot start it as is. This script turns a muscle solution's
result folder into a torque solution with the same initial state, stride
duration, arm swing and MTP stiffness: the excitations are the net muscle
moments of the right leg over the stride (stride.csv: muscle forces in Fo and
the joint angles; moment arms r = -dL_MT/dtheta of the model's path
polynomials), split into flexion (+) and extension (-) parts and divided by
each actuator's max_torque, at the 20 nodes t_k = k T/20 (clamped to [0, 1]).

    /usr/bin/python3 studies/study2/make_torque_start.py RESULT_DIR MODEL.yaml removal.yaml > torque_start.yaml
"""
import csv
import math
import os
import sys

import yaml


def read_stride(path):
    with open(path) as f:
        rows = [r for r in csv.reader(l for l in f if not l.startswith("#"))]
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    return {h: [r[i] for r in data] for i, h in enumerate(header)}


def moment_arms(coeffs, scale, angles):
    """-dL/dt_j of L = c0 + c1 t1 (+ c2 t2) + ... (model.md 6.2), lengths x scale."""
    c = coeffs
    if len(angles) == 1:
        t = angles[0]
        return [-(c[1] + 2 * c[2] * t) * scale]
    t1, t2 = angles
    return [-(c[1] + 2 * c[3] * t1 + c[5] * t2) * scale, -(c[2] + 2 * c[4] * t2 + c[5] * t1) * scale]


def net_moments(stride, model):
    """Net muscle moment [N m] on hip, knee, ankle (user convention) at each stride point."""
    d = model["muscle_defaults"]
    scale, sigma = d["path_length_scale"], d["specific_tension"]
    columns = {"hip": "hip_flexion_r_deg", "knee": "knee_flexion_r_deg", "ankle": "ankle_dorsiflexion_r_deg"}
    n = len(stride["pct_stride"])
    out = {j: [0.0] * n for j in columns}
    for m in model["muscles"]:
        fo = m.get("pcsa") * m.get("specific_tension", sigma)
        force = stride[m["name"] + "_r_force_fo"]
        joints = m["path"]["coordinates"]
        for i in range(n):
            angles = [math.radians(stride[columns[j]][i]) for j in joints]
            for j, r in zip(joints, moment_arms(m["path"]["coefficients"], m.get("path_length_scale", scale), angles)):
                out[j][i] += r * force[i] * fo
    return stride["pct_stride"], out


def node_values(pct, values, nodes=20):
    out = []
    for k in range(nodes):
        p = 100.0 * k / nodes
        i = min(range(len(pct) - 1), key=lambda i: abs(pct[i] - p))
        j = i + 1 if pct[i] <= p else i - 1
        w = 0 if pct[j] == pct[i] else (p - pct[i]) / (pct[j] - pct[i])
        out.append(values[i] + w * (values[j] - values[i]))
    return out


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    result, model_path, removal = argv[1:]
    model = yaml.safe_load(open(model_path))
    best = yaml.safe_load(open(os.path.join(result, "best.yaml")))
    variants = yaml.safe_load(open(removal))["sweep"]
    torque = next(v for v in variants if v.get("name") == "torque_driven")
    element = next(c["append"] for c in torque["model_changes"] if "append" in c)
    pct, moments = net_moments(read_stride(os.path.join(result, "stride.csv")), model)
    excitations = {}
    for a in element["actuators"]:
        m = moments[a["joint"]]
        part = [max(0.0, a["direction"] * x) / a["max_torque"] for x in m]
        excitations[a["name"]] = [min(1.0, max(0.0, v)) for v in node_values(pct, part)]
    best["excitations"] = excitations
    best["model"] = os.path.relpath(os.path.abspath(model_path), os.path.dirname(os.path.abspath(removal)))
    sys.stdout.write("# torque-driven start made by make_torque_start.py from %s\n" % result)
    sys.stdout.write("# (net muscle moments of the right leg / max_torque at 20 nodes; same initial state)\n")
    yaml.safe_dump(best, sys.stdout, default_flow_style=None, sort_keys=False)


if __name__ == "__main__":
    main(sys.argv)
