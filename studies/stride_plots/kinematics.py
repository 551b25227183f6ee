"""Planar kinematics for the stick figures: the model file's skeleton, a run's and the
reference's poses over the stride."""
import math

import numpy as np

from .errors import InputError
from .readers import REF_CONTACT_BW, get

# Reference stick figures: the reference has no trunk angle; the study's initial guess uses -5 deg.
REF_TRUNK_DEG = -5.0
GRAVITY = 9.81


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
