#!/usr/bin/env python3
# lemire_tables.py: writes cli/lemire_tables.h, the 128-bit powers of ten
# of the Eisel-Lemire decimal reader (cli/num.c), with exact integer
# arithmetic:
#   python3 cli/lemire_tables.py > cli/lemire_tables.h
# Not part of the build: the header is committed; this is its provenance.
# For q in [-342, 308], the top 128 bits of 5^q normalized so that bit 127
# is set: 5^q itself truncated for q >= 0; for q < 0, floor(2^b / 5^-q)
# + 1 with b the bit length z of 5^-q plus 127 (q >= -27, where the
# quotient is exact to the last bit) or 2z + 128 then truncated to 128
# bits (Lemire 2021, "Number parsing at a gigabyte per second", sec. 5).
# Each entry is the high 64 bits, then the low 64 bits.

def power(q):
    if q >= 0:
        p = 5 ** q
        while p < (1 << 127):
            p *= 2
        while p >= (1 << 128):
            p //= 2
        return p
    p = 5 ** -q
    z = p.bit_length()
    if q >= -27:
        return 2 ** (z + 127) // p + 1
    c = 2 ** (2 * z + 128) // p + 1
    while c >= (1 << 128):
        c //= 2
    return c

print("""/*
 * lemire_tables.h: the 128-bit powers of ten of the Eisel-Lemire reader
 * (num.c; included there only).  Written by cli/lemire_tables.py with
 * exact integer arithmetic (python3 cli/lemire_tables.py >
 * cli/lemire_tables.h): for q = -342 .. 308, the top 128 bits of 5^q with
 * bit 127 set (truncated for q >= 0, rounded up for q < 0), high 64 bits
 * first.
 */""")
print("static const uint64_t pow10_128[651][2] = {")
for q in range(-342, 309):
    c = power(q)
    print("\t{ 0x%016xu, 0x%016xu },\t/* 5^%d */" % (c >> 64, c & (2**64 - 1), q))
print("};")
