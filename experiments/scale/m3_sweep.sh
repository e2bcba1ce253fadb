#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 3a: 2-rank MPI sweep (A) against the serial sweep (B, 2 runs at once) on $HERE/small.toml (16 runs).
cd "$OUTDIR"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
B=${BEADPACK:-$ROOT/build/beadpack}
uptime
farm-bench -n 5 --warmup 1 --timeout 300 \
  --vs "nice -n 5 $B sweep $HERE/small.toml --out /tmp/meas-D2 --quiet --overwrite" \
  -- nice -n 5 mpiexec -n 2 --oversubscribe $B sweep $HERE/small.toml --out /tmp/meas-D1 --quiet --overwrite
uptime
python3 $HERE/cmp_json.py /tmp/meas-D1/sweep.json /tmp/meas-D2/sweep.json > cmp_sweep.raw
head -1 cmp_sweep.raw; echo "non-timing differences: $(grep -c OTHER cmp_sweep.raw)"
cmp <(cut -d, -f1-3 /tmp/meas-D1/sweep.csv) <(cut -d, -f1-3 /tmp/meas-D2/sweep.csv) && echo "sweep.csv first 3 columns identical"
