#!/usr/bin/env python3
"""Independent reference checker for seamless-map files in the .hexex format.

Written from the written definitions only (not from the FlexHex C++ sources), so that
its figures can be used to cross-check `flexhex info --json`.  Standard library only.

Usage:
    python3 hexex_reference.py FILE [--tolerance EPS]

Prints one JSON object to stdout.  Exit codes:
    0  success
    1  the file cannot be read or is malformed
    2  bad command line (argparse)
    4  the map is not exactly seamless and no --tolerance was given

All tests on parameters (transitions, translations, alignment) are exact, on
fractions.Fraction values.  Only the parametric dihedral angles (used for the
singularity index) are computed in floating point.  With --tolerance EPS, a quantity
counts as zero when its absolute value is <= EPS, and for every interior face the
rotation with the smallest residual is used.

See README.md beside this file for the definitions.
"""

import argparse
import json
import math
import sys
import time
from collections import defaultdict, deque
from fractions import Fraction


# ----------------------------------------------------------------------------------
# rotations: the 24 signed permutation matrices with determinant +1.
# A rotation is a tuple (p0, p1, p2, s0, s1, s2): row i has the entry s_i in column p_i,
# so (R v)[i] = s_i * v[p_i].
# ----------------------------------------------------------------------------------

def _perm_parity(p):
    inv = 0
    for i in range(3):
        for j in range(i + 1, 3):
            if p[i] > p[j]:
                inv += 1
    return -1 if inv % 2 else 1


def _all_rotations():
    import itertools
    rots = []
    for p in itertools.permutations(range(3)):
        par = _perm_parity(p)
        for s in itertools.product((1, -1), repeat=3):
            if par * s[0] * s[1] * s[2] == 1:
                rots.append((p[0], p[1], p[2], s[0], s[1], s[2]))
    assert len(rots) == 24
    return rots


IDENTITY = (0, 1, 2, 1, 1, 1)
ROTATIONS = [IDENTITY] + [r for r in _all_rotations() if r != IDENTITY]


def rot_apply(r, v):
    return (r[3] * v[r[0]], r[4] * v[r[1]], r[5] * v[r[2]])


def rot_compose(r2, r1):
    """Return r2 * r1 (apply r1 first)."""
    # (r2 r1 v)[i] = s2_i * (r1 v)[p2_i] = s2_i * s1_{p2_i} * v[p1_{p2_i}]
    p = (r1[r2[0]], r1[r2[1]], r1[r2[2]])
    s = (r2[3] * r1[3 + r2[0]], r2[4] * r1[3 + r2[1]], r2[5] * r1[3 + r2[2]])
    return p + s


def rot_inverse(r):
    q = [0, 0, 0]
    t = [0, 0, 0]
    for i in range(3):
        q[r[i]] = i
        t[r[i]] = r[3 + i]
    return (q[0], q[1], q[2], t[0], t[1], t[2])


def rot_axis_image(r, k):
    """Axis index of R e_k (e_k a coordinate axis, sign ignored)."""
    for i in range(3):
        if r[i] == k:
            return i
    raise AssertionError


def rot_trace(r):
    return sum(r[3 + i] for i in range(3) if r[i] == i)


# ----------------------------------------------------------------------------------
# small vector helpers
# ----------------------------------------------------------------------------------

def vsub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def det3(a, b, c):
    return dot(a, cross(b, c))


def dominant_axis(v):
    """Index of the component of largest absolute value (None for the zero vector)."""
    best = None
    bestval = 0
    for i in range(3):
        x = abs(v[i])
        if x > bestval:
            bestval = x
            best = i
    return best


class UnionFind:
    def __init__(self, n):
        self.parent = list(range(n))

    def find(self, x):
        parent = self.parent
        root = x
        while parent[root] != root:
            root = parent[root]
        while parent[x] != root:
            parent[x], x = root, parent[x]
        return root

    def union(self, a, b):
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[ra] = rb

    def count(self, items=None):
        if items is None:
            items = range(len(self.parent))
        return len({self.find(i) for i in items})


class InputError(Exception):
    pass


class NotSeamless(Exception):
    pass


# ----------------------------------------------------------------------------------
# parsing
# ----------------------------------------------------------------------------------

