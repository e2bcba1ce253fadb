#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 3b: 2-rank MPI compare (A) against the serial compare (B) on quick.toml, deposition+ls x 4 seeds;
# then: mpiexec start-up alone (2 ranks of `beadpack --version` against one plain `beadpack --version`).
cd "$OUTDIR"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
B=${BEADPACK:-$ROOT/build/beadpack}; S=$ROOT/experiments/scenes/quick.toml
uptime
farm-bench -n 5 --warmup 1 --timeout 200 \
  --vs "nice -n 5 $B compare $S --methods deposition,ls --seeds 4 --out /tmp/meas-C2 --quiet --overwrite" \
  -- nice -n 5 mpiexec -n 2 --oversubscribe $B compare $S --methods deposition,ls --seeds 4 --out /tmp/meas-C1 --quiet --overwrite
uptime
python3 $HERE/cmp_json.py /tmp/meas-C1/compare.json /tmp/meas-C2/compare.json > cmp_compare.raw
head -1 cmp_compare.raw; echo "non-timing differences: $(grep -c OTHER cmp_compare.raw)"
farm-bench -n 10 --warmup 1 --timeout 100 --vs "nice -n 5 $B --version" -- nice -n 5 mpiexec -n 2 --oversubscribe $B --version
uptime
