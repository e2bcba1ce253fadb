#!/usr/bin/env python3
"""Plots of one or more runs (folders holding report.json), for a first look.

    python3 scripts/plot.py runs/quick/dem runs/quick/deposition runs/quick/ls --out runs/quick/plots

Writes profile.png (planar area fraction versus height, as CT slices give it) and
coordination.png (coordination histograms per species pair, at the capillary gap).
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(folder):
    with open(os.path.join(folder, "report.json")) as f:
        report = json.load(f)
    label = report.get("method") or os.path.basename(os.path.normpath(folder))
    return label, report


def plot_profiles(runs, out):
    fig, ax = plt.subplots(figsize=(5, 6))
    for label, r in runs:
        p = r.get("profile", {})
        if p.get("z") and p.get("phi"):
            ax.plot(p["phi"], [z * 1e3 for z in p["z"]],
                    label=f"{label} (mean {p.get('mean', float('nan')):.3f}, sd {p.get('sd_percent', float('nan')):.1f}%)")
    ax.set_xlabel("planar area fraction")
    ax.set_ylabel("height z (mm)")
    ax.set_xlim(0, 1)
    ax.legend(fontsize=8)
    ax.set_title("Packing fraction profile")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "profile.png"), dpi=120)


def plot_coordination(runs, out):
    pairs = []
    for _, r in runs:
        for k in r.get("coordination", {}):
            if k not in pairs:
                pairs.append(k)
    fig, axes = plt.subplots(1, len(pairs), figsize=(3.2 * len(pairs), 3.2), squeeze=False)
    for ax, pair in zip(axes[0], pairs):
        for label, r in runs:
            c = r.get("coordination", {}).get(pair)
            if not c or not c.get("histogram"):
                continue
            h = c["histogram"]
            n = sum(h) or 1
            ax.step(range(len(h)), [v / n for v in h], where="mid",
                    label=f"{label} {c['mean']:.2f}±{c['sd']:.2f}")
        ax.set_title(f"N {pair}")
        ax.set_xlabel("contacts")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("fraction of sensor particles")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "coordination.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run folders with report.json")
    parser.add_argument("--out", default=".", help="folder for the PNG files")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    runs = [load(f) for f in args.runs if os.path.exists(os.path.join(f, "report.json"))]
    if not runs:
        raise SystemExit("plot.py: no report.json in " + ", ".join(args.runs))
    plot_profiles(runs, args.out)
    plot_coordination(runs, args.out)
    print("plots:", os.path.join(args.out, "profile.png"), os.path.join(args.out, "coordination.png"))


if __name__ == "__main__":
    main()
