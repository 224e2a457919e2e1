#!/usr/bin/env python3
"""Compares the intruder drag of granbox dem and LIGGGHTS over the peer run.

usage: compare_drag.py granbox_drag.csv liggghts.log [intruder_basal_N]
Drag = force the drive supplies along x = -(contact + basal) x-force on the intruder. The
grains' part (contact x-force) is reported apart, since the basal part is the same constant
mu_d m g in both. Prints means over the whole run and over 0.1 s windows, and the correlation
of the two contact-force series (sampled every 100 steps in both)."""
import math
import sys


def read_granbox(path):
    rows = {}
    with open(path) as f:
        next(f)
        for line in f:
            step, t, cfx, cfy, dfx = line.strip().split(",")
            rows[int(step)] = (float(t), float(cfx), float(dfx))
    return rows


def read_liggghts(path):
    rows, inside = {}, False
    with open(path) as f:
        for line in f:
            words = line.split()
            if words[:2] == ["Step", "Time"]:
                inside = True
                continue
            if inside and words and words[0] == "Loop":
                inside = False
            if inside and len(words) == 4:
                try:
                    step, t, fx = int(words[0]), float(words[1]), float(words[2])
                except ValueError:
                    continue
                rows[step] = (t, fx)
    return rows


def mean(v):
    return sum(v) / len(v)


def correlation(a, b):
    ma, mb = mean(a), mean(b)
    cov = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    va = sum((x - ma) ** 2 for x in a)
    vb = sum((y - mb) ** 2 for y in b)
    return cov / math.sqrt(va * vb) if va > 0 and vb > 0 else float("nan")


def main():
    granbox = read_granbox(sys.argv[1])
    liggghts = read_liggghts(sys.argv[2])
    basal = float(sys.argv[3]) if len(sys.argv) > 3 else 0.7 * 7800 * math.pi * 0.008**2 * 0.0036 * 9.81
    # LIGGGHTS prints zero forces at step 0 (before its first force evaluation): skip it.
    steps = sorted(s for s in set(granbox) & set(liggghts) if s > 0)
    if not steps:
        sys.exit("no common samples")
    g_contact = [granbox[s][1] for s in steps]
    l_contact = [liggghts[s][1] + basal for s in steps]  # fx = contact - mu_d m g
    g_drag = [granbox[s][2] for s in steps]
    l_drag = [-liggghts[s][1] for s in steps]
    t_end = granbox[steps[-1]][0]
    print(f"samples: {len(steps)} (every 100 steps), t = {granbox[steps[0]][0]:.4f} .. {t_end:.4f} s")
    print(f"intruder basal friction mu_d m g = {basal:.6g} N (both)")
    print("| quantity | granbox dem | LIGGGHTS | relative difference |")
    print("|---|---|---|---|")
    for name, a, b in (("mean drag (drive x-force), N", g_drag, l_drag),
                       ("mean grain contact x-force, N", g_contact, l_contact)):
        ma, mb = mean(a), mean(b)
        print(f"| {name} | {ma:.6g} | {mb:.6g} | {abs(ma - mb) / abs(mb):.2%} |")
    windows = [(0.0, 0.1), (0.1, 0.2)]
    for lo, hi in windows:
        idx = [k for k, s in enumerate(steps) if lo < granbox[s][0] <= hi]
        if not idx:
            continue
        ma = mean([g_contact[k] for k in idx])
        mb = mean([l_contact[k] for k in idx])
        print(f"| contact x-force, {lo:.1f}-{hi:.1f} s, N | {ma:.6g} | {mb:.6g} | "
              f"{abs(ma - mb) / abs(mb):.2%} |")
    print(f"correlation of the contact x-force series: {correlation(g_contact, l_contact):.3f}")


if __name__ == "__main__":
    main()