def parse_hexex(path):
    with open(path, "r") as fh:
        tokens = fh.read().split()
    pos = 0
    ntok = len(tokens)

    def take(count, what):
        nonlocal pos
        if pos + count > ntok:
            raise InputError("unexpected end of file while reading %s" % what)
        out = tokens[pos:pos + count]
        pos += count
        return out

    def take_int(what):
        t = take(1, what)[0]
        try:
            return int(t)
        except ValueError:
            raise InputError("expected an integer for %s, got %r" % (what, t))

    n = take_int("vertex count")
    if n < 0:
        raise InputError("negative vertex count")
    coords = take(3 * n, "vertex coordinates")
    for t in coords:
        try:
            float(t)
        except ValueError:
            raise InputError("bad coordinate %r" % t)
    m = take_int("tet count")
    if m < 0:
        raise InputError("negative tet count")
    tet_v = []
    tet_u = []
    cache = {}
    for t in range(m):
        rec = take(16, "tet %d" % t)
        try:
            vs = tuple(int(x) for x in rec[:4])
        except ValueError:
            raise InputError("bad vertex index in tet %d" % t)
        for v in vs:
            if v < 0 or v >= n:
                raise InputError("tet %d: vertex index %d out of range" % (t, v))
        if len(set(vs)) != 4:
            raise InputError("tet %d has repeated vertices %s" % (t, vs))
        us = []
        for c in range(4):
            comp = []
            for k in range(3):
                s = rec[4 + 3 * c + k]
                f = cache.get(s)
                if f is None:
                    try:
                        f = Fraction(s)
                    except (ValueError, ZeroDivisionError):
                        raise InputError("tet %d: bad parameter %r" % (t, s))
                    cache[s] = f
                comp.append(f)
            us.append(tuple(comp))
        tet_v.append(vs)
        tet_u.append(us)

    has_walls = False
    walls = []
    fv, fe, ff = [], [], []
    has_features = False
    if pos < ntok:
        has_walls = True
        w = take_int("wall facet count")
        for i in range(w):
            rec = take(4, "wall facet %d" % i)
            try:
                tri = tuple(int(x) for x in rec[:3])
            except ValueError:
                raise InputError("bad wall facet %d" % i)
            walls.append(tri)
        if pos < ntok:
            has_features = True
            nfv = take_int("feature vertex count")
            nfe = take_int("feature edge count")
            nff = take_int("feature face count")
            for i in range(nfv):
                fv.append(take_int("feature vertex %d" % i))
            for i in range(nfe):
                fe.append((take_int("feature edge"), take_int("feature edge")))
            for i in range(nff):
                ff.append((take_int("feature face"), take_int("feature face"),
                           take_int("feature face")))
        if pos < ntok:
            raise InputError("%d unexpected trailing tokens" % (ntok - pos))
    return {
        "n": n, "m": m, "tet_v": tet_v, "tet_u": tet_u,
        "has_walls": has_walls, "walls": walls,
        "has_features": has_features, "fv": fv, "fe": fe, "ff": ff,
    }


# ----------------------------------------------------------------------------------
# analysis
# ----------------------------------------------------------------------------------

