#!/usr/bin/env python3
"""Study 5: the percolation threshold of the large-bead (L-L) network, per vessel and method,
from a finished percolation-threshold sweep's runs. Each run's report.json gives
network.L-L.spans (0 or 1); a logistic curve P(span) = 1 / (1 + exp(-(a + b f))) is fitted
to them by maximum likelihood (Newton's method) against the small-bead volume fraction f, and
the threshold is where P = 1/2, f* = -a/b. Its 95 % interval is the 2.5-97.5 percentiles of
f* over 2,000 bootstrap resamples of the runs (resampled within each fraction; a resample
whose fit does not converge or whose curve does not fall is dropped, and counted).

    python3 experiments/scripts/percolation_threshold.py results/percolation [results/percolation-dem] \
        [--plot figure.png]

Prints one line per vessel and method: runs, fractions, f* and its interval, and the range
of f over which the spanning probability falls from 0.9 to 0.1 (the transition's width,
which shrinks with the vessel as finite-size scaling predicts). When the runs separate (all
span below some fraction, none above, as few seeds at coarse steps often give) there is no
finite fit, and the threshold is given as the bracket between those fractions.
"""
import argparse
import math
import os
import random
import sys
from collections import Counter

from sweep_runs import fail, figure_path, reading, small_fraction, study_runs


def fit(samples):
    """(a, b) maximising the Bernoulli likelihood of spans ~ f, or None. Newton's method on
    the centred fraction with step halving (a near-separable set has a steep, far maximum)."""
    if not samples:
        return None
    centre = sum(f for f, _ in samples) / len(samples)
    xs = [(f - centre, y) for f, y in samples]

    def loglik(a, b):
        total = 0.0
        for x, y in xs:
            z = a + b * x
            # log(1 + e^z) without overflow
            soft = z + math.log1p(math.exp(-z)) if z > 0 else math.log1p(math.exp(z))
            total += y * z - soft
        return total

    a, b = 0.0, 0.0
    current = loglik(a, b)
    for _ in range(500):
        ga = gb = haa = hab = hbb = 0.0
        for x, y in xs:
            p = 1.0 / (1.0 + math.exp(-max(-50.0, min(50.0, a + b * x))))
            w = p * (1.0 - p)
            ga += y - p
            gb += (y - p) * x
            haa += w
            hab += w * x
            hbb += w * x * x
        det = haa * hbb - hab * hab
        if det <= 1e-300:
            return None  # separable data: the likelihood has no finite maximum
        da = (hbb * ga - hab * gb) / det
        db = (haa * gb - hab * ga) / det
        step = 1.0
        while step > 1e-8:
            trial = loglik(a + step * da, b + step * db)
            if trial >= current - 1e-12:
                break
            step *= 0.5
        a, b, current = a + step * da, b + step * db, trial
        if abs(step * da) + abs(step * db) < 1e-9 * (1.0 + abs(a) + abs(b)):
            if abs(b) > 1e4:
                return None  # the slope ran away: separable in effect
            return a - b * centre, b
    return None


def threshold(samples):
    ab = fit(samples)
    if ab is None or ab[1] >= 0:
        return None
    return -ab[0] / ab[1], ab


def ordered(groups):
    """The (vessel, method) groups, smaller vessel first, then by method name."""
    return sorted(groups.items(), key=lambda kv: (kv[0][0] or 0, kv[0][1]))


def means_by_fraction(pairs):
    """{f: mean of the values at f} of (f, value) pairs, in increasing f."""
    values = {}
    for f, v in pairs:
        values.setdefault(f, []).append(v)
    return {f: sum(v) / len(v) for f, v in sorted(values.items())}


def seeds_label(pairs):
    """How many runs each fraction of (f, value) pairs holds, for a legend: "3 seeds", or
    "1–3 seeds a point" when a curve was completed with single runs, so that a one-run point
    is not read as the largest count."""
    per_point = Counter(f for f, _ in pairs).values()
    fewest, most = min(per_point), max(per_point)
    return f"{most} seeds" if fewest == most else f"{fewest}–{most} seeds a point"


