#!/usr/bin/env python3
"""Independent symbolic reference for crossdyn's inverse dynamics of spatial arms.

Derives the Euler-Lagrange equations of an N-link cuboid arm whose joints turn
about arbitrary unit axes, with sympy, from nothing but the contract's
definitions ("Spatial arms"):

    R_0 = I, R_i = R_{i-1} Rot(k_i, q_i);  p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0);
    c_i = p_i + R_i (a_i/2, 0, 0);  I_i = R_i diag(Ixx, Iyy, Izz) R_i^T;
    T = sum 1/2 m_i |dc_i/dt|^2 + 1/2 w_i^T I_i w_i,  U = -sum m_i g.c_i,

with the angular velocity read off the rotation itself, [w_i]x = dR_i/dt R_i^T
(not from joint axes, as crossdyn's Jacobians do), and
tau_i = d/dt dL/dqd_i - dL/dq_i + d_i qd_i. Each arm's numbers (axes included)
are substituted before differentiating, the joint angles and rates stay
symbolic; tau, the mass matrix M (tau's coefficients of qdd), the velocity
terms h = C qd, G = dU/dq, T and U are evaluated with mpmath at 50 and 70
digits, from the exact binary values of the doubles, and must agree to 1e-40
before 30 significant digits are written.

Inputs are written as the exact decimal expansions of the doubles (Python's
float -> Decimal), so C++ (strtod) reads back exactly the binary values sympy
evaluated: an extended-precision C++ model can be compared digit for digit.

Writes tests/data/sympy_spatial_reference.csv, read by
tests/analytic/test_sympy_spatial_reference.cpp. Regenerate with (Debian's python3-sympy):
    /usr/bin/python3 tools/sympy_spatial_reference.py > tests/data/sympy_spatial_reference.csv
The output is deterministic for a given sympy/mpmath version.
"""
import math
import random
import sys
from decimal import Decimal

import mpmath
import sympy as sp
from sympy.polys.domains import RealField

SEED = 20270315
ROWS_PER_N = 6
LINK_COUNTS = (1, 2, 3, 4)
WORK_DPS = 50  # mpmath digits for the evaluation
CHECK_DPS = 70  # a second evaluation; the two must agree to 1e-40 relative
PARAM_DPS = 80  # digits of the numeric parameters inside the symbolic expressions
OUTPUTS = ("tau", "M", "h", "G", "T", "U")  # in this order after the inputs of a row


def exact(x):
    """The exact decimal expansion of a double (reads back to the same double)."""
    return str(Decimal(x))


def random_axis(rng):
    """x, y, z exactly, or an oblique unit vector (normalised in double), 1/4 each."""
    kind = rng.randrange(4)
    if kind < 3:
        k = [0.0, 0.0, 0.0]
        k[kind] = 1.0
        return k
    v = [rng.gauss(0.0, 1.0) for _ in range(3)]
    r = math.sqrt(sum(c * c for c in v))
    return [c / r for c in v]


def equations(arm, n):
    """tau_i, M_ij = d tau_i / d qdd_j, G_i = dU/dq_i, T and U for one arm with
    numeric parameters, as polynomials.

    Positions and rotations are polynomials in c_i = cos q_i, s_i = sin q_i
    (sympy Poly over 80-digit reals, generators c, s, qd, qdd), differentiated
    with d/dq_i = -s_i d/dc_i + c_i d/ds_i.
    """
    c = sp.symbols(f"c1:{n+1}")
    s = sp.symbols(f"s1:{n+1}")
    qd = sp.symbols(f"qd1:{n+1}")
    qdd = sp.symbols(f"qdd1:{n+1}")
    gens = c + s + qd + qdd
    field = RealField(dps=PARAM_DPS)

    def P(x):
        return sp.Poly(x, *gens, domain=field)

    def num(x):
        return P(sp.Float(exact(x), PARAM_DPS))

    def dq(p, j):  # partial derivative with respect to q_j
        return -P(s[j]) * p.diff(c[j]) + P(c[j]) * p.diff(s[j])

    def rate(p):  # d/dt along qd
        out = P(0)
        for j in range(n):
            out += dq(p, j) * P(qd[j])
        return out

    def matmul(A, B):
        return [[sum((A[r][k] * B[k][col] for k in range(3)), P(0)) for col in range(3)] for r in range(3)]

    zero, one = P(0), P(1)
    g = [num(x) for x in arm["gravity"]]
    R = [[one if r == col else zero for col in range(3)] for r in range(3)]
    joint = [zero, zero, zero]
    T = P(0)
    U = P(0)
    for i in range(n):
        link = arm["links"][i]
        a, w, h, m = (num(link[key]) for key in ("length", "width", "height", "mass"))
        # The direction of the double triple, scaled to length 1 (80 digits).
        with mpmath.workdps(PARAM_DPS + 10):
            kv = [mpmath.mpf(x) for x in link["axis"]]
            norm = mpmath.sqrt(sum(x * x for x in kv))
            k = [P(sp.Float(mpmath.nstr(x / norm, PARAM_DPS + 5), PARAM_DPS)) for x in kv]
        # Rodrigues: Rot(k, q) = I + sin q [k]x + (1 - cos q) [k]x^2.
        K = [[zero, -k[2], k[1]], [k[2], zero, -k[0]], [-k[1], k[0], zero]]
        K2 = matmul(K, K)
        rot = [[(one if r == col else zero) + P(s[i]) * K[r][col] + (one - P(c[i])) * K2[r][col] for col in range(3)]
               for r in range(3)]
        R = matmul(R, rot)
        along = [R[r][0] for r in range(3)]
        com = [joint[r] + a * along[r] * P(sp.Rational(1, 2)) for r in range(3)]
        v = [rate(x) for x in com]
        Rdot = [[rate(R[r][col]) for col in range(3)] for r in range(3)]
        # A material point at r (link frame, from the centre) moves at
        # dc/dt + dR/dt r, so T_i = 1/2 m |dc/dt|^2 + 1/2 sum_k J_k |dR/dt e_k|^2
        # with J = diag(a^2, w^2, h^2) m/12, the cuboid's second moments about
        # its centre (equal to 1/2 w^T I w, I = tr(J) 1 - J).
        J = [m * a * a, m * w * w, m * h * h]
        half = P(sp.Rational(1, 2))
        T += half * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        for col in range(3):
            T += half * J[col] * P(sp.Rational(1, 12)) * sum((Rdot[r][col] * Rdot[r][col] for r in range(3)), P(0))
        U -= m * (g[0] * com[0] + g[1] * com[1] + g[2] * com[2])
        joint = [joint[r] + a * along[r] for r in range(3)]
    L = T - U
    taus = []
    for i in range(n):
        p = L.diff(qd[i])
        dp = rate(p)
        for j in range(n):
            dp += p.diff(qd[j]) * P(qdd[j])
        taus.append(dp - dq(L, i) + num(arm["links"][i]["damping"]) * P(qd[i]))
    # tau is linear in qdd: its coefficients are M, row-major.
    mass = [taus[i].diff(qdd[j]) for i in range(n) for j in range(n)]
    gravity = [dq(U, i) for i in range(n)]
    return {"tau": taus, "M": mass, "G": gravity, "T": [T], "U": [U]}


