#!/usr/bin/env python3
"""Exact 3D/2D barycentric steps (den, num2, num3, N, dist) of
rc_barycentric on given doubles, in rationals (fractions), each rounded
to the nearest double: the expectations of tests/test_lib.c bary-5."""
from fractions import Fraction as F
from math import isqrt

def cross(a, b):
    return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]

def dot(a, b):
    return sum(x*y for x, y in zip(a, b))

def rnd(q):
    """Fraction -> nearest double (int / int rounds correctly, subnormals
    included), +-inf beyond the range"""
    try:
        return float(q)
    except OverflowError:
        return float("inf") if q > 0 else float("-inf")

def rnd_sqrt_quot(n, d):
    """nearest double to n / sqrt(d), d > 0: sqrt to 300 bits past the
    top, truncated (a tie within 2^-240 would be needed to misround)."""
    if n == 0:
        return 0.0
    x = n * n / d
    k = 300 - (x.numerator.bit_length() - x.denominator.bit_length()) // 2
    s = isqrt(int(x * F(4)**k))          # floor(sqrt(x) 2^k)
    return (1.0 if n > 0 else -1.0) * rnd(s / F(2)**k)

def steps(A, B, C, P, dim):
    A, B, C, P = ([F(v) for v in X] for X in (A, B, C, P))
    if dim == 2:
        for X in (A, B, C, P):
            X[2] = F(0)
    ab = [b - a for a, b in zip(A, B)]
    ac = [c - a for a, c in zip(A, C)]
    ap = [p - a for a, p in zip(A, P)]
    if dim == 2:
        det = lambda u, v: u[0]*v[1] - u[1]*v[0]
        d, n2, n3 = det(ac, ab), det(ac, ap), det(ap, ab)
        return dict(den=rnd(d), num2=rnd(n2), num3=rnd(n3),
                    lam=[rnd(1 - n2 / d - n3 / d), rnd(n2 / d), rnd(n3 / d)])
    N = cross(ab, ac)
    nn = dot(N, N)
    n2, n3 = dot(cross(ap, ac), N), dot(cross(ab, ap), N)
    return dict(den=rnd(nn), num2=rnd(n2), num3=rnd(n3),
                N=[rnd(v) for v in N], dist=rnd_sqrt_quot(dot(ap, N), nn),
                lam=[rnd(1 - n2 / nn - n3 / nn), rnd(n2 / nn), rnd(n3 / nn)])

CASES = [
    ("reproducer (fuzz_exact)",
     (1.8249762474126415e+193, 1.760951628935741e+147, -0.0),
     (-2.86609015216277e+115, 8.0008720162997545e+103, 8.1135237511773831e+84),
     (1.1062165480774097e+42, 2.7405328281274088e+110, 7.2912585412659267e+90),
     (8.5431003512218501e+192, 0.0, -2.4341210877595394e+193), 3),
    ("far A, small B and C: N_z cancels 1e380 to 1e200",
     (1e200, 1e180, 0.0), (1.0, 2.0, 3.0), (-3.0, 1.0, 2.0),
     (0.5, 0.25, 1e190), 3),
    ("subnormal beside 2^1023 (halving drops the odd bit)",
     (2.0**1023, 0.0, 0.0), (0.0, 2.0**-1074, 0.0), (0.0, 0.0, 1.0),
     (1.0, 1.0, 1.0), 3),
    ("far A, 1e100: N_z cancels 1e180 to 1e100, den finite",
     (1e100, 1e80, 0.0), (1.0, 2.0, 3.0), (-3.0, 1.0, 2.0),
     (0.5, 0.25, 1e90), 3),
    ("mixed 1e-300 and 1e150",
     (1e150, 1e-300, 3e-310), (-1e-300, 1e150, 5e-324),
     (7e-301, -2e-300, 1e150), (1e-300, 1e-300, 1e-300), 3),
    ("tiny: N cancels 1e-310 to subnormal",
     (1e-150, 1e-160, 0.0), (1e-170, 2e-170, 3e-170),
     (-3e-170, 1e-170, 2e-170), (1e-171, 0.0, 1e-165), 3),
    ("2D: far A, den cancels 1e380 to 1e200",
     (1e200, 1e180, 0.0), (1.0, 2.0, 0.0), (-3.0, 1.0, 0.0),
     (0.5, 0.25, 0.0), 2),
]

def show():
    for name, A, B, C, P, dim in CASES:
        print(name, A, B, C, P, dim)
        for k, v in steps(A, B, C, P, dim).items():
            print("   ", k, [x.hex() for x in v] if isinstance(v, list) else v.hex(),
                  [repr(x) for x in v] if isinstance(v, list) else repr(v))

def c_rows():
    """The rows of tests/test_lib.c bary-5, as C initializers."""
    h = lambda x: ("INFINITY" if x > 0 else "-INFINITY") if x in (
        float("inf"), float("-inf")) else x.hex()
    v = lambda X: "{" + ", ".join(h(float(x)) for x in X) + "}"
    for name, A, B, C, P, dim in CASES:
        s = steps(A, B, C, P, dim)
        print('\t{ "%s",\n\t  %s,\n\t  %s,\n\t  %s,\n\t  %s, %d,\n'
              '\t  %s,\n\t  %s, %s, %s,\n\t  %s, %s },' % (
                  name, v(A), v(B), v(C), v(P), dim, v(s["lam"]), h(s["den"]),
                  h(s["num2"]), h(s["num3"]), v(s.get("N", (0, 0, 0))),
                  h(s.get("dist", 0.0))))

if __name__ == "__main__":
    import sys
    c_rows() if sys.argv[1:] == ["c"] else show()
