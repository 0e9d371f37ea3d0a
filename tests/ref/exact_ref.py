#!/usr/bin/env python3
"""exact_ref.py: the exact values of a sphere exercise, computed
independently of raycalc with sympy, written in raycalc's canonical
strings (cli/exact.h), to derive the expectations of tests/cli/exact.t
(section 9).  Not run by tests/run.sh.

usage: exact_ref.py [--check RAYCALC] o=X,Y,Z d=X,Y,Z [c=X,Y,Z] [r=R]

Numbers are read as typed (sympy.Rational of the decimal string: 0.1 is
1/10, 1e-323 is 1/10^323).  a = d.d, b = 2 d.(o - c), c' = |o - c|^2 - r^2,
disc = b^2 - 4 a c', t = (-b -+ sqrt(disc))/(2 a), p = o + t d; sympy
simplifies the square root itself.  Prints one "key = string" line each.
With --check, runs RAYCALC --exact --json on the exercise, and compares
every exact string of its output with these, both as strings and, after
sympify, as values (the difference expands to 0); exit 1 on a mismatch.
"""
import json
import subprocess
import sys

import sympy
from sympy import Rational, sqrt, expand, Integer


def vec(s, n=3):
    return [Rational(x) for x in s.split(',')][:n]


def canon(e):
    """raycalc's canonical string of a + b*sqrt(k), from sympy's form."""
    e = expand(e)
    parts = e.as_coefficients_dict()
    a = Rational(parts.get(Integer(1), 0))
    rad = [k for k in parts if k != 1]
    assert len(rad) <= 1, e
    if not rad:
        return str(a) if a.q != 1 else str(a.p)
    k = rad[0]
    b = Rational(parts[k])
    assert k.is_Pow and k.exp == Rational(1, 2), k
    k = int(k.base)

    def term(c):
        c = abs(c)
        return ('' if c == 1 else '%d*' % c) + 'sqrt(%d)' % k
    if a == 0:
        s = ('-' if b < 0 else '') + term(b.p)
        return s + ('' if b.q == 1 else '/%d' % b.q)
    den = sympy.ilcm(a.q, b.q)
    pa, pb = int(a * den), int(b * den)
    s = '%d%s%s' % (pa, '-' if pb < 0 else '+', term(pb))
    return s if den == 1 else '(%s)/%d' % (s, den)


def sphere(args):
    p = dict(w.split('=', 1) for w in args)
    o, d = vec(p['o']), vec(p['d'])
    c = vec(p.get('c', '0,0,0'))
    r = Rational(p.get('r', '1'))
    f = [o[i] - c[i] for i in range(3)]
    a = sum(x * x for x in d)
    b = 2 * sum(d[i] * f[i] for i in range(3))
    cc = sum(x * x for x in f) - r * r
    disc = b * b - 4 * a * cc
    out = [('a', a), ('b', b), ('c', cc), ('discriminant', disc)]
    if disc > 0:
        s = sqrt(disc)
        for i, t in enumerate(((-b - s) / (2 * a), (-b + s) / (2 * a))):
            out.append(('t%d' % (i + 1), t))
            for j in range(3):
                out.append(('p%d[%d]' % (i + 1, j), o[j] + t * d[j]))
    return out


def main():
    argv = sys.argv[1:]
    check = None
    if argv[:1] == ['--check']:
        check, argv = argv[1], argv[2:]
    vals = sphere(argv)
    if check is None:
        for k, v in vals:
            print('%s = %s' % (k, canon(v)))
        return 0
    js = json.loads(subprocess.run([check, '--exact', '--json', 'sphere'] +
                                   argv, check=True, capture_output=True,
                                   text=True).stdout)
    got = dict((k, js['steps']['exact'][k]) for k in
               ('a', 'b', 'c', 'discriminant'))
    for i, h in enumerate(js['hits']):
        got['t%d' % (i + 1)] = h['t_exact']
        for j in range(3):
            got['p%d[%d]' % (i + 1, j)] = h['point_exact'][j]
    bad = 0
    for k, v in vals:
        same_str = got.get(k) == canon(v)
        same_val = k in got and expand(sympy.sympify(got[k]) - v) == 0
        if not (same_str and same_val):
            bad += 1
            print('MISMATCH %s: raycalc %s, sympy %s' % (k, got.get(k),
                                                         canon(v)))
    print('%d values, %d mismatches' % (len(vals), bad))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
