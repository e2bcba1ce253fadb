#!/usr/bin/env python3
"""Study 8, the README's headline figure: speed against error. Reads the finished sweeps of
speed-dem.toml, speed-deposition.toml and speed-ls.toml (and, with --bed, vessel-size.toml,
the DEM's bed-size knob) and plots, per method and fidelity setting, the mean CPU time of a
run (run.json cpu_s, log axis) against the error in sensor packing fraction and in mean
coordination number (30 µm gap), both relative to the finest DEM setting (speed-dem's first
point: the scene as shipped). The Pareto front (no other setting both faster and closer) is
drawn; the dashed lines are the finest DEM's seed-to-seed sd (the noise floor: errors below
it cannot be told from zero with these seeds) and the paper's experimental scatter (3 % of φ).

    python3 experiments/scripts/speed_error.py results/speed-dem results/speed-deposition \\
        results/speed-ls [--bed results/vessel-size] --out results/speed-error.png --table

With --table it prints the Markdown table and the cheapest DEM setting whose errors in both
metrics lie within the paper's scatter (φ) and 0.2 (CN: the paper's friction sensitivity)
and whose every seed gave a packing, the setting the long sweeps use. A setting where some
runs failed (not settled by dem.max_time, or an invalid packing) is marked: its figures are
those of the runs that succeeded, and it is drawn hollow. Error bars: the sd over seeds.
"""
import argparse
import math
import os

from sweep_runs import fail, figure_path, load_sweep, reading

PHI = "packing_fraction.sensor"
CN = "coordination.all.mean"
PAPER_PHI_SCATTER = 0.03 * 0.58  # the paper's typical experimental scatter, 3 % of φ
PAPER_CN_SENSITIVITY = 0.2       # the paper: friction 0.2–0.4 moves CN by about 0.2


ALL_FAILED = []  # settings where no run gave a packing, with the first reason


def load(folder, method_filter=None):
    """The rows of the folder's sweep.json and its build's revision."""
    sweep = load_sweep(folder)
    with reading(os.path.join(folder, "sweep.json")):
        return rows_of(sweep, method_filter), sweep.get("revision", "?")[:7]


def cpu_seconds(value):
    """A run's mean CPU time, > 0 s: the speed-ups divide by it and the time axis is a log."""
    cpu = float(value)
    if not cpu > 0 or math.isinf(cpu):
        raise ValueError(f"run.cpu_s mean {value}: a CPU time is finite and > 0 s")
    return cpu


def rows_of(sweep, method_filter=None):
    rows = []
    for point in sweep["points"]:
        for method, cell in point["methods"].items():
            if method_filter and method != method_filter:
                continue
            m = cell["metrics"]
            short = {"youngs_modulus": "E", "dt_factor": "dt", "growth_rate": "rate",
                     "diameter": "D"}
            def value(v):
                try:
                    return f"{float(v):.3g}"
                except ValueError:
                    return v
            knob = ", ".join(f"{short.get(k.split('.')[-1], k.split('.')[-1])}={value(v)}"
                             for k, v in point["parameters"].items()
                             if k not in ("container.height", "composition.count"))
            if PHI not in m or "run.cpu_s" not in m:
                if cell.get("failed"):
                    ALL_FAILED.append(f"{method} {knob} ({len(cell['failed'])} runs: "
                                      f"{cell['failed'][0].split(': ', 1)[-1][:90]}…)")
                continue
            rows.append({"method": method, "knob": knob, "sweep": sweep["name"],
                         "asked": (len(sweep["seeds"]) if isinstance(sweep.get("seeds"), list)
                                   else sweep.get("seeds", m[PHI]["n"])),
                         "failed": len(cell.get("failed", [])),
                         # numbers now, so a damaged summary fails while its file is named
                         "cpu": cpu_seconds(m["run.cpu_s"]["mean"]), "phi": float(m[PHI]["mean"]),
                         "phi_sd": float(m[PHI]["sd"] or 0.0), "cn": float(m[CN]["mean"]),
                         "cn_sd": float(m[CN]["sd"] or 0.0), "n": m[PHI]["n"]})
    return rows


