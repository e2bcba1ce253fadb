#!/usr/bin/env python3
"""The figure of experiments/calibration.md: (a) how each DEM setting's packing fraction
follows the friction, against the paper's "< 0.5 % over 0.2-0.4"; (b) the 25 vol% binary bed's
packing fraction under each setting, against the paper's 0.65.

    python3 experiments/scripts/calibration_plot.py --out figures/calibration.png \\
        --friction "Hertz, cdt 0.02=/work/cal/friction-cdt:0,1,2" \\
        --friction "Hertz, wall 0.3=results/calibration-friction-wall:0,1,2" \\
        --binary "18 mm: today's=results/calibration-rolling-binary:0" \\
        --binary "35 mm: linear + 0.5=results/calibration-35mm-binary:1" [--metric ...]

--friction LABEL=DIR:P,P,P  one line: the sweep folder's points P (any order), read at their
                            material.friction; drawn relative to the point at μ 0.3
--binary LABEL=DIR:P        one bar: that point's mean ± sd over its seeds; with the default
                            metric, bars whose label starts with "35 mm" are drawn against the
                            paper's 0.65 ± 0.01
--metric                    the report key (default packing_fraction.global)

Error bars are the sd over seeds, not the paired interval that calibration.md quotes: the
points of one sweep share their seeds, so their differences are surer than the bars suggest.
"""
import argparse

from sweep_runs import fail, load_sweep


def split_spec(spec, what):
    label, sep, rest = spec.partition("=")
    folder, sep2, points = rest.rpartition(":")
    if not sep or not sep2 or not label or not folder:
        fail(f"--{what} '{spec}' is not LABEL=DIR:POINTS")
    try:
        return label, folder, [int(p) for p in points.split(",")]
    except ValueError:
        fail(f"--{what} '{spec}': points must be integers")


def point_metric(sweep, index, metric, folder):
    for point in sweep["points"]:
        if point["index"] == index:
            s = point["methods"]["dem"]["metrics"].get(metric)
            if s is None or s.get("mean") is None:
                fail(f"{folder} point {index} has no {metric}")
            friction = point["scene"].get("material", {}).get("friction")
            return friction, s["mean"], s.get("sd") or 0.0, s["n"]
    fail(f"{folder} has no point {index}")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--friction", action="append", default=[])
    parser.add_argument("--binary", action="append", default=[])
    parser.add_argument("--metric", default="packing_fraction.global")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if not args.friction and not args.binary:
        fail("give --friction and/or --binary")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_f, ax_b) = plt.subplots(1, 2, figsize=(12, 4.6))
    ax_f.axhspan(-0.5, 0.5, color="0.85", label="paper: < 0.5 % over 0.2–0.4")
    for spec in args.friction:
        label, folder, points = split_spec(spec, "friction")
        sweep = load_sweep(folder)
        rows = [point_metric(sweep, p, args.metric, folder) for p in points]
        if any(r[0] is None for r in rows):
            fail(f"--friction '{label}': a point has no material.friction")
        rows.sort()
        base = [r for r in rows if abs(r[0] - 0.3) < 1e-9]
        if not base:
            fail(f"--friction '{label}' has no point at μ 0.3")
        ref = base[0][1]
        n = min(r[3] for r in rows)
        ax_f.errorbar([r[0] for r in rows], [100 * (r[1] / ref - 1) for r in rows],
                      yerr=[100 * r[2] / ref for r in rows], marker="o", capsize=3,
                      label=f"{label} ({n} seeds)")
    ax_f.set_xlabel("particle friction μ")
    ax_f.set_ylabel(f"{args.metric}: change from μ 0.3, %")
    ax_f.set_title("(a) friction sensitivity, 18 mm mono bed", fontsize=10)
    ax_f.grid(alpha=0.3)
    ax_f.legend(fontsize=7)

    labels, means, errs, colours = [], [], [], []
    for spec in args.binary:
        label, folder, points = split_spec(spec, "binary")
        _, mean, sd, n = point_metric(load_sweep(folder), points[0], args.metric, folder)
        labels.append(f"{label}\n({n} seed{'s' if n > 1 else ''})")
        means.append(mean)
        errs.append(sd)
        colours.append("tab:orange" if label.startswith("35 mm") else "tab:blue")
    if labels:
        x = range(len(labels))
        # Points, not bars: the differences are a few hundredths on a φ of 0.65, and a bar on a
        # cut axis would draw them as several-fold.
        for xi, m, e, c in zip(x, means, errs, colours):
            ax_b.errorbar([xi], [m], yerr=[e], fmt="o", capsize=3, color=c)
        # The paper's 0.65 is a 35 mm global φ: the 18 mm vessel's wall layer lowers φ (study 1).
        wide = [i for i, c in enumerate(colours) if c == "tab:orange"]
        paper_band = args.metric == "packing_fraction.global" and wide
        if paper_band:
            ax_b.fill_between([min(wide) - 0.5, max(wide) + 0.5], 0.64, 0.66, color="0.85",
                              zorder=0, label="paper, 35 mm: 0.65 ± 0.01")
        ax_b.set_xticks(list(x))
        ax_b.set_xticklabels(labels, fontsize=7, rotation=30, ha="right")
        low = min(m - e for m, e in zip(means, errs))
        high = max(m + e for m, e in zip(means, errs))
        pad = 0.1 * (high - low) or 0.01
        ax_b.set_ylim(min(0.64, low) - pad if paper_band else low - pad,
                      max(0.66, high) + pad if paper_band else high + pad)
        ax_b.set_ylabel(args.metric)
        ax_b.set_title("(b) the 25 vol% binary bed (blue 18 mm, orange 35 mm)", fontsize=10)
        ax_b.grid(alpha=0.3, axis="y")
        if paper_band:
            ax_b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"calibration_plot: wrote {args.out}")


if __name__ == "__main__":
    main()
