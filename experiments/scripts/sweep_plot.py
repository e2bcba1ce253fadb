#!/usr/bin/env python3
"""Plot and tabulate a finished `beadpack sweep` (its sweep.json): metric against a parameter,
one line per method (or per value of a second parameter), mean with error bars over seeds.
A sweep still running is read from `beadpack sweep FILE --out DIR --resume --partial`'s
sweep.json: the title gives its finished and total runs, the table each point's runs.

    python3 experiments/scripts/sweep_plot.py results/vessel-size \\
        --x container.diameter --y packing_fraction.global --paper 0.018=0.56,0.035=0.58 \\
        --out results/vessel-size/phi.png --table

Several folders (the same sweep file run by method into separate --out folders, e.g. the
DEM's long points apart from the fast methods') are drawn on one set of axes; a method
that an earlier folder already holds is labelled with its folder's name (and its position in
the list, should two folders share a name).

--x      a parameter column of sweep.csv (e.g. composition.volume_fractions.S), or `point`
--y      one or more metrics (report.json / run.json dotted keys); one panel each
--series `method` (default) or another parameter column: one line per value
--bars   sd (default) or ci95 (the 95 % t interval over seeds)
--scale  multiply x by this for the axis (e.g. 1000 for mm); --xlabel names it
--paper  reference values X=Y[,X=Y...] drawn as black stars (same x units as the axis)
--table  print a Markdown table (x, series, runs, mean ± sd of each metric) on stdout

The title says the sweep's name, its setting (quick or full), the seeds per point and the
beadpack revision, so a figure can be traced to the run that made it.
"""
import argparse
import os
import sys
import textwrap

from sweep_runs import fail, figure_path, load_sweep, reading

# What --x and --series take besides the sweep's parameter columns.
BESIDES = {"--x": "point", "--series": "method"}


def parameter(point, column, option, path):
    text = point["parameters"].get(column)
    if text is None:
        fail(f"{option} {column}: {path} has no such parameter column; give "
             f"{BESIDES[option]} or one of {', '.join(sorted(point['parameters']))}")
    return text


def parameter_value(point, column, path):
    if column == "point":
        return float(point["index"])
    text = parameter(point, column, "--x", path)
    try:
        return float(text)
    except ValueError:
        return text


def collect(sweep, path, x_column, series_column, metrics, bars):
    """{series: [(x, {metric: (mean, err, n)}, runs)]} in point order."""
    lines = {}
    for point in sweep["points"]:
        x = parameter_value(point, x_column, path)
        for method, cell in point["methods"].items():
            series = method if series_column == "method" else \
                f"{method} {series_column}={parameter(point, series_column, '--series', path)}"
            values = {}
            for m in metrics:
                s = cell["metrics"].get(m)
                if s is None or s.get("mean") is None:
                    continue
                if bars == "ci95" and s.get("ci95") and s["ci95"][0] is not None:
                    err = (s["ci95"][1] - s["ci95"][0]) / 2
                else:
                    err = s.get("sd") or 0.0
                # Numbers now, so a damaged summary fails while its file is named.
                values[m] = (float(s["mean"]), float(err), s["n"])
            lines.setdefault(series, []).append((x, values, cell["runs"]))
    return lines


def fmt(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", metavar="folder",
                        help="the --out folder(s) of beadpack sweep (each holds sweep.json)")
    parser.add_argument("--x", required=True)
    parser.add_argument("--y", required=True, action="append")
    parser.add_argument("--series", default="method")
    parser.add_argument("--bars", choices=["sd", "ci95"], default="sd")
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--xlabel")
    parser.add_argument("--logx", action="store_true")
    parser.add_argument("--paper", default="")
    parser.add_argument("--out", help="PNG file to write")
    parser.add_argument("--table", action="store_true")
    args = parser.parse_args()
    paper = []
    for item in filter(None, args.paper.split(",")):
        try:
            x, y = item.split("=")
            paper.append((float(x), float(y)))
        except ValueError:
            fail(f"--paper {args.paper}: {item!r} is not X=Y, two numbers "
                 f"(e.g. --paper 0.018=0.56,0.035=0.58)")

    lines = {}
    titles = []
    for position, folder in enumerate(args.folders, 1):
        sweep = load_sweep(folder)
        path = os.path.join(folder, "sweep.json")
        with reading(path):
            for series, rows in collect(sweep, path, args.x, args.series, args.y,
                                        args.bars).items():
                if series in lines:
                    series = f"{series} ({os.path.basename(os.path.normpath(folder))})"
                if series in lines:
                    series = f"{series} #{position}"
                lines[series] = rows
            setting = sweep.get("setting", "full")
            # `beadpack sweep --resume --partial` summarises a sweep still running: say so;
            # runs kept from other builds (--reuse-build) are named after the summary's own.
            progress = ""
            if sweep.get("partial"):
                done = sweep["runs_finished"]
                progress = f", partial: {done} of {done + sweep['runs_pending']} runs"
            builds = [sweep.get("revision", "?")[:7]] + [r[:7] for r in
                                                         sweep.get("reused_builds", [])]
            titles.append(f"{sweep['name']} ({setting} setting, {len(sweep['seeds'])} seed(s) "
                          f"per point{progress}, rev {' + '.join(builds)})")
    # One line per sweep, wrapped to the figure's width.
    title = "\n".join(textwrap.fill(t, 90) for t in dict.fromkeys(titles))
    if args.out:
        figure_path("--out", args.out, make_folder=True)

    if args.table:
        header = [args.x, "method", "runs"] + args.y
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for series, rows in lines.items():
            for x, values, runs in rows:
                cells = [fmt(x * args.scale if isinstance(x, float) else x), series, str(runs)]
                for m in args.y:
                    if m in values:
                        mean, err, _ = values[m]
                        # k (~1e-10 m²) and other small figures keep their digits
                        style = ".3e" if 0 < abs(mean) < 1e-3 else ".4f"
                        cells.append(f"{mean:{style}} ± {err:{style}}")
                    else:
                        cells.append("–")
                print("| " + " | ".join(cells) + " |")

    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(len(args.y), 1, figsize=(6.4, 3.2 * len(args.y)), squeeze=False)
        for ax, metric in zip(axes[:, 0], args.y):
            for series, rows in lines.items():
                pts = [(x * args.scale, v[metric]) for x, v, _ in rows
                       if metric in v and isinstance(x, float)]
                if not pts:
                    continue
                ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts],
                            yerr=[p[1][1] for p in pts], marker="o", capsize=3, label=series)
            if paper and metric == args.y[0]:
                ax.plot([p[0] for p in paper], [p[1] for p in paper], "k*", markersize=10,
                        label="paper")
            ax.set_ylabel(metric)
            if args.logx:
                ax.set_xscale("log")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        axes[-1, 0].set_xlabel(args.xlabel or args.x)
        axes[0, 0].set_title(title + f"\nerror bars: {args.bars} over seeds", fontsize=9)
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
        print(f"sweep_plot: wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
