#!/usr/bin/env python3
"""Issue 14's comparison table: report.json figures of beadpack packings beside the seed
paper's (Hassan et al., ../shared/seed): `paper_table.py LABEL=report.json ...` prints a
Markdown table, one column per report, the paper's value in the last column.

A figure a report does not hold (an observable it did not compute) prints as "–". Bad input
(an argument not LABEL=FILE, a file missing or not a beadpack report.json) exits with code 2.
"""
import sys

from sweep_runs import fail, load_json, reading

# (label, JSON path, the paper's figure for the mono / 25 % binary bed, or "")
ROWS = [
    ("particles", "particles", ""),
    ("φ global", "packing_fraction.global", "0.58 mono 35 mm / 0.56 18 mm / 0.65 at 25 %"),
    ("φ sensor", "packing_fraction.sensor", ""),
    ("φ sensor, L", "packing_fraction.species.L.sensor", ""),
    ("φ sensor, S", "packing_fraction.species.S.sensor", ""),
    ("profile sd, % of mean", "profile.sd_percent", "1.6 mono, 1.8 at 25 % (model)"),
    ("metal relative density", "metal.relative_density", "slightly below 1 − φ (Table 2)"),
    ("uninfiltrated fraction", "metal.uninfiltrated_fraction", ""),
    ("CN all, 30 µm gap", "coordination.all.mean", "6.3–6.5 mono"),
    ("CN all, exact", "coordination_exact.all.mean", "5.6 ± 1.45 mono"),
    ("N L-L", "coordination.L-L.mean", "2.1 ± 1.12 at 50 %"),
    ("N L-S", "coordination.L-S.mean", "26 ± 4.5 at 50 %"),
    ("share of L windows to L", "windows.L-L.fraction", "0.21 at 25 %"),
    ("window/pore ratio, L", "windows.pore_ratio.L.mean", "0.17 (measured)"),
    ("window/pore ratio, S", "windows.pore_ratio.S.mean", "0.28 (measured)"),
    ("window radius L-L, µm", "windows.L-L.radius_mean", ""),
    ("L-L window model bounds, µm", "windows.L-L.model_bounds", ""),
    ("CN all at gap 0 / 30 / 60 µm", "coordination_vs_gap", ""),
    ("permeability k, m²", "permeability.k", ""),
    ("share of pores that carry flow", "permeability.flowing_pore_fraction", ""),
    ("Q6 global", "order.Q6", ""),
    ("fabric F_zz − 1/3", "fabric.deviator_zz", ""),
    ("rattlers L (< 4 exact contacts)", "rattlers.L.fraction", ""),
    ("Lacey index", "lacey.index", ""),
    ("local φ (Laguerre) L, mean", "tessellation.L.mean", ""),
    ("local φ (Laguerre) S, mean", "tessellation.S.mean", ""),
]


def get(report, path):
    node = report
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def cvg(report):
    c = report.get("coordination_vs_gap")
    if not c:
        return None
    out = []
    for target in (0.0, 30e-6, 60e-6):
        k = min(range(len(c["gaps"])), key=lambda i: abs(c["gaps"][i] - target))
        out.append(c["all"]["mean"][k])
    return out


def show(label, value):
    if value is None:
        return "–"
    if isinstance(value, list):
        scale = 1e6 if label.endswith(", µm") else 1.0
        return " / ".join("–" if v is None else f"{v * scale:.3g}" for v in value)
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if label.endswith(", µm"):
            return f"{value * 1e6:.1f}"
        return f"{value:.3g}" if abs(value) < 0.01 and value != 0 else f"{value:.3f}"
    return str(value)


def main(argv):
    bad = [a for a in argv[1:] if "=" not in a or a.startswith("=")]
    if len(argv) < 2 or bad:
        fail(f"{bad[0] + ': ' if bad else ''}expected LABEL=report.json arguments, "
             f"e.g. paper_table.py 'dem 35 mm=results/run/report.json' [LABEL=report.json ...]")
    columns = []  # (label, that report's cell of every row)
    for arg in argv[1:]:
        label, path = arg.split("=", 1)
        report = load_json(path)
        with reading(path):
            columns.append((label, [show(name, cvg(report) if key == "coordination_vs_gap"
                                         else get(report, key)) for name, key, _ in ROWS]))
    print("| figure | " + " | ".join(l for l, _ in columns) + " | paper |")
    print("|---" * (len(columns) + 2) + "|")
    for row, (label, _, paper) in enumerate(ROWS):
        cells = [column[row] for _, column in columns]
        if all(c == "–" for c in cells):
            continue
        print(f"| {label} | " + " | ".join(cells) + f" | {paper} |")


if __name__ == "__main__":
    main(sys.argv)