def pareto(rows, key):
    front, best = [], math.inf
    for r in sorted(rows, key=lambda r: r["cpu"]):
        if r[key] < best:
            front.append(r)
            best = r[key]
    return front


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dem")
    parser.add_argument("deposition")
    parser.add_argument("ls")
    parser.add_argument("--bed", help="a vessel-size sweep: the DEM's bed-size knob")
    parser.add_argument("--out")
    parser.add_argument("--table", action="store_true")
    args = parser.parse_args()

    dem_rows, revision = load(args.dem)
    rows = dem_rows + load(args.deposition)[0] + load(args.ls)[0]
    if args.bed:
        rows += [dict(r, knob="bed " + r["knob"]) for r in load(args.bed, "dem")[0]]
    if not dem_rows:
        fail(f"{os.path.join(args.dem, 'sweep.json')}: no point has {PHI} and run.cpu_s "
             f"summaries; the first that does is the reference (speed-dem's point 0)")
    if args.out:
        figure_path("--out", args.out)
    ref = dict(dem_rows[0])  # the finest DEM setting: speed-dem's point 0
    for r in rows:
        r["dphi"] = abs(r["phi"] - ref["phi"])
        r["dcn"] = abs(r["cn"] - ref["cn"])

    if args.table:
        print(f"Reference: dem {ref['knob']} (n = {ref['n']}): sensor φ {ref['phi']:.4f} ± "
              f"{ref['phi_sd']:.4f}, CN {ref['cn']:.3f} ± {ref['cn_sd']:.3f}, "
              f"{ref['cpu']:.1f} CPU s a run\n")
        print("| method | setting | runs | CPU s | sensor φ | |Δφ| | CN | |ΔCN| | speed-up |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            runs = f"{r['n']}/{r['asked']}" if r["failed"] else f"{r['n']}"
            print(f"| {r['method']} | {r['knob']} | {runs} | {r['cpu']:.2f} | "
                  f"{r['phi']:.4f} ± {r['phi_sd']:.4f} | {r['dphi']:.4f} | "
                  f"{r['cn']:.2f} ± {r['cn_sd']:.2f} | {r['dcn']:.2f} | "
                  f"{ref['cpu'] / r['cpu']:.1f}× |")
        ok = [r for r in rows if r["method"] == "dem" and not r["knob"].startswith("bed")
              and r["failed"] == 0 and r["dphi"] <= PAPER_PHI_SCATTER and r["dcn"] <= PAPER_CN_SENSITIVITY]
        if ok:
            best = min(ok, key=lambda r: r["cpu"])
            print(f"\nCheapest DEM setting within the paper's scatter (|Δφ| ≤ "
                  f"{PAPER_PHI_SCATTER:.4f}, |ΔCN| ≤ {PAPER_CN_SENSITIVITY}): {best['knob']}, "
                  f"{best['cpu']:.1f} CPU s a run, {ref['cpu'] / best['cpu']:.1f}× the finest")
        if ALL_FAILED:
            print("\nSettings where every run failed: " + "; ".join(dict.fromkeys(ALL_FAILED)))
        failing = [r for r in rows if r["failed"]]
        if failing:
            print("\nSettings with failed runs (n/asked in the table): " +
                  "; ".join(f"{r['method']} {r['knob']}: {r['failed']} of {r['asked']}"
                            for r in failing))

    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        markers = {"dem": "o", "deposition": "s", "ls": "^"}
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for ax, key, sd_key, floor, label in (
                (axes[0], "dphi", "phi_sd", PAPER_PHI_SCATTER, "|Δ sensor φ| vs finest DEM"),
                (axes[1], "dcn", "cn_sd", PAPER_CN_SENSITIVITY, "|Δ CN (30 µm gap)| vs finest DEM")):
            for method in ("dem", "deposition", "ls"):
                pts = [r for r in rows if r["method"] == method]
                if not pts:
                    continue
                colour = {"dem": "C0", "deposition": "C1", "ls": "C2"}[method]
                ax.errorbar([r["cpu"] for r in pts], [r[key] for r in pts],
                            yerr=[r[sd_key] for r in pts], fmt="none", ecolor=colour, lw=0.8)
                whole = [r for r in pts if not r["failed"]]
                part = [r for r in pts if r["failed"]]
                ax.scatter([r["cpu"] for r in whole], [r[key] for r in whole],
                           marker=markers[method], color=colour, label=method, s=36)
                if part:
                    ax.scatter([r["cpu"] for r in part], [r[key] for r in part],
                               marker=markers[method], facecolors="none", edgecolors=colour,
                               label=f"{method}, some seeds failed", s=36)
                for r in pts:
                    ax.annotate(r["knob"], (r["cpu"], r[key]), fontsize=6,
                                xytext=(3, 3), textcoords="offset points")
            front = pareto([r for r in rows if not r["failed"]], key)  # settings that always pack
            ax.plot([r["cpu"] for r in front], [r[key] for r in front], "k-", lw=1,
                    label="Pareto front")
            ax.axhline(ref[sd_key], color="grey", ls="--", lw=1, label="finest DEM seed sd")
            ax.axhline(floor, color="red", ls=":", lw=1,
                       label="paper scatter" if key == "dphi" else "paper's friction effect")
            ax.set_xscale("log")
            ax.set_xlabel("CPU s per run (run.json cpu_s)")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        seeds = sorted({r["asked"] for r in rows})
        fig.suptitle(f"speed against error, paper-mono-35mm (4,500 beads), "
                     f"{'/'.join(map(str, seeds))} seeds a setting (bars: sd over seeds), "
                     f"rev {revision}", fontsize=9)
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
