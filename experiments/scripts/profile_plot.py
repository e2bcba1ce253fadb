#!/usr/bin/env python3
"""Study 3 (the paper's Fig. 8): packing fraction against fractional height, from a finished
sweep's runs (each run's report.json `profile`: planar area fraction per slice, as CT gives
it). One panel per sweep point, one line per method: the mean over seeds on the common
fractional-height grid, a band of ± one sd over seeds, and in the legend the profile's sd as
a percentage of its mean (mean ± sd over seeds; paper, modelled: 1.6 % mono, 1.8 % at 25 vol%
small; CT 2.8 % and 3.6 %).

    python3 experiments/scripts/profile_plot.py results/profiles --out results/profiles/fig8.png

Several folders (e.g. small-fraction's DEM runs beside its fast methods') share the panels
of the points whose parameter columns agree, key and value; a method found in two folders at
the same point has its runs pooled, so give each method from one folder only.
"""
import argparse
import os
import statistics

from sweep_runs import figure_path, finished_run_dirs, load_json, load_sweep, no_runs, reading

GRID = [i / 100 for i in range(101)]


def describe(sweep):
    # A `sweep --resume --partial` summary is of a sweep still running; runs reused from
    # other builds (--reuse-build) keep their own revision in run.json.
    text = f"{sweep['name']} ({sweep.get('setting', 'full')} setting, rev {sweep.get('revision', '?')[:7]}"
    if sweep.get("reused_builds"):
        text += " and " + ", ".join(r[:7] for r in sweep["reused_builds"])
    if sweep.get("partial"):
        done = sweep["runs_finished"]
        text += f", partial: {done} of {done + sweep['runs_pending']} runs"
    return text + ")"


def load_runs(folder, runs):
    """Adds the folder's finished runs' profiles to `runs`; returns its sweep's title line."""
    sweep = load_sweep(folder)
    with reading(os.path.join(folder, "sweep.json")):
        title = describe(sweep)
        # The runs the summary counts: made by its build or one it reused (--reuse-build); a
        # folder may also hold another build's run, which the sweep would redo.
        builds = {sweep.get("revision")} | set(sweep.get("reused_builds", []))
        cells = [(point["index"], ", ".join(f"{k}={v}" for k, v in point["parameters"].items()
                                            if k != "composition.count"), method)
                 for point in sweep["points"] for method in point["methods"]]
    by_cell = {}
    for run_dir in finished_run_dirs([folder]):
        point, method = os.path.relpath(run_dir, folder).replace(os.sep, "/").split("/")[:2]
        by_cell.setdefault((point, method), []).append(run_dir)
    for index, label, method in cells:
        for run_dir in by_cell.get((f"point-{index}", method), []):
            run_path = os.path.join(run_dir, "run.json")
            path = os.path.join(run_dir, "report.json")
            run = load_json(run_path)
            with reading(run_path):
                if run.get("revision") not in builds:
                    continue
            report = load_json(path)
            with reading(path):
                # The curve and figures now, so a damaged profile fails while its file is named.
                profile = report["profile"]
                profile = {"curve": [float(v) for v in on_grid(profile, GRID)],
                           "sd_percent": float(profile["sd_percent"]),
                           "mean": float(profile["mean"])}
            runs.setdefault(label, {"index": index, "methods": {}})
            runs[label]["methods"].setdefault(method, []).append(profile)
    return title


def on_grid(profile, grid):
    """The profile's phi at the grid's fractional heights (linear interpolation)."""
    h, phi = profile["fractional_height"], profile["phi"]
    out = []
    for g in grid:
        if g <= h[0]:
            out.append(phi[0])
        elif g >= h[-1]:
            out.append(phi[-1])
        else:
            k = next(i for i in range(1, len(h)) if h[i] >= g)
            t = (g - h[k - 1]) / (h[k] - h[k - 1])
            out.append(phi[k - 1] + t * (phi[k] - phi[k - 1]))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", metavar="folder")
    parser.add_argument("--out", required=True)
    parser.add_argument("--table", action="store_true",
                        help="print point, method, runs, profile mean and sd%% (mean ± sd)")
    args = parser.parse_args()
    runs = {}
    titles = [load_runs(folder, runs) for folder in args.folders]
    if not runs:
        no_runs(args.folders, " of the sweep's build or one it reused")
    figure_path("--out", args.out)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(runs), 1, figsize=(6.4, 3.0 * len(runs)), squeeze=False)
    if args.table:
        print("| point | method | runs | profile mean | sd % of mean |")
        print("|---|---|---|---|---|")
    panels = sorted(runs.items(), key=lambda item: item[1]["index"])
    for ax, (label, panel) in zip(axes[:, 0], panels):
        for method, profiles in panel["methods"].items():
            curves = [p["curve"] for p in profiles]
            mean = [statistics.fmean(c[i] for c in curves) for i in range(len(GRID))]
            sd = [statistics.stdev(c[i] for c in curves) if len(curves) > 1 else 0.0
                  for i in range(len(GRID))]
            sdp = [p["sd_percent"] for p in profiles]
            spread = f" ± {statistics.stdev(sdp):.2f}" if len(sdp) > 1 else ""
            line, = ax.plot(GRID, mean, label=f"{method}: sd {statistics.fmean(sdp):.2f}{spread} %"
                            f" of mean, n={len(profiles)}")
            ax.fill_between(GRID, [m - s for m, s in zip(mean, sd)],
                            [m + s for m, s in zip(mean, sd)], color=line.get_color(), alpha=0.2)
            if args.table:
                means = [p["mean"] for p in profiles]
                print(f"| {label} | {method} | {len(profiles)} | {statistics.fmean(means):.4f} | "
                      f"{statistics.fmean(sdp):.2f}{spread} |")
        ax.set_title(label, fontsize=9)
        ax.set_ylabel("area fraction")
        ax.set_ylim(0.3, 0.9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel("fractional height")
    names = "\n".join(dict.fromkeys(titles))
    fig.suptitle(f"{names}\nband: ± sd over seeds", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
