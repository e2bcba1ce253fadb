#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 1 side: --threads 2 (A) against --threads 1 (B), whole `beadpack run` (pack + analysis).
# usage: m1_threads.sh METHOD N RUNS TIMEOUT   (same scene sizing as m1_cli.sh)
B=${BEADPACK:-$ROOT/build/beadpack}; S=$ROOT/experiments/scenes/paper-mono-35mm.toml
M=$1; N=$2; R=${3:-3}; TO=${4:-300}
if [ "$M" = dem ]; then D=0.035; H=$(python3 -c "print(round(1.6e-5*$N+0.02,4))"); EXTRA="--set dem.dt_factor=0.1"
else D=0.1; H=$(python3 -c "print(round(max(1.6e-6*$N,0.01),4))"); EXTRA=""; fi
C="$B run $S --method $M --seed 1 --out /tmp/meas-T --quiet --set composition.count=$N --set container.diameter=$D --set container.height=$H $EXTRA"
uptime
farm-bench -n $R --warmup 0 --timeout $TO --vs "nice -n 5 $C --threads 1" -- nice -n 5 $C --threads 2
uptime
