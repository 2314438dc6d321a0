#!/usr/bin/env python3
"""An independent reference implementation of the paper's construction (Farouki, Giannelli,
Sestini 2011, sections 4-6), in mpmath at 120 digits, for cross-checking rmdf.

It shares no code and no formula choice with rmdf beyond the paper: beta is found by a
root search on the unsquared (51) itself (a scan of arg z(beta) - eta over [0, pi) or
[-pi, 0), then mpmath's findroot), not by rmdf's closed form; the standard frame is built
from the data by Gram-Schmidt; lambda (33), mu (34) and the least k of (46) follow the paper.

usage: rmdf_reference.py SEGMENT.json   prints {"solutions": [{"branch", "beta", "mu", "k"}],
                                          "admissible": {"A": bool, "B": bool}} as JSON
"""
import json
import sys
from fractions import Fraction

from mpmath import mp, mpf, mpc, sqrt, arg, sin, cos, pi, findroot, floor

mp.dps = 120


def value(text):
    # the segment files of the tests hold rationals "p/q", integers or decimals
    return mpf(Fraction(str(text)).numerator) / mpf(Fraction(str(text)).denominator)


def vec(v):
    return [value(x) for x in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def scale(s, a):
    return [s * x for x in a]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def unit(a):
    return scale(1 / sqrt(dot(a, a)), a)


def frame(p, u):
    o = unit(p)
    uu = unit(add(u, scale(-dot(u, o), o)))
    return o, uu, cross(o, uu)


def reference(seg):
    oi, ui, vi = frame(vec(seg["p_i"]), vec(seg["u_i"]))
    of, uf, vf = frame(vec(seg["p_f"]), vec(seg["u_f"]))
    t = vec(seg["t_i"])
    di, df = sqrt(dot(vec(seg["p_i"]), vec(seg["p_i"]))), sqrt(dot(vec(seg["p_f"]), vec(seg["p_f"])))
    # step 1: the rotation taking (o_i, u_i, v_i) to (i, -j, -k): x -> (x.o_i, -x.u_i, -x.v_i)
    to_std = lambda x: [dot(x, oi), -dot(x, ui), -dot(x, vi)]
    of, uf, vf, t = to_std(of), to_std(uf), to_std(vf), to_std(t)
    i = [mpf(1), mpf(0), mpf(0)]
    j, k = [mpf(0), mpf(1), mpf(0)], [mpf(0), mpf(0), mpf(1)]
    # (3), (15)
    tn = sqrt(dot(t, t))
    s_i = t[0] / tn
    perp = [mpf(0), t[1] / tn, t[2] / tn]
    c_i = sqrt(dot(perp, perp))
    f_i = scale(1 / c_i, perp)
    g_i = cross(i, f_i)
    # (19), (38), (39), (40)
    n2 = unit(add(of, i))
    j2 = add(scale(2 * dot(j, n2), n2), scale(-1, j))
    k2 = add(scale(2 * dot(k, n2), n2), scale(-1, k))
    delta = dot(i, n2)
    # (49): eta_A in [0, pi)
    eta = mp.atan2(-dot(j2, vf), dot(k2, vf)) / 2
    if eta < 0:
        eta += pi
    out = {"solutions": [], "admissible": {}}
    for label, eta_b, lo, hi in (("A", eta, mpf(0), pi), ("B", eta - pi, -pi, mpf(0))):
        def F(b):
            z = mpc(delta * sqrt(1 - delta ** 2 * sin(b) ** 2) + cos(b), (1 - delta ** 2) * sin(b))
            d = arg(z) - eta_b
            while d > pi:
                d -= 2 * pi
            while d <= -pi:
                d += 2 * pi
            return d
        # scan for the sign change of F (continuous away from its jumps of 2 pi), then refine
        n = 600
        grid = [lo + (hi - lo) * m / n for m in range(n + 1)]
        best = min(grid, key=lambda b: abs(F(b)))
        beta = best
        for a, b in zip(grid, grid[1:]):
            fa, fb = F(a), F(b)
            if fa == 0:
                beta = a
                break
            if fa * fb < 0 and abs(fa - fb) < 1:
                beta = findroot(F, (a, b), solver="anderson")
                break
        w = add(scale(cos(beta), n2), scale(sin(beta), cross(n2, i)))
        admissible = dot(w, f_i) > 0  # (35)
        out["admissible"][label] = bool(admissible)
        out.setdefault("w_dot_f", {})[label] = mp.nstr(dot(w, f_i), 10)
        if not admissible:
            continue
        # (24), (26), (33), (34)
        wn = sqrt(dot(w, w))
        n1 = unit(add(w, scale(wn, i)))
        w1, w2 = scale(sqrt(wn), n1), scale(sqrt(wn), cross(n1, i))
        w1i, w2g, w1g = w1[0], dot(w2, g_i), dot(w1, g_i)
        lam = ((w1g ** 2 + w2g ** 2) / (w1i ** 2 * w2g ** 2)) ** 2
        mu = 4 * dot(cross(w1, w2), i) / (w1i * w2g)
        # (46): the least k >= 2 with rho_1 = d_i (1 + mu s_i / (k c_i)) > 0
        q = -mu * s_i / c_i
        kk = max(2, int(floor(q)) + 1)
        out["solutions"].append({"branch": label, "beta": mp.nstr(beta, 40), "mu": mp.nstr(mu, 40),
                                 "lambda": mp.nstr(lam, 40), "k": str(kk)})
    return out


if __name__ == "__main__":
    print(json.dumps(reference(json.load(open(sys.argv[1])))))
