#!/usr/bin/env python3
"""xround_table.py: the expected roundings of tests/test_xround.c, computed
independently of raycalc: rationals with fractions.Fraction (float() of a
Fraction is correctly rounded, ties to even; the digit roundings in exact
integer arithmetic), surds a + b*sqrt(k) with decimal at 400 digits (an
irrational is never a tie, and 400 digits leave hundreds to spare after
the cancellations below).  Writes tests/xround_cases.h:

	python3 tests/xround_table.py > tests/xround_cases.h
"""
import random
from decimal import Decimal, getcontext, Context, ROUND_HALF_EVEN
from fractions import Fraction as F

getcontext().prec = 400


def layout(neg, digs, e10):
    """num_format's layout (cli/num.h) of the digit string digs, leading
    digit at 10^e10, trailing zeros already dropped."""
    n = len(digs)
    s = "-" if neg else ""
    if -6 <= e10 <= 20:
        if e10 >= n - 1:
            return s + digs + "0" * (e10 - (n - 1))
        if e10 >= 0:
            return s + digs[:e10 + 1] + "." + digs[e10 + 1:]
        return s + "0." + "0" * (-e10 - 1) + digs
    m = digs[0] + ("." + digs[1:] if n > 1 else "")
    return s + m + "e" + str(e10)


def rat_digits(v, n):
    """|v| (a nonzero Fraction) rounded half to even to n significant
    digits: (digit string, exponent of the first digit)."""
    a = abs(v)
    e = 0
    while F(10) ** e > a:
        e -= 1
    while F(10) ** (e + 1) <= a:
        e += 1
    q = a / F(10) ** (e - n + 1)
    m = q.numerator // q.denominator
    r = q - m
    if r > F(1, 2) or (r == F(1, 2) and m % 2 == 1):
        m += 1
    if m == 10 ** n:
        m //= 10
        e += 1
    return str(m).rstrip("0") or "0", e


def dec_digits(v, n):
    """The same for a Decimal that is not a tie (a surd)."""
    c = Context(prec=n, rounding=ROUND_HALF_EVEN)
    r = c.plus(abs(v))
    sign, digs, exp = r.as_tuple()
    s = "".join(map(str, digs))
    e10 = exp + len(s) - 1
    return s.rstrip("0") or "0", e10


def hexd(x):
    if x == float("inf"):
        return "INFINITY"
    if x == float("-inf"):
        return "-INFINITY"
    return x.hex()


def rat_double(v):
    try:
        return float(v)
    except OverflowError:
        return float("inf") if v > 0 else float("-inf")


def cases():
    out = []
    # (a, b, k, digits): v = a + b*sqrt(k), k = 0 for a rational
    rats = [F(1, 3), F(2, 3), F(1, 10), F(68, 25), F(305), F(1, 5), F(4, 5),
            F(-7, 3), F(1, 8), F(3, 8), F(5, 8), F(95, 100), F(1, 4),
            F(35, 100), F(19, 2), F(199, 2), F(10 ** 25, 3), F(1, 3 * 10 ** 7),
            F(1, 2 ** 1074), F(3, 2 ** 1076), F(1, 2 ** 1076), F(1, 2 ** 1075),
            F(3, 2 ** 1075), F(2 ** 1024), F(2 ** 1024 - 2 ** 970),
            F(2 ** 1024 - 2 ** 970 - 1), F(-(2 ** 1024)), F(2067, 1250),
            F(1, 7 * 10 ** 300), F(123456789, 1000), F(-1, 10 ** 6),
            F(1, 10 ** 7), F(10 ** 21), F(10 ** 21 - 1),
            # ties between doubles at 2^53, and just off them
            F(2 ** 53 + 1), F(2 ** 53 + 3), F(-(2 ** 53 + 1)),
            F(2 ** 53 + 1, 2 ** 60), F(2 ** 54 + 2 ** 54 * 2 + 1, 2 ** 54),
            F(10 ** 40 * (2 ** 53 + 1) + 1, 10 ** 40),
            F(10 ** 40 * (2 ** 53 + 1) - 1, 10 ** 40)]
    for v in rats:
        for d in (0, 1, 2, 3, 15, 16, 17):
            out.append((v, F(0), 0, d))
    rnd = random.Random(13)
    for _ in range(300):
        p = rnd.randrange(-10 ** rnd.randrange(1, 30), 10 ** rnd.randrange(1, 30))
        q = rnd.randrange(1, 10 ** rnd.randrange(1, 30))
        if p == 0:
            p = 1
        out.append((F(p, q), F(0), 0, rnd.choice((0, 0, 1, 2, 5, 16, 17))))
    surds = [(F(5), F(-1), 6), (F(-1, 2), F(1, 2), 3), (F(0), F(1, 2), 2),
             (F(5 * 10 ** 300), F(-(10 ** 300)), 11),
             (F(5 * 10 ** 300), F(10 ** 300), 11),
             # (1e9+1) - sqrt((1e9+1)^2 - 1) ~ 5e-10: cancels 18 digits
             (F(10 ** 9 + 1), F(-1), (10 ** 9 + 1) ** 2 - 1),
             (F(-(10 ** 9 + 1)), F(1), (10 ** 9 + 1) ** 2 - 1),
             # 10^30 - sqrt(10^60 - 7): cancels 60 digits
             (F(10 ** 30), F(-1), 10 ** 60 - 7),
             (F(0), F(1, 10 ** 320), 2), (F(0), F(-3, 10 ** 323), 5),
             (F(0), F(10 ** 300), 10 ** 20 + 7),
             (F(1, 3), F(2, 7), 10 ** 50 + 151), (F(7, 2), F(-1, 2), 13)]
    for a, b, k in surds:
        for d in (0, 1, 3, 16, 17):
            out.append((a, b, k, d))
    for _ in range(300):
        a = F(rnd.randrange(-10 ** 12, 10 ** 12), rnd.randrange(1, 10 ** 6))
        b = F(rnd.randrange(-10 ** 6, 10 ** 6) or 1, rnd.randrange(1, 10 ** 4))
        k = rnd.randrange(2, 10 ** rnd.randrange(2, 40))
        r = int(Decimal(k).sqrt())
        if r * r == k:
            k += 1
        out.append((a, b, k, rnd.choice((0, 0, 1, 2, 7, 16, 17))))
    return out


def expect(a, b, k, d):
    if k == 0:
        x = rat_double(a)
        if d == 0 or x == 0 or x in (float("inf"), float("-inf")):
            return x, ""
        digs, e10 = rat_digits(a, min(d, 17))
        return x, layout(a < 0, digs, e10)
    v = (Decimal(a.numerator) / Decimal(a.denominator) +
         Decimal(b.numerator) / Decimal(b.denominator) * Decimal(k).sqrt())
    x = float(v)
    if d == 0 or x == 0 or x in (float("inf"), float("-inf")):
        return x, ""
    digs, e10 = dec_digits(v, min(d, 17))
    return x, layout(v < 0, digs, e10)


def main():
    print("/* tests/xround_cases.h: written by tests/xround_table.py; do not edit. */")
    print("/* a_num, a_den, b_num, b_den, k (\"0\": a rational), digits,")
    print("   the double nearest, the --digits string (\"\" for digits 0) */")
    for a, b, k, d in cases():
        x, s = expect(a, b, k, d)
        print('{ "%d", "%d", "%d", "%d", "%d", %d, %s, "%s" },' % (
            a.numerator, a.denominator, b.numerator, b.denominator, k, d,
            hexd(x), s))


main()
