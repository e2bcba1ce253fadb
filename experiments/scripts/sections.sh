#!/usr/bin/env bash
# Study 7 (the paper's Fig. 7): mid-height sections of a finished sweep's packings, seed 1 of
# every point and method, as SVG (beadpack section) and PNG (scripts/plot.py section).
#
#   experiments/scripts/sections.sh BEADPACK results/small-fraction [OUT]
# writes OUT/point-<i>-<method>/section-*.{svg,json,png} (OUT defaults to SWEEP/sections) and
# OUT/sections.png, every section on one sheet (a row per point, a column per method).
set -euo pipefail
if [ $# -lt 2 ]; then echo "usage: $0 BEADPACK SWEEP_DIR [OUT]" >&2; exit 2; fi
bin=$1; sweep=$2; out=${3:-$2/sections}
here=$(cd "$(dirname "$0")/../.." && pwd)
python=python3; [ -x /usr/bin/python3 ] && python=/usr/bin/python3
for run in "$sweep"/point-*/*/seed-1; do
  [ -f "$run/run.json" ] || continue
  point=$(basename "$(dirname "$(dirname "$run")")"); method=$(basename "$(dirname "$run")")
  # The container from the run's own resolved scene, as `section --container` takes it.
  container=$("$python" -c '
import json, sys
c = json.load(open(sys.argv[1]))["scene"]["container"]
if c["shape"] == "cylinder":
    print("cylinder:%r,%r" % (c["diameter"], c["height"]))
else:
    print("box:" + ",".join(repr(v) for v in c["size"]))' "$run/run.json")
  dest=$out/$point-$method
  rm -rf "$dest"
  "$bin" section "$run/packing.csv" --container "$container" --z 0.5 --fractional --out "$dest"
  "$python" "$here/scripts/plot.py" section "$dest"
done
"$python" - "$out" "$sweep" <<'PY'
import glob, json, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
out, sweep = sys.argv[1], sys.argv[2]
with open(os.path.join(sweep, "sweep.json")) as f:
    meta = json.load(f)
methods = meta["methods"]
points = meta["points"]
fig, axes = plt.subplots(len(points), len(methods), figsize=(3.2 * len(methods), 3.2 * len(points)),
                         squeeze=False)
for i, point in enumerate(points):
    label = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in point["parameters"].items())
    for j, method in enumerate(methods):
        ax = axes[i][j]
        ax.axis("off")
        pngs = sorted(glob.glob(os.path.join(out, f"point-{point['index']}-{method}", "*.png")))
        if pngs:
            ax.imshow(mpimg.imread(pngs[0]))
        ax.set_title(f"{method}: {label}", fontsize=7)
fig.suptitle(f"{meta['name']} ({meta.get('setting', '?')} setting, seed 1, rev "
             f"{meta.get('revision', '?')[:7]}): mid-height sections", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(out, "sections.png"), dpi=110)
PY
echo "sections: $out (sheet: $out/sections.png)"