def analyse(data, tol):
    n, m = data["n"], data["m"]
    tet_v, tet_u = data["tet_v"], data["tet_u"]
    diag = defaultdict(int)

    if tol is None:
        def is_zero(x):
            return x == 0
    else:
        def is_zero(x):
            return abs(x) <= tol

    # float copies of the parameters (for dihedral angles and residual search only)
    tet_uf = [[(float(u[0]), float(u[1]), float(u[2])) for u in us] for us in tet_u]

    # local index of a vertex in a tet
    tet_index = [{v: i for i, v in enumerate(vs)} for vs in tet_v]

    # ---- faces and edges -------------------------------------------------------
    face_tets = defaultdict(list)
    edge_tets = defaultdict(list)
    vert_tets = defaultdict(list)
    for t, vs in enumerate(tet_v):
        for i in range(4):
            f = tuple(sorted(vs[:i] + vs[i + 1:]))
            face_tets[f].append(t)
        for i in range(4):
            vert_tets[vs[i]].append(t)
            for j in range(i + 1, 4):
                a, b = vs[i], vs[j]
                edge_tets[(a, b) if a < b else (b, a)].append(t)

    for f, ts in face_tets.items():
        if len(ts) > 2:
            diag["nonmanifold_faces"] += 1
        if len(ts) == 2 and ts[0] == ts[1]:
            diag["self_adjacent_faces"] += 1

    boundary_faces = [f for f, ts in face_tets.items() if len(ts) == 1]
    boundary_face_set = set(boundary_faces)
    boundary_edges = set()
    for f in boundary_faces:
        a, b, c = f
        boundary_edges.add((a, b))
        boundary_edges.add((a, c))
        boundary_edges.add((b, c))

    def face_param(t, f):
        idx = tet_index[t]
        u = tet_u[t]
        return [u[idx[p]] for p in f]

    # ---- parametric volume (exact) --------------------------------------------
    vol6 = Fraction(0)
    tet_sign = []
    for t in range(m):
        u0, u1, u2, u3 = tet_u[t]
        d = det3(vsub(u1, u0), vsub(u2, u0), vsub(u3, u0))
        vol6 += d
        tet_sign.append((d > 0) - (d < 0))
        if d < 0:
            diag["inverted_tets"] += 1
        elif d == 0:
            diag["degenerate_tets"] += 1
    param_volume = vol6 / 6

    # ---- transitions --------------------------------------------------------------
    # trans[f] = (A, B, R) with u_B = R u_A + t
    trans = {}
    nonidentity_transitions = 0
    max_residual = 0.0
    failures = []
    for f in sorted(face_tets):
        ts = face_tets[f]
        if len(ts) != 2:
            continue
        A, B = ts
        ua = face_param(A, f)
        ub = face_param(B, f)
        a1 = vsub(ua[1], ua[0])
        a2 = vsub(ua[2], ua[0])
        b1 = vsub(ub[1], ub[0])
        b2 = vsub(ub[2], ub[0])
        fits = []
        for r in ROTATIONS:
            p0, p1, p2, s0, s1, s2 = r
            if (s0 * a1[p0] == b1[0] and s1 * a1[p1] == b1[1] and s2 * a1[p2] == b1[2]
                    and s0 * a2[p0] == b2[0] and s1 * a2[p1] == b2[1]
                    and s2 * a2[p2] == b2[2]):
                fits.append(r)
                if not (a1 == (0, 0, 0) or a2 == (0, 0, 0)) and cross(a1, a2) != (0, 0, 0):
                    break  # a non-degenerate triangle determines R uniquely
        if len(fits) > 1:
            diag["ambiguous_transitions"] += 1
        if fits:
            R = fits[0]
            residual = 0.0
        else:
            # float search for the best rotation, exact residual for the chosen one
            fa = [tet_uf[A][tet_index[A][p]] for p in f]
            fb = [tet_uf[B][tet_index[B][p]] for p in f]
            fa1, fa2 = vsub(fa[1], fa[0]), vsub(fa[2], fa[0])
            fb1, fb2 = vsub(fb[1], fb[0]), vsub(fb[2], fb[0])
            best = None
            for r in ROTATIONS:
                ra1, ra2 = rot_apply(r, fa1), rot_apply(r, fa2)
                res = max(abs(ra1[k] - fb1[k]) for k in range(3))
                res = max(res, max(abs(ra2[k] - fb2[k]) for k in range(3)))
                if best is None or res < best[0]:
                    best = (res, r)
            R = best[1]
            ra1, ra2 = rot_apply(R, a1), rot_apply(R, a2)
            residual = float(max(max(abs(ra1[k] - b1[k]) for k in range(3)),
                                 max(abs(ra2[k] - b2[k]) for k in range(3))))
            diag["inexact_transitions"] += 1
            if tol is None:
                failures.append((f, A, B, residual, R))
        if residual > max_residual:
            max_residual = residual
        trans[f] = (A, B, R)
        tr = vsub(ub[0], rot_apply(R, ua[0]))
        if R != IDENTITY or not (is_zero(tr[0]) and is_zero(tr[1]) and is_zero(tr[2])):
            nonidentity_transitions += 1
    if failures:
        f, A, B, residual, R = failures[0]
        raise NotSeamless(
            "map is not exactly seamless: no rotation maps the parameters of face "
            "(%d, %d, %d) in tet %d onto those in tet %d; smallest residual %r "
            "(%d interior face(s) fail in total; use --tolerance EPS to continue)"
            % (f[0], f[1], f[2], A, B, residual, len(failures)))

    def step_rot(f, cur):
        A, B, R = trans[f]
        if A == cur:
            return R
        return rot_inverse(R)

    def other_tet(f, cur):
        ts = face_tets[f]
        if len(ts) != 2:
            return None
        return ts[1] if ts[0] == cur else ts[0]

    # ---- edge stars, dihedral angles, singularity index, holonomy ------------------
    HALF_PI = math.pi / 2
    edge_index = {}
    edge_star = {}   # e -> (order of tets, faces between; start face, end face, closed)
    max_angle_dev = 0.0
    nonidentity_holonomy = 0
    for e, ts in edge_tets.items():
        a, b = e
        theta = 0.0
        for t in ts:
            idx = tet_index[t]
            ia, ib = idx[a], idx[b]
            ic, id_ = [i for i in range(4) if i != ia and i != ib]
            u = tet_uf[t]
            ev = vsub(u[ib], u[ia])
            cv = vsub(u[ic], u[ia])
            dv = vsub(u[id_], u[ia])
            n1 = cross(ev, cv)
            n2 = cross(ev, dv)
            ang = math.atan2(math.sqrt(dot(cross(n1, n2), cross(n1, n2))), dot(n1, n2))
            if tet_sign[t] < 0:
                ang = -ang
            theta += ang
        is_bnd = e in boundary_edges
        q = (theta - (math.pi if is_bnd else 2 * math.pi)) / HALF_PI
        k = int(round(q))
        max_angle_dev = max(max_angle_dev, abs(q - k))
        edge_index[e] = k

        # walk around the edge
        def edge_faces_of(t):
            vs = tet_v[t]
            others = [v for v in vs if v != a and v != b]
            return [tuple(sorted((a, b, o))) for o in others]

        start = None
        start_face = None
        if is_bnd:
            for t in ts:
                for f in edge_faces_of(t):
                    if f in boundary_face_set:
                        start, start_face = t, f
                        break
                if start is not None:
                    break
        else:
            start = ts[0]
            start_face = edge_faces_of(start)[0]
        order = [start]
        between = []
        end_face = None
        closed = False
        cur, fin = start, start_face
        ok = True
        for _ in range(len(ts) + 1):
            fs = edge_faces_of(cur)
            fout = fs[1] if fs[0] == fin else fs[0]
            if len(face_tets[fout]) == 1:
                end_face = fout
                break
            if len(face_tets[fout]) > 2:
                ok = False
                break
            nxt = other_tet(fout, cur)
            between.append(fout)
            if nxt == start:
                closed = True
                break
            order.append(nxt)
            cur, fin = nxt, fout
        else:
            ok = False
        if not ok or len(order) != len(ts) or (closed == is_bnd):
            diag["nonmanifold_edges"] += 1
            edge_star[e] = None
        else:
            edge_star[e] = (order, between, start_face, end_face, closed)

        if not is_bnd and edge_star[e] is not None:
            H = IDENTITY
            for i in range(len(order)):
                H = rot_compose(step_rot(between[i], order[i]), H)
            if H != IDENTITY:
                nonidentity_holonomy += 1
            # consistency checks: H fixes the edge vector; its angle class matches k
            t0 = order[0]
            idx = tet_index[t0]
            evx = vsub(tet_u[t0][idx[b]], tet_u[t0][idx[a]])
            if rot_apply(H, evx) != evx:
                diag["holonomy_not_about_edge_axis"] += 1
            tr = rot_trace(H)
            cls = 0 if tr == 3 else (2 if tr == -1 else 1)
            kc = k % 4
            kcls = 0 if kc == 0 else (2 if kc == 2 else 1)
            if cls != kcls:
                diag["holonomy_index_mismatch"] += 1

    singular = {e for e, k in edge_index.items() if k != 0}
    sing_counts = {"interior": defaultdict(int), "boundary": defaultdict(int)}
    for e in singular:
        sing_counts["boundary" if e in boundary_edges else "interior"][edge_index[e]] += 1

    # ---- singular nodes and curves ---------------------------------------------
    vert_sing = defaultdict(list)
    for e in singular:
        vert_sing[e[0]].append(e)
        vert_sing[e[1]].append(e)

    def sing_type(e):
        return (edge_index[e], e in boundary_edges)

    singular_nodes = 0
    sing_list = sorted(singular)
    sing_id = {e: i for i, e in enumerate(sing_list)}
    uf = UnionFind(len(sing_list))
    for v, es in vert_sing.items():
        is_node = len(es) != 2 or sing_type(es[0]) != sing_type(es[1])
        if is_node:
            singular_nodes += 1
        else:
            uf.union(sing_id[es[0]], sing_id[es[1]])
    singular_curves = uf.count() if sing_list else 0

    # ---- features -----------------------------------------------------------------
    expl_fv = set(data["fv"])
    expl_fe = {(min(a, b), max(a, b)) for a, b in data["fe"]}
    expl_ff = {tuple(sorted(f)) for f in data["ff"]}
    for v in expl_fv:
        if v < 0 or v >= n:
            diag["explicit_feature_vertex_out_of_range"] += 1
    for e in expl_fe:
        if e not in edge_tets:
            diag["explicit_feature_edges_not_in_mesh"] += 1
    for f in expl_ff:
        if f not in face_tets:
            diag["explicit_feature_faces_not_in_mesh"] += 1

    feature_faces = expl_ff | boundary_face_set
    edge_ffaces = defaultdict(list)
    for f in feature_faces:
        a, b, c = f
        edge_ffaces[(a, b)].append(f)
        edge_ffaces[(a, c)].append(f)
        edge_ffaces[(b, c)].append(f)

    def face_normal(t, f):
        u = face_param(t, f)
        return cross(vsub(u[1], u[0]), vsub(u[2], u[0]))

    def transport(order, between, i, j, step):
        """Rotation from chart of order[i] to chart of order[j] walking by step (+1/-1)
        around the edge; between[k] is the face between order[k] and order[k+1]."""
        R = IDENTITY
        nn = len(order)
        k = i
        while k != j:
            if step > 0:
                f = between[k]
                kn = (k + 1) % nn
            else:
                kn = (k - 1) % nn
                f = between[kn]
            R = rot_compose(step_rot(f, order[k]), R)
            k = kn
        return R

    sharp = {e for e in boundary_edges if edge_index[e] != 0}
    count_edges = {e for e, fs in edge_ffaces.items() if len(fs) not in (0, 2)}
    creases = set()
    for e, fs in edge_ffaces.items():
        if len(fs) != 2:
            continue
        st = edge_star.get(e)
        if st is None:
            if e in edge_tets:
                diag["crease_test_skipped_nonmanifold"] += 1
            else:
                diag["crease_test_skipped_not_in_mesh"] += 1
            continue
        order, between, start_face, end_face, closed = st
        # locate each feature face in the walk: position = index of a tet containing it
        pos = []
        for f in fs:
            p = None
            if not closed and f == start_face:
                p = 0
            elif not closed and f == end_face:
                p = len(order) - 1
            else:
                for k, g in enumerate(between):
                    if g == f:
                        p = k
                        break
            pos.append(p)
        if pos[0] is None or pos[1] is None:
            diag["crease_test_face_not_around_edge"] += 1
            continue
        n0 = face_normal(order[pos[0]], fs[0])
        n1 = face_normal(order[pos[1]], fs[1])
        ax0, ax1 = dominant_axis(n0), dominant_axis(n1)
        if ax0 is None or ax1 is None:
            diag["crease_test_degenerate_normal"] += 1
            creases.add(e)
            continue
        if closed:
            R = transport(order, between, pos[0], pos[1], +1)
        else:
            R = transport(order, between, pos[0], pos[1], +1 if pos[1] >= pos[0] else -1)
        different = rot_axis_image(R, ax0) != ax1
        if closed:
            R2 = transport(order, between, pos[0], pos[1], -1)
            different2 = rot_axis_image(R2, ax0) != ax1
            if different2 != different:
                diag["crease_test_path_dependent"] += 1
        if different:
            creases.add(e)

    feature_edges = expl_fe | sharp | count_edges | creases
    diag["sharp_edges"] = len(sharp)
    diag["crease_edges"] = len(creases)
    diag["feature_face_count_edges"] = len(count_edges)
    vert_fedges = defaultdict(list)
    for e in feature_edges:
        vert_fedges[e[0]].append(e)
        vert_fedges[e[1]].append(e)
    feature_vertices = set(expl_fv)
    for v, es in vert_fedges.items():
        if len(es) not in (0, 2):
            feature_vertices.add(v)

    # ---- feature curves -------------------------------------------------------------
    def edge_vec(t, e):
        idx = tet_index[t]
        return vsub(tet_u[t][idx[e[1]]], tet_u[t][idx[e[0]]])

    def star_transport(v, t_from, target):
        """BFS in the star of v (tets containing v, adjacent through faces containing v)
        from t_from to the first tet satisfying target(t); returns (t, R) or None."""
        seen = {t_from: IDENTITY}
        dq = deque([t_from])
        while dq:
            t = dq.popleft()
            R = seen[t]
            if target(t):
                return t, R
            vs = tet_v[t]
            for i in range(4):
                if vs[i] == v:
                    continue
                f = tuple(sorted(vs[:i] + vs[i + 1:]))
                if len(face_tets[f]) != 2:
                    continue
                t2 = other_tet(f, t)
                if t2 not in seen:
                    seen[t2] = rot_compose(step_rot(f, t), R)
                    dq.append(t2)
        return None

    fe_list = sorted(feature_edges)
    fe_id = {e: i for i, e in enumerate(fe_list)}
    uf = UnionFind(len(fe_list))
    for v, es in vert_fedges.items():
        if len(es) != 2 or v in feature_vertices:
            continue
        # (c) a singular edge at v that is not a feature edge
        if any(s not in feature_edges for s in vert_sing.get(v, ())):
            diag["feature_curve_breaks_singular"] += 1
            continue
        e1, e2 = es
        if e1 not in edge_tets or e2 not in edge_tets:
            diag["feature_curve_edge_not_in_mesh"] += 1
            continue
        other2 = e2[0] if e2[1] == v else e2[1]
        common = [t for t in edge_tets[e1] if other2 in tet_index[t]]
        if common:
            t = common[0]
            d1, d2 = edge_vec(t, e1), edge_vec(t, e2)
            ax1, ax2 = dominant_axis(d1), dominant_axis(d2)
        else:
            t1 = edge_tets[e1][0]
            diag["feature_curve_transported"] += 1
            res = star_transport(v, t1, lambda t: other2 in tet_index[t])
            if res is None:
                diag["feature_curve_no_common_chart"] += 1
                continue
            t2, R = res
            d1, d2 = edge_vec(t1, e1), edge_vec(t2, e2)
            ax1, ax2 = dominant_axis(d1), dominant_axis(d2)
            if ax1 is not None:
                ax1 = rot_axis_image(R, ax1)
        if ax1 is None or ax2 is None:
            diag["feature_curve_degenerate_edge"] += 1
            continue
        if ax1 == ax2:
            uf.union(fe_id[e1], fe_id[e2])
        else:
            diag["feature_curve_breaks_axis"] += 1
    feature_curves = uf.count() if fe_list else 0

    # ---- feature surfaces -------------------------------------------------------------
    ff_list = sorted(feature_faces)
    ff_id = {f: i for i, f in enumerate(ff_list)}
    uf = UnionFind(len(ff_list))
    for e, fs in edge_ffaces.items():
        if e in feature_edges or e in singular:
            continue
        for g in fs[1:]:
            uf.union(ff_id[fs[0]], ff_id[g])
    feature_surfaces = uf.count() if ff_list else 0

    # ---- alignment ---------------------------------------------------------------------
    def unaligned_edge(e):
        ts = edge_tets.get(e)
        if not ts:
            diag["alignment_edge_not_in_mesh"] += 1
            return False
        d = edge_vec(ts[0], e)
        return sum(0 if is_zero(x) else 1 for x in d) > 1

    unaligned_singular = sum(1 for e in singular if unaligned_edge(e))
    unaligned_fe = sum(1 for e in feature_edges if unaligned_edge(e))
    unaligned_ff = 0
    for f in feature_faces:
        ts = face_tets.get(f)
        if not ts:
            diag["alignment_face_not_in_mesh"] += 1
            continue
        u = face_param(ts[0], f)
        aligned = False
        for k in range(3):
            if is_zero(u[1][k] - u[0][k]) and is_zero(u[2][k] - u[0][k]) \
                    and is_zero(u[2][k] - u[1][k]):
                aligned = True
                break
        if not aligned:
            unaligned_ff += 1

    # ---- walls / blocks -----------------------------------------------------------------
    wall_set = {tuple(sorted(w)) for w in data["walls"]}
    for w in wall_set:
        if w not in face_tets:
            diag["wall_facets_not_in_mesh"] += 1
        elif len(face_tets[w]) == 1:
            diag["wall_facets_on_boundary"] += 1
    uf = UnionFind(m)
    for f, ts in face_tets.items():
        if len(ts) >= 2 and f not in wall_set:
            for t in ts[1:]:
                uf.union(ts[0], t)
    blocks = uf.count() if m else 0

    def counts_obj(d):
        return {str(k): d[k] for k in sorted(d) if d[k] != 0}

    result = {
        "vertices": n,
        "tets": m,
        "faces": len(face_tets),
        "edges": len(edge_tets),
        "boundary_faces": len(boundary_faces),
        "param_volume": float(param_volume),
        "param_volume_exact": "%d/%d" % (param_volume.numerator, param_volume.denominator),
        "wall_facets": len(wall_set),
        "blocks_from_walls": blocks,
        "nonidentity_transitions": nonidentity_transitions,
        "max_residual": max_residual,
        "singular_edges": {
            "interior": counts_obj(sing_counts["interior"]),
            "boundary": counts_obj(sing_counts["boundary"]),
        },
        "nonidentity_holonomy_edges": nonidentity_holonomy,
        "singular_nodes": singular_nodes,
        "singular_curves": singular_curves,
        "feature_vertices": len(feature_vertices),
        "feature_edges": len(feature_edges),
        "feature_faces": len(feature_faces),
        "explicit_feature_vertices": len(expl_fv),
        "explicit_feature_edges": len(expl_fe),
        "explicit_feature_faces": len(expl_ff),
        "feature_curves": feature_curves,
        "feature_surfaces": feature_surfaces,
        "unaligned_singular_edges": unaligned_singular,
        "unaligned_feature_edges": unaligned_fe,
        "unaligned_feature_faces": unaligned_ff,
    }
    diag["max_angle_rounding"] = max_angle_dev
    diag["has_wall_section"] = int(data["has_walls"])
    diag["has_feature_section"] = int(data["has_features"])
    result["diagnostics"] = {k: diag[k] for k in sorted(diag)}
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Independent reference checker for .hexex seamless maps.")
    ap.add_argument("file")
    ap.add_argument("--tolerance", metavar="EPS", default=None,
                    help="accept non-exact transitions (best rotation per face); a "
                         "quantity counts as zero when |x| <= EPS (parsed exactly)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    tol = None
    if args.tolerance is not None:
        try:
            tol = Fraction(args.tolerance)
        except (ValueError, ZeroDivisionError):
            ap.error("bad --tolerance value %r" % args.tolerance)
        if tol < 0:
            ap.error("--tolerance must be non-negative")
    try:
        data = parse_hexex(args.file)
        result = analyse(data, tol)
    except OSError as ex:
        print("hexex_reference: cannot read %s: %s" % (args.file, ex), file=sys.stderr)
        return 1
    except InputError as ex:
        print("hexex_reference: %s: malformed input: %s" % (args.file, ex), file=sys.stderr)
        return 1
    except NotSeamless as ex:
        print("hexex_reference: %s: %s" % (args.file, ex), file=sys.stderr)
        return 4
    if tol is not None:
        result["tolerance"] = float(tol)
        if result["max_residual"] > tol:
            print("hexex_reference: %s: warning: max_residual %r exceeds the tolerance %r"
                  % (args.file, result["max_residual"], float(tol)), file=sys.stderr)
    result["seconds"] = round(time.perf_counter() - t0, 3)
    json.dump(result, sys.stdout, indent=1, sort_keys=False)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
