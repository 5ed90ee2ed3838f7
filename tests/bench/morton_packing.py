#!/usr/bin/env python3
"""Renumbers the grains of a packing.csv along a Morton (Z-order) curve of their cells of one
diameter, so that a collapse from it stores neighbours near each other in memory: the memory-order
measurement of docs/performance.md. Usage: morton_packing.py IN.csv OUT.csv (OUT must not exist)."""
import csv
import sys


def spread(v):
    """The 16 low bits of v spread to the even bits of a 32-bit number."""
    v &= 0xFFFF
    v = (v | (v << 8)) & 0x00FF00FF
    v = (v | (v << 4)) & 0x0F0F0F0F
    v = (v | (v << 2)) & 0x33333333
    return (v | (v << 1)) & 0x55555555


def main(src, dst):
    with open(src, newline="") as f:
        rows = list(csv.DictReader(f))
    d = max(float(r["diameter_m"]) for r in rows)
    x_lo = min(float(r["x_m"]) for r in rows)
    y_lo = min(float(r["y_m"]) for r in rows)

    def code(r):
        i = int((float(r["x_m"]) - x_lo) / d)
        j = int((float(r["y_m"]) - y_lo) / d)
        return spread(i) | (spread(j) << 1)

    rows.sort(key=code)
    with open(dst, "x", newline="") as f:  # "x": never over an existing file
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for k, r in enumerate(rows):
            r["id"] = str(k)
            w.writerow(r)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
