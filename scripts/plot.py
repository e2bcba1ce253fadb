#!/usr/bin/env python3
"""Plots of one or more runs (folders holding report.json), for a first look.

    python3 scripts/plot.py runs/quick/dem runs/quick/deposition runs/quick/ls --out runs/quick/plots

Writes profile.png (planar area fraction versus height, as CT slices give it) and
coordination.png (coordination histograms per species pair, at the capillary gap).

    python3 scripts/plot.py section runs/sections [--out runs/sections/png]

turns the sections of `beadpack section` into PNGs: one per section-*.json beside its SVG
(the same circles, colours, vessel outline, scale bar and title), in --out (default: the
same folder).
"""
import argparse
import glob
import json
import os
import sys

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
    ax.set_title("Packing fraction profile\n" + "\n".join(run_label(l, r) for l, r in runs),
                 fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "profile.png"), dpi=120)


def run_label(label, r):
    """Method, scene, N and seed: every curve says which packing it is."""
    return (f"{label}: {r.get('scene_name', '?')}, N {r.get('particles', '?')}, "
            f"seed {r.get('seed', '?')}")


def plot_coordination(runs, out):
    """Contact counts are integers: a bar per count and run, side by side, not a step curve
    between half-integers."""
    pairs = []
    for _, r in runs:
        for k in r.get("coordination", {}):
            if k not in pairs:
                pairs.append(k)
    fig, axes = plt.subplots(1, len(pairs), figsize=(3.6 * len(pairs), 3.4), squeeze=False)
    width = 0.8 / max(1, len(runs))
    for ax, pair in zip(axes[0], pairs):
        for i, (label, r) in enumerate(runs):
            c = r.get("coordination", {}).get(pair)
            if not c or not c.get("histogram"):
                continue
            h = c["histogram"]
            n = sum(h) or 1
            offset = (i - (len(runs) - 1) / 2) * width
            ax.bar([k + offset for k in range(len(h))], [v / n for v in h], width=width,
                   label=f"{label} {c['mean']:.2f} ± {c['sd']:.2f}")
        ax.set_title(f"N {pair}")
        ax.set_xlabel("contacts (gap ≤ 2 r_c)")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("fraction of sensor particles")
    fig.suptitle("; ".join(run_label(label, r) for label, r in runs), fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "coordination.png"), dpi=120)


def plot_section(path, out):
    from matplotlib.patches import Circle, Rectangle
    with open(path) as f:
        s = json.load(f)
    mm = 1e3
    (u0, u1), (v0, v1) = s["bounds"]["u"], s["bounds"]["v"]
    width, height = (u1 - u0) * mm, (v1 - v0) * mm
    scale = 6.0 / max(width, height)
    fig, ax = plt.subplots(figsize=(width * scale + 2.2, height * scale + 1.0))
    o = s["outline"]
    if o["shape"] == "circle":
        outline = Circle((0, 0), o["radius"] * mm, fill=False, lw=1.5, color="black")
    else:
        outline = Rectangle((o["u"][0] * mm, o["v"][0] * mm), (o["u"][1] - o["u"][0]) * mm,
                            (o["v"][1] - o["v"][0]) * mm, fill=False, lw=1.5, color="black")
    ax.add_patch(outline)
    palette = plt.get_cmap("tab10").colors  # the SVG's palette
    # By the name's rank, as the SVG: species are listed as they first appear in a file.
    names = s["species"]
    colours = [palette[sorted(names).index(n) % 10] for n in names]
    c = s["circles"]
    counts = [0] * len(s["species"])
    for u, v, r, sp in zip(c["u"], c["v"], c["r"], c["species"]):
        disc = Circle((u * mm, v * mm), r * mm, facecolor=colours[sp], edgecolor="black", lw=0.3)
        ax.add_patch(disc)
        disc.set_clip_path(outline)
        counts[sp] += 1
    handles = [Rectangle((0, 0), 1, 1, facecolor=colours[k], edgecolor="black")
               for k in range(len(s["species"]))]
    ax.legend(handles, [f"{n} ({counts[k]} circles)" for k, n in enumerate(s["species"])],
              loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    ax.set_xlim(u0 * mm, u1 * mm)
    ax.set_ylim(v0 * mm, v1 * mm)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{s['u_axis']} (mm)")
    ax.set_ylabel(f"{s['v_axis']} (mm)")
    ax.set_title(s["title"], fontsize=9)
    fig.tight_layout()
    target = os.path.join(out, os.path.splitext(os.path.basename(path))[0] + ".png")
    fig.savefig(target, dpi=150)
    plt.close(fig)
    return target


def section_main(argv):
    parser = argparse.ArgumentParser(prog="plot.py section",
                                     description="PNGs of the sections `beadpack section` wrote")
    parser.add_argument("folder", help="the --out folder of beadpack section")
    parser.add_argument("--out", help="folder for the PNG files (default: the same folder)")
    args = parser.parse_args(argv)
    out = args.out or args.folder
    os.makedirs(out, exist_ok=True)
    paths = sorted(glob.glob(os.path.join(args.folder, "section-*.json")))
    if not paths:
        raise SystemExit("plot.py section: no section-*.json in " + args.folder)
    for path in paths:
        print("section:", plot_section(path, out))


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "section":
        section_main(sys.argv[2:])
        return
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
