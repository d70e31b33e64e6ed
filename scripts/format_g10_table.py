#!/usr/bin/env python3
"""Generates the power-of-ten table of format_g10.h (exact rational arithmetic).

    /usr/bin/python3 scripts/format_g10_table.py src/simulation/format_g10.h   # rewrites the block between the markers

For every q in [QMIN, QMAX]: 10^q ~= P * 2^B with 2^63 <= P < 2^64 and
P = 10^q / 2^B rounded to nearest, so |P - 10^q / 2^B| <= 1/2.
It also checks the assumptions AppendG10 relies on:
  * floor(L * log10(2)) == (L * 78913) >> 18 for every binary exponent L of a
    finite nonzero double (L = floor(log2 |v|) in [-1074, 1023]);
  * the fixed-point position F = 63 - L - B of W = m * P (m = 64-bit
    normalized significand) lies in [88, 127], so SH = F - 64 is in [24, 63]
    and the error bound 2^63 is < 2^-24 in units of y.
"""
import math
import re
import sys
from fractions import Fraction

SCALE = 9  # y = |v| * 10^(SCALE - k) lies in [1e9, 2e10)


def k_est(L):
    return (L * 78913) >> 18


for L in range(-1074, 1024):
    x = Fraction(2) ** L
    k = math.floor(L * math.log10(2))
    while Fraction(10) ** (k + 1) <= x:
        k += 1
    while Fraction(10) ** k > x:
        k -= 1
    assert k_est(L) == k, L

QMIN = SCALE - k_est(1023)
QMAX = SCALE - k_est(-1074)
rows = {}
for q in range(QMIN, QMAX + 1):
    v = Fraction(10) ** q
    B = math.floor(q * math.log2(10)) - 63
    while v / Fraction(2) ** B >= 2 ** 64:
        B += 1
    while v / Fraction(2) ** B < 2 ** 63:
        B -= 1
    s = v / Fraction(2) ** B
    P = math.floor(s + Fraction(1, 2))
    assert 2 ** 63 <= P < 2 ** 64 and abs(P - s) <= Fraction(1, 2)
    rows[q] = (P, B)

Fs = [63 - L - rows[SCALE - k_est(L)][1] for L in range(-1074, 1024)]
assert 88 <= min(Fs) and max(Fs) <= 127, (min(Fs), max(Fs))
# y = W / 2^F must lie in [1e9, 2e10): W in [2^126, 2^128)
for L in range(-1074, 1024):
    k = k_est(L)
    lo = Fraction(2) ** L * Fraction(10) ** (SCALE - k)
    hi = Fraction(2) ** (L + 1) * Fraction(10) ** (SCALE - k)
    assert lo >= 10 ** 9 and hi <= 2 * 10 ** 10, L

out = [f"// BEGIN GENERATED TABLE (scripts/format_g10_table.py): q in [{QMIN}, {QMAX}], {len(rows)} entries,",
       f"// fixed-point position F in [{min(Fs)}, {max(Fs)}]",
       f"inline constexpr int kPow10MinQ = {QMIN};",
       f"inline constexpr int kPow10MaxQ = {QMAX};",
       "inline constexpr Pow10Entry kPow10[] = {"]
for q in range(QMIN, QMAX + 1):
    P, B = rows[q]
    out.append(f"    {{0x{P:016x}u, {B}}},  // 1e{q}")
out.append("};")
out.append("// END GENERATED TABLE")
block = "\n".join(out)

if len(sys.argv) > 1:
    path = sys.argv[1]
    text = open(path).read()
    new = re.sub(r"// BEGIN GENERATED TABLE.*?// END GENERATED TABLE", lambda _: block, text, flags=re.S)
    assert new != text or block in text
    open(path, "w").write(new)
    print(f"updated {path}: F in [{min(Fs)}, {max(Fs)}]")
else:
    print(block)
