#!/usr/bin/env python3
"""Paired (common-random-number) differences between the points of a beadpack sweep.

A sweep runs seed k of every point with the same derived seed, so the same bead draws: the
difference of a metric between two points, taken seed by seed, cancels most of the
seed-to-seed scatter. This prints, for every metric asked and every pair (BASE, other point),
the mean paired difference, its sd, a 95 % t interval, and the relative difference to BASE.

    experiments/scripts/paired.py SWEEP_DIR --base 1 --metric packing_fraction.global \
        --metric coordination.all.mean [--method dem] [--against 0,2]

Standard library only. Metrics are report.json dotted paths (run.json's under `run.`).
Bad input (no sweep.json, a point the sweep does not have) exits with code 2.
"""
import argparse
import math
import pathlib
import statistics

from sweep_runs import fail, finished_run_dirs, load_json, load_sweep, reading

# Two-sided 95 % Student t quantiles for 1..30 degrees of freedom (then the normal's 1.96).
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def lookup(doc, dotted):
    node = doc
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node if isinstance(node, (int, float)) and not isinstance(node, bool) else None


def values(sweep_dir, point, method, metric):
    """seed label -> value for one point and method, over the sweep's finished runs (its
    exact run folders with run.json, written last, and report.json: a copy moved aside by
    hand, seed-1.old, or a run stopped part way is no run to pair)."""
    out = {}
    cell = sweep_dir / f"point-{point}" / method
    for run_dir in map(pathlib.Path, finished_run_dirs([str(sweep_dir)])):
        if run_dir.parent != cell:
            continue
        if metric.startswith("run."):
            path, key = run_dir / "run.json", metric[4:]
        else:
            path, key = run_dir / "report.json", metric
        v = lookup(load_json(path), key)
        if v is not None and math.isfinite(v):
            out[run_dir.name] = float(v)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir", type=pathlib.Path)
    ap.add_argument("--base", type=int, required=True, help="the reference point's index")
    ap.add_argument("--against", default="", help="comma-separated points (default: all others)")
    ap.add_argument("--metric", action="append", required=True)
    ap.add_argument("--method", default="dem")
    a = ap.parse_args()
    sweep = load_sweep(str(a.sweep_dir))
    with reading(str(a.sweep_dir / "sweep.json")):
        points = [p["index"] for p in sweep["points"]]
    if a.base not in points:
        fail(f"--base {a.base}: the sweep has points {points}")
    try:
        others = [int(x) for x in a.against.split(",") if x]
    except ValueError:
        fail(f"--against {a.against!r}: expected comma-separated point indices, e.g. 0,2")
    others = others or [p for p in points if p != a.base]
    missing = [p for p in others if p not in points]
    if missing:
        fail(f"--against {a.against}: points {missing} are not in the sweep's {points}")
    print(f"| metric | point | vs base {a.base} | paired mean diff | sd | 95 % CI | relative | seeds |")
    print("|---|---|---|---|---|---|---|---|")
    for metric in a.metric:
        ref = values(a.sweep_dir, a.base, a.method, metric)
        for p in others:
            other = values(a.sweep_dir, p, a.method, metric)
            seeds = sorted(set(ref) & set(other))
            if not seeds:
                print(f"| {metric} | {p} | – | no common seeds | | | | 0 |")
                continue
            d = [other[s] - ref[s] for s in seeds]
            mean = statistics.fmean(d)
            if len(d) > 1:
                sd = statistics.stdev(d)
                half = T95[min(len(d) - 1, len(T95)) - 1] * sd / math.sqrt(len(d))
                spread = f"{sd:.4f} | [{mean - half:+.4f}, {mean + half:+.4f}]"
            else:
                spread = "– | –"  # one seed pair: no sd, no interval
            base_mean = statistics.fmean(ref[s] for s in seeds)
            print(f"| {metric} | {p} | {base_mean:.4f} | {mean:+.4f} | {spread} | "
                  f"{100 * mean / base_mean:+.2f} % | {len(d)} |")


if __name__ == "__main__":
    main()
