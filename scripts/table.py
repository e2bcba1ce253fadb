#!/usr/bin/env python3
"""Side-by-side table of the runs in a folder: python3 scripts/table.py DIR METHOD..."""
import json
import os
import sys


def get(d, path):
    for key in path.split("."):
        if not isinstance(d, dict) or key not in d:
            return None
        d = d[key]
    return d


def fmt(v, spec):
    return format(v, spec) if isinstance(v, (int, float)) and not isinstance(v, bool) else "-"


def main():
    root, methods = sys.argv[1], sys.argv[2:]
    rows = []
    for m in methods:
        run_path = os.path.join(root, m, "run.json")
        if not os.path.exists(run_path):
            log = os.path.join(root, m + ".log")
            reason = "not built" if os.path.exists(log) and "not built yet" in open(log).read() else "failed"
            rows.append([m, reason, "", "", "", "", ""])
            continue
        run = json.load(open(run_path))
        rep = json.load(open(os.path.join(root, m, "report.json")))
        # N_LL: the large species' own pair ("L-L" in the paper's scenes).
        pairs = [k for k in (rep.get("coordination") or {}) if "-" in k and k.split("-")[0] == k.split("-")[1]]
        ll = "L-L" if "L-L" in pairs else (pairs[0] if pairs else None)
        rows.append([m, fmt(get(rep, "packing_fraction.global"), ".4f"),
                     fmt(get(rep, "packing_fraction.sensor"), ".4f"),
                     fmt(get(rep, "coordination.all.mean"), ".2f"),
                     fmt(get(rep, f"coordination.{ll}.mean") if ll else None, ".2f"),
                     str(run.get("particles", "-")), fmt(run.get("wall_s"), ".2f")])
    head = ["method", "phi global", "phi sensor", "mean CN", "N_LL", "particles", "wall s"]
    widths = [max(len(str(r[i])) for r in rows + [head]) for i in range(len(head))]
    line = lambda r: "  ".join(str(c).rjust(w) for c, w in zip(r, widths))
    print(line(head))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r))


if __name__ == "__main__":
    main()
