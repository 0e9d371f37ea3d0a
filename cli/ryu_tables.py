#!/usr/bin/env python3
# ryu_tables.py: writes cli/ryu_tables.h, the powers of five of Ryu's
# shortest digits (cli/numfmt.c), with exact integer arithmetic:
#   python3 cli/ryu_tables.py > cli/ryu_tables.h
# Not part of the build: the header is committed; this is its provenance.
# pow5_inv[i] = floor(2^(bitlen(5^i) - 1 + 125) / 5^i) + 1, i = 0..341
# pow5[i]     = 5^i shifted to its top 125 bits,         i = 0..325
# Each entry is two 64-bit halves, the low one first.

def halves(v):
    return "{ 0x%016xu, 0x%016xu }" % (v & (2**64 - 1), v >> 64)

def main():
    print("""/*
 * ryu_tables.h: the powers of five of Ryu's shortest digits (numfmt.c;
 * included there only).  Written by cli/ryu_tables.py with exact integer
 * arithmetic (python3 cli/ryu_tables.py > cli/ryu_tables.h):
 *	pow5_inv[i] = floor(2^(bitlen(5^i) - 1 + 125) / 5^i) + 1
 *	pow5[i]     = 5^i shifted to its top 125 bits
 * each as two 64-bit halves, the low one first.
 */""")
    print("static const uint64_t pow5_inv[342][2] = {")
    rows = []
    for i in range(342):
        p = 5 ** i
        rows.append("\t" + halves((1 << (p.bit_length() - 1 + 125)) // p + 1))
    print("".join(r + ",\n" for r in rows), end="")
    print("};")
    print("/* the top 125 bits of 5^i, i = 0..325 */")
    print("static const uint64_t pow5[326][2] = {")
    rows = []
    for i in range(326):
        p = 5 ** i
        b = p.bit_length()
        rows.append("\t" + halves(p >> (b - 125) if b >= 125 else p << (125 - b)))
    print("".join(r + ",\n" for r in rows), end="")
    print("};")

main()
