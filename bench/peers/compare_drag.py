#!/usr/bin/env python3
"""Compares the intruder drag of granbox dem with its peers (LIGGGHTS, LAMMPS) over the peer run.

usage: compare_drag.py granbox_drag.csv [NAME=]PEER.log [[NAME=]PEER.log ...] [--basal N]
  e.g. compare_drag.py granbox_drag.csv LIGGGHTS=liggghts.log LAMMPS=lammps.log
A log without NAME= is called after its file name. Both peers print "Step Time v_ifx v_ify"
thermo rows every 100 steps, fx = contact + basal x-force on the intruder.
Drag = force the drive supplies along x = -(contact + basal) x-force on the intruder. The
grains' part (contact x-force) is reported apart, since the basal part is the same constant
mu_d m g in all codes. Prints means over the run (0-0.2 s for the standard run) and over 0.1 s
windows, the relative difference of every pair of codes, and the correlation of every pair of
contact-force series (sampled every 100 steps). Runs longer than 0.3 s also get 0.2 s windows,
per-window correlations, and the means after 0.2 s with batch-means standard errors (once
the trajectories have decorrelated, only the statistics can agree)."""
import itertools
import math
import os
import sys


def read_granbox(path):
    rows = {}
    with open(path) as f:
        next(f)
        for line in f:
            step, t, cfx, _cfy, dfx = line.strip().split(",")
            rows[int(step)] = (float(t), float(cfx), float(dfx))
    return rows


def read_thermo(path):
    """Step -> (time, fx) from a LIGGGHTS or LAMMPS log with 'Step Time v_ifx v_ify' rows."""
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


def batch_mean(series, idx, batches=10):
    """Mean of series[idx] and its standard error from the means of `batches` equal batches."""
    values = [series[k] for k in idx]
    size = len(values) // batches
    means = [mean(values[b * size:(b + 1) * size]) for b in range(batches)]
    m = mean(means)
    var = sum((x - m) ** 2 for x in means) / (batches - 1)
    return mean(values), math.sqrt(var / batches)


def parse_args(argv):
    basal = 0.7 * 7800 * math.pi * 0.008**2 * 0.0036 * 9.81  # intruder mu_d m g, N
    peers, rest = [], list(argv)
    if "--basal" in rest:
        k = rest.index("--basal")
        basal = float(rest[k + 1])
        del rest[k:k + 2]
    if len(rest) < 2:
        sys.exit(__doc__)
    for arg in rest[1:]:
        name, _, path = arg.rpartition("=")
        peers.append((name or os.path.splitext(os.path.basename(path))[0], path))
    return rest[0], peers, basal


def main():
    granbox_path, peer_paths, basal = parse_args(sys.argv[1:])
    granbox = read_granbox(granbox_path)
    peers = [(name, read_thermo(path)) for name, path in peer_paths]
    # The peers print zero forces at step 0 (before their first force evaluation): skip it.
    steps = set(granbox)
    for _, rows in peers:
        steps &= set(rows)
    steps = sorted(s for s in steps if s > 0)
    if not steps:
        sys.exit("no common samples")
    names = ["granbox dem"] + [name for name, _ in peers]
    contact = {"granbox dem": [granbox[s][1] for s in steps]}
    drag = {"granbox dem": [granbox[s][2] for s in steps]}
    for name, rows in peers:
        contact[name] = [rows[s][1] + basal for s in steps]  # fx = contact - mu_d m g
        drag[name] = [-rows[s][1] for s in steps]
    times = [granbox[s][0] for s in steps]
    print(f"samples: {len(steps)} (every 100 steps), t = {times[0]:.4f} .. {times[-1]:.4f} s")
    print(f"intruder basal friction mu_d m g = {basal:.6g} N (all codes)")
    pairs = list(itertools.combinations(names, 2))
    print("| quantity | " + " | ".join(names) + " | " +
          " | ".join(f"{a} vs {b}" for a, b in pairs) + " |")
    print("|---" * (1 + len(names) + len(pairs)) + "|")

    def row(label, series, idx):
        means = {n: mean([series[n][k] for k in idx]) for n in names}
        diffs = [abs(means[a] - means[b]) / abs(means[b]) for a, b in pairs]
        print(f"| {label} | " + " | ".join(f"{means[n]:.6g}" for n in names) + " | " +
              " | ".join(f"{d:.2%}" for d in diffs) + " |")

    every = range(len(steps))
    row(f"mean drag (drive x-force), 0-{times[-1]:.1f} s, N", drag, every)
    row(f"mean grain contact x-force, 0-{times[-1]:.1f} s, N", contact, every)
    windows = [(0.0, 0.1), (0.1, 0.2)]
    while windows[-1][1] + 1e-9 < times[-1]:  # longer runs: 0.2 s windows after the first 0.2 s
        windows.append((windows[-1][1], windows[-1][1] + 0.2))
    for lo, hi in windows:
        idx = [k for k, t in enumerate(times) if lo < t <= hi]
        if idx:
            row(f"contact x-force, {lo:.1f}-{hi:.1f} s, N", contact, idx)
    for a, b in pairs:
        print(f"correlation of the contact x-force series, {a} vs {b}: "
              f"{correlation(contact[a], contact[b]):.3f}")
    if times[-1] > 0.3:
        # Once the trajectories have decorrelated only the statistics can agree: per window the
        # correlation, and after 0.2 s each code's mean with a batch-means standard error.
        for lo, hi in windows[2:]:
            idx = [k for k, t in enumerate(times) if lo < t <= hi]
            print(f"correlation {lo:.1f}-{hi:.1f} s: " + ", ".join(
                f"{a} vs {b} {correlation([contact[a][k] for k in idx], [contact[b][k] for k in idx]):.3f}"
                for a, b in pairs))
        idx = [k for k, t in enumerate(times) if t > 0.2]
        stats = {n: batch_mean(contact[n], idx) for n in names}
        print(f"contact x-force after 0.2 s (mean +- batch-means SE, 10 batches), N: " + ", ".join(
            f"{n} {m:.6g} +- {e:.2g}" for n, (m, e) in stats.items()))
        print("differences in units of the combined SE: " + ", ".join(
            f"{a} vs {b} {abs(stats[a][0] - stats[b][0]) / math.hypot(stats[a][1], stats[b][1]):.2f}"
            for a, b in pairs))


if __name__ == "__main__":
    main()
