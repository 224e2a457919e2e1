#!/usr/bin/python3
"""Table of the seed spread written by seed_spread.sh: OUT/<scene>/seed<k>/compare.json."""
import glob
import json
import os
import statistics
import sys


def main(out):
    for scene in sorted(os.listdir(out)):
        runs = []
        for path in sorted(glob.glob(os.path.join(out, scene, "seed*", "compare.json"))):
            with open(path) as f:
                runs.append(json.load(f))
        if not runs:
            continue
        print("\n## %s (%d seeds)\n" % (scene, len(runs)))
        print("| quantity | dem mean | dem spread (max-min)/mean | box2d mean | "
              "box2d - dem per seed |")
        print("|---|---|---|---|---|")
        names = [q["name"] for q in runs[0]["quantities"]]
        for name in names:
            dem, box2d, diff = [], [], []
            for r in runs:
                for q in r["quantities"]:
                    if q["name"] == name:
                        dem.append(q["dem"])
                        box2d.append(q["box2d"])
                        diff.append(q.get("relative_difference", q.get("difference")))
            if len(dem) != len(runs) or name.startswith("final x") or name.startswith("final y"):
                continue
            m = statistics.mean(dem)
            spread = (max(dem) - min(dem)) / abs(m) if m else float("nan")
            rel = "relative_difference" in next(
                q for q in runs[0]["quantities"] if q["name"] == name)
            fmt = (lambda d: "%+.1f%%" % (100 * d)) if rel else (lambda d: "%+.3g" % d)
            print("| %s | %.4g | %.1f%% | %.4g | %s |" % (
                name, m, 100 * spread, statistics.mean(box2d), ", ".join(fmt(d) for d in diff)))
        pats = ["%s/%s" % (r["pattern"]["box2d"], r["pattern"]["dem"]) for r in runs]
        print("| pattern box2d/dem | %s | | | |" % ", ".join(pats))
        cpu = ["%.3g/%.3g" % (r["runs"]["box2d"]["cpu_s"], r["runs"]["dem"]["cpu_s"])
               for r in runs]
        print("| CPU s box2d/dem | %s | | | |" % ", ".join(cpu))


if __name__ == "__main__":
    main(sys.argv[1])