def plot(groups, clusters, out):
    """Spanning probability and largest L cluster fraction against the small fraction, one
    line per vessel and method (matplotlib, imported only when asked for)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for (vessel, method), samples in ordered(groups):
        label = f"{method}, {vessel * 1000:.0f} mm"
        spans = means_by_fraction(samples)
        top.plot([100 * f for f in spans], list(spans.values()), "o-",
                 label=f"{label} ({seeds_label(samples)})")
        sizes = means_by_fraction(clusters[(vessel, method)])
        bottom.plot([100 * f for f in sizes], list(sizes.values()), "o-", label=label)
    top.set_ylabel("spanning probability (L-L network)")
    bottom.set_ylabel("largest L-L cluster / L beads")
    bottom.set_xlabel("small beads (solid vol%)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("percolation of the large-bead network (gap 2 r_c), mean over seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"percolation_threshold: wrote {out}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description="Study 5's percolation threshold per vessel and method")
    ap.add_argument("folders", nargs="+", help="sweep output folders (finished runs are read)")
    ap.add_argument("--plot", metavar="PNG", help="also draw spanning and largest cluster")
    opts = ap.parse_args()
    groups = {}
    clusters = {}
    for run_dir, run, report in study_runs(opts.folders):
        run_path = os.path.join(run_dir, "run.json")
        with reading(run_path):
            # The run's scene gives the vessel and the small fraction.
            f = small_fraction(run)
            vessel = run["scene"]["container"].get("diameter")
            key = (vessel, str(run["method"]))
        if not isinstance(vessel, (int, float)) or isinstance(vessel, bool) or vessel <= 0:
            fail(f"{run_path}: scene.container.diameter is {vessel!r}; the threshold is of "
                 f"runs in a cylinder, of a diameter in metres > 0")
        with reading(os.path.join(run_dir, "report.json")):
            network = report["network"]["L-L"]
            spans, largest = 1.0 if network["spans"] else 0.0, float(network["largest_fraction"])
        groups.setdefault(key, []).append((f, spans))
        clusters.setdefault(key, []).append((f, largest))
    if opts.plot:
        figure_path("--plot", opts.plot)
    print("| vessel | method | runs | fractions | threshold f* | 95 % interval | 0.9→0.1 width |")
    print("|---|---|---|---|---|---|---|")
    for (vessel, method), samples in ordered(groups):
        fractions = sorted({f for f, _ in samples})
        t = threshold(samples)
        if t is None:
            # The runs separate (every run spans below some fraction, none above): no finite
            # logistic slope. The threshold is bracketed by the last fraction where every
            # run spans and the first where none does.
            span = {f: [y for g, y in samples if g == f] for f in fractions}
            all_f = [f for f in fractions if min(span[f]) == 1.0]
            none_f = [f for f in fractions if max(span[f]) == 0.0]
            lo = max(all_f) if all_f else None
            hi = min(none_f) if none_f else None
            bracket = (f"in [{lo:.3f}, {hi:.3f}]" if lo is not None and hi is not None and lo < hi
                       else "not bracketed")
            print(f"| {vessel * 1000:.0f} mm | {method} | {len(samples)} | {len(fractions)} | "
                  f"{bracket} (the runs separate: no finite logistic fit) | – | – |")
            continue
        star, (a, b) = t
        width = abs(2 * math.log(9) / b)
        by_f = {}
        for f, y in samples:
            by_f.setdefault(f, []).append((f, y))
        # One stream per vessel and method: an interval does not depend on which other
        # folders were read with it.
        rng = random.Random(f"{vessel}/{method}")
        boots, dropped = [], 0
        for _ in range(2000):
            resample = [rng.choice(v) for v in by_f.values() for _ in v]
            tb = threshold(resample)
            if tb is None:
                dropped += 1
            else:
                boots.append(tb[0])
        boots.sort()
        if len(boots) >= 100:
            lo, hi = boots[int(0.025 * len(boots))], boots[int(0.975 * len(boots)) - 1]
            interval = f"[{lo:.3f}, {hi:.3f}]" + (f" ({dropped} resamples dropped)" if dropped else "")
        else:
            interval = f"– ({dropped} of 2000 resamples separable)"
        print(f"| {vessel * 1000:.0f} mm | {method} | {len(samples)} | {len(fractions)} | "
              f"{star:.3f} | {interval} | {width:.3f} |")
    if opts.plot:
        plot(groups, clusters, opts.plot)


if __name__ == "__main__":
    main()
