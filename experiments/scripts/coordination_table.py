#!/usr/bin/env python3
"""Study 4's tables (the paper's Figs. 10-11 and Table 4) from the runs of sweep folders:
per small-bead fraction and method, the mean coordination N_LL, N_LS, N_SL, N_SS and
overall at the capillary gap (2 r_c), overall at exact contact, the share of a large bead's
windows that lead to a large bead, N_LL / (N_LL + N_LS) (the paper: 21 % at 25 %), and with
--gaps the overall mean at the gaps 2 (r_c - 3 µm), 2 r_c and 2 (r_c + 3 µm): the sensitivity to
r_c ± 3 µm (report.json's coordination_vs_gap steps by r_c / 5, 2.96 µm for the paper's
r_c, so the nearest reported gaps are 2 r_c ∓ 5.92 µm; a gap further than half a step from
the target is left out).

    python3 experiments/scripts/coordination_table.py results/small-fraction \
        results/small-fraction-dem [--gaps] [--friction]

Mean ± sd over the seeds finished (every run folder with run.json and report.json is read,
so a sweep still running counts as far as it got; the `seeds` column says how many). With
--friction the rows are split by material.friction too (coordination-friction.toml).
Standard library only.
"""
import argparse
import os
import statistics

from sweep_runs import reading, small_fraction, study_runs

PAIRS = ["L-L", "L-S", "S-L", "S-S", "all"]


def mean_sd(values):
    if not values:
        return "–"
    if len(values) == 1:
        return f"{values[0]:.2f}"  # one seed: no sd to give
    return f"{statistics.fmean(values):.2f} ± {statistics.stdev(values):.2f}"


def gap_index(gaps, target):
    """The report's gap nearest `target` (m), or None when it is more than a step away."""
    best = min(range(len(gaps)), key=lambda k: abs(gaps[k] - target))
    step = gaps[1] - gaps[0] if len(gaps) > 1 else 0.0
    return best if abs(gaps[best] - target) <= 0.51 * step else None


def main():
    ap = argparse.ArgumentParser(description="Study 4's coordination tables")
    ap.add_argument("folders", nargs="+", help="sweep output folders (finished runs are read)")
    ap.add_argument("--gaps", action="store_true", help="also the r_c ± 3 µm table")
    ap.add_argument("--friction", action="store_true", help="rows per material.friction too")
    opts = ap.parse_args()
    rows = {}
    for run_dir, run, report in study_runs(opts.folders):
        with reading(os.path.join(run_dir, "run.json")):
            f = small_fraction(run)
            mu = float(run["scene"]["material"]["friction"]) if opts.friction else None
            key = (f, mu, str(run["method"]))
        row = rows.setdefault(key, {"n": 0, "exact": [], "share": [], "gap": ([], [], []),
                                    **{p: [] for p in PAIRS}})
        row["n"] += 1
        with reading(os.path.join(run_dir, "report.json")):
            c = report["coordination"]
            for p in PAIRS:
                if p in c and c[p].get("mean") is not None:
                    row[p].append(float(c[p]["mean"]))
            row["exact"].append(float(report["coordination_exact"]["all"]["mean"]))
            ll = c.get("L-L", {}).get("mean")
            ls = c.get("L-S", {}).get("mean")
            if ll is not None and ls is not None and ll + ls > 0:
                row["share"].append(ll / (ll + ls))
            vs = report.get("coordination_vs_gap")
            if vs:
                r_c = float(report["capillary_radius"])
                for k, target in enumerate((2 * r_c - 6e-6, 2 * r_c, 2 * r_c + 6e-6)):
                    at = gap_index(vs["gaps"], target)
                    if at is not None:
                        row["gap"][k].append(float(vs["all"]["mean"][at]))
    order = sorted(rows, key=lambda k: (k[0], k[1] if k[1] is not None else 0.0, k[2]))
    lead = "| small vol% | " + ("friction | " if opts.friction else "") + "method | seeds |"
    rule = "|---|" + ("---|" if opts.friction else "") + "---|---|"
    print(lead + " N_LL | N_LS | N_SL | N_SS | all | all, exact contact | N_LL/(N_LL+N_LS) |")
    print(rule + "---|---|---|---|---|---|---|")
    for key in order:
        f, mu, method = key
        row = rows[key]
        share = f"{statistics.fmean(row['share']):.3f}" if row["share"] and f > 0 else "–"
        cells = [f"{100 * f:g}"] + ([f"{mu:g}"] if opts.friction else []) + [method, str(row["n"])]
        cells += [mean_sd(row[p]) if f > 0 or p in ("L-L", "all") else "–" for p in PAIRS]
        cells += [mean_sd(row["exact"]), share]
        print("| " + " | ".join(cells) + " |")
    if opts.gaps:
        print()
        print("| small vol% | " + ("friction | " if opts.friction else "") +
              "method | seeds | all at 2 (r_c − 3 µm) | at 2 r_c | at 2 (r_c + 3 µm) | half spread |")
        print(rule + "---|---|---|---|")
        for key in order:
            f, mu, method = key
            low, mid, high = rows[key]["gap"]
            if not (low and mid and high):
                continue
            cells = [f"{100 * f:g}"] + ([f"{mu:g}"] if opts.friction else []) + \
                [method, str(len(mid)), mean_sd(low), mean_sd(mid), mean_sd(high),
                 f"{(statistics.fmean(high) - statistics.fmean(low)) / 2:.2f}"]
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