def evaluate(taus, q, qd, qdd, dps):
    """Polynomials at one state, in mpmath at `dps` digits, from the exact
    binary values of the doubles q, qd, qdd."""
    with mpmath.workdps(dps):
        x = [mpmath.cos(mpmath.mpf(v)) for v in q] + [mpmath.sin(mpmath.mpf(v)) for v in q]
        x += [mpmath.mpf(v) for v in qd] + [mpmath.mpf(v) for v in qdd]
        out = []
        for tau in taus:
            total = mpmath.mpf(0)
            for monom, coeff in tau.terms():
                term = mpmath.mpf(tau.domain.to_sympy(coeff))
                for value, power in zip(x, monom):
                    if power:
                        term *= value**power
                total += term
            out.append(total)
        return out


def main():
    rng = random.Random(SEED)
    out = sys.stdout
    out.write(
        "# generated by tools/sympy_spatial_reference.py (seed %d, sympy %s, mpmath %s); do not edit\n"
        % (SEED, sp.__version__, mpmath.__version__)
    )
    out.write(
        "# n, then per link: length,width,height,mass,damping,kx,ky,kz; gx,gy,gz; q; qd; qdd (n-vectors); "
        "then tau (n), M (n*n, row-major), h = C qd (n), G (n), T, U; inputs are exact decimal "
        "expansions of doubles, outputs have 30 significant digits\n"
    )
    worst_check = 0.0
    for n in LINK_COUNTS:
        for _ in range(ROWS_PER_N):
            links = []
            for _ in range(n):
                links.append(
                    {
                        "length": rng.uniform(0.2, 1.5),
                        "width": rng.uniform(0.02, 0.3),
                        "height": rng.uniform(0.02, 0.3),
                        "mass": rng.uniform(0.3, 5.0),
                        "damping": rng.choice([0.0, rng.uniform(0.0, 2.0)]),
                        "axis": random_axis(rng),
                    }
                )
            arm = {"links": links, "gravity": [rng.uniform(-12, 12) for _ in range(3)]}
            q = [rng.uniform(-3.1, 3.1) for _ in range(n)]
            qd = [rng.uniform(-4, 4) for _ in range(n)]
            qdd = [rng.uniform(-10, 10) for _ in range(n)]
            polys = equations(arm, n)
            damping = [link["damping"] for link in links]

            def values_at(dps):
                """tau, M, h = C qd (tau at qdd = 0 less G and D qd), G, T, U."""
                v = {key: evaluate(p, q, qd, qdd, dps) for key, p in polys.items()}
                with mpmath.workdps(dps):
                    at_rest = evaluate(polys["tau"], q, qd, [0.0] * n, dps)
                    v["h"] = [at_rest[i] - v["G"][i] - mpmath.mpf(damping[i]) * mpmath.mpf(qd[i]) for i in range(n)]
                return v

            work, check = values_at(WORK_DPS), values_at(CHECK_DPS)
            with mpmath.workdps(CHECK_DPS):
                for key in OUTPUTS:
                    scale = max(abs(x) for x in check[key]) + 1
                    diff = max(abs(x - y) for x, y in zip(work[key], check[key])) / scale
                    worst_check = max(worst_check, float(diff))
                    if diff > mpmath.mpf("1e-40"):
                        raise SystemExit(
                            "evaluation of %s not converged: %s relative between %d and %d digits"
                            % (key, diff, WORK_DPS, CHECK_DPS)
                        )
            values = q + qd + qdd
            row = [str(n)]
            for link in links:
                row += [exact(link[key]) for key in ("length", "width", "height", "mass", "damping")]
                row += [exact(c) for c in link["axis"]]
            row += [exact(c) for c in arm["gravity"]]
            row += [exact(x) for x in values]
            for key in OUTPUTS:
                row += [mpmath.nstr(x, 30, strip_zeros=False) for x in work[key]]
            out.write(",".join(row) + "\n")
            out.flush()
        sys.stderr.write("%d links done\n" % n)
    sys.stderr.write("worst relative difference between %d- and %d-digit evaluations: %.3g\n" % (WORK_DPS, CHECK_DPS, worst_check))


if __name__ == "__main__":
    main()
