#!/usr/bin/env python3
"""How the casting's permeability follows the bead size and the capillary radius.

In replication casting the window between two beads is set by the infiltration pressure
(the meniscus radius r_c), not by the beads alone, so a bed of smaller beads cast at the same
pressure is not a scaled-down copy of a bed of larger ones. This script takes one packing,
scales it geometrically (positions, radii and the cylinder by s) and runs `beadpack analyze
--observables permeability,windows` on each copy at a fixed contact gap (2 r_c), then on the
unscaled packing at several gaps, and prints k, the mean L-L window radius and the log-log
slopes d ln k / d ln s and d ln k / d ln r_c: the figures to set beside vendor or literature
permeabilities measured on grades of different pore size.

    python3 experiments/scripts/permeability_scaling.py PACKING.csv --cylinder 0.035,0.07 \\
        [--scales 0.333,0.5,0.75,1,1.333] [--gaps 14.8e-6,29.6e-6,59.2e-6] [--beadpack build/beadpack]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

from sweep_runs import fail


def floats(text, option):
    try:
        return [float(v) for v in text.split(",") if v]
    except ValueError:
        fail(f"{option} '{text}' is not a comma-separated list of numbers")


def analyze(beadpack, packing, diameter, height, gap, out):
    cmd = [beadpack, "analyze", packing, "--container", f"cylinder:{diameter!r},{height!r}",
           "--gap", repr(gap), "--observables", "permeability,windows", "--out", out]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        # beadpack's own exit code: 2 for a packing it refuses, 1 for a failed run
        fail(f"{' '.join(cmd)} failed (exit {done.returncode}):\n{done.stderr}",
             code=done.returncode)
    with open(out) as f:
        report = json.load(f)
    return report["permeability"]["k"], report["windows"]["L-L"]["radius_mean"]


def scaled_copy(packing, s, path):
    with open(packing, newline="") as src, open(path, "w", newline="") as dst:
        rows = csv.reader(src)
        header = next(rows, [])
        if not all(c in header for c in ("x", "y", "z", "r")):
            fail(f"{packing}: the header must name x, y, z and r "
                 f"(a beadpack packing.csv); it is {','.join(header) or 'empty'}")
        columns = [header.index(c) for c in ("x", "y", "z", "r")]
        out = csv.writer(dst)
        out.writerow(header)
        for row in rows:
            for c in columns:
                row[c] = repr(float(row[c]) * s)
            out.writerow(row)


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packing", help="packing.csv (id,species,x,y,z,r in metres)")
    parser.add_argument("--cylinder", required=True, help="D,H of the packing's cylinder, m")
    parser.add_argument("--scales", default="0.333333,0.5,0.75,1,1.333333")
    parser.add_argument("--gaps", default="14.8e-6,29.6e-6,59.2e-6",
                        help="contact gaps 2 r_c, m; the middle one is used for the scales")
    parser.add_argument("--beadpack", default="build/beadpack")
    args = parser.parse_args()
    cylinder = floats(args.cylinder, "--cylinder")
    if len(cylinder) != 2 or min(cylinder) <= 0:
        fail(f"--cylinder '{args.cylinder}' is not D,H in metres, both > 0")
    diameter, height = cylinder
    scales, gaps = floats(args.scales, "--scales"), floats(args.gaps, "--gaps")
    if not scales or not gaps or min(scales + gaps) <= 0:
        fail("--scales and --gaps take positive numbers")
    if len(set(scales)) < len(scales) or len(set(gaps)) < len(gaps):
        fail("--scales and --gaps take distinct values "
             "(a repeated one adds nothing to the fitted slope)")
    gap = gaps[len(gaps) // 2]
    if not os.path.isfile(args.packing):
        fail(f"no packing file {args.packing}")

    with tempfile.TemporaryDirectory() as tmp:
        by_scale = []
        for s in scales:
            path = os.path.join(tmp, f"scaled-{s}.csv")
            scaled_copy(args.packing, s, path)
            by_scale.append((s, *analyze(args.beadpack, path, diameter * s, height * s, gap,
                                         os.path.join(tmp, f"scale-{s}.json"))))
        by_gap = [(g, *analyze(args.beadpack, args.packing, diameter, height, g,
                               os.path.join(tmp, f"gap-{g}.json"))) for g in gaps]

    print(f"| scale s (gap {gap * 1e6:.1f} µm) | k, m² | L-L window radius, µm |")
    print("|---|---|---|")
    for s, k, rw in by_scale:
        print(f"| {s:.3g} | {k:.3e} | {rw * 1e6:.1f} |")
    print("\n| gap 2 r_c, µm (s = 1) | k, m² | L-L window radius, µm |")
    print("|---|---|---|")
    for g, k, rw in by_gap:
        print(f"| {g * 1e6:.1f} | {k:.3e} | {rw * 1e6:.1f} |")
    if len(by_scale) > 1:
        print(f"\nd ln k / d ln s at fixed r_c: {slope([r[0] for r in by_scale], [r[1] for r in by_scale]):.2f}"
              " (2 for a geometrically similar bed)")
    if len(by_gap) > 1:
        print(f"d ln k / d ln r_c at fixed beads: {slope([r[0] for r in by_gap], [r[1] for r in by_gap]):.2f}")


if __name__ == "__main__":
    sys.exit(main())
