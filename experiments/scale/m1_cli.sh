#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 1: peak RSS of `beadpack run` (pack + analysis) for one method and bead count.
# usage: m1_cli.sh METHOD N THREADS  -> appends one line to m1_cli.raw:
#   method N threads diameter height peakRSS_KiB wall_s user_s sys_s run.wall_s run.cpu_s phi uptime-load
set -e
B=${BEADPACK:-$ROOT/build/beadpack}
S=$ROOT/experiments/scenes/paper-mono-35mm.toml
M=$1; N=$2; T=${3:-2}
if [ "$M" = dem ]; then D=${DEM_D:-0.035}; H=$(python3 -c "print(round(1.6e-5*$N*(0.035/$D)**2+0.02,4))"); EXTRA="--set dem.dt_factor=0.1"
else D=0.1; H=$(python3 -c "print(round(max(1.6e-6*$N,0.01),4))"); EXTRA=""; fi
OUT=$OUTDIR/m1/run-$M-$N-t$T
rm -rf $OUT
TF=$(mktemp)
/usr/bin/time -o $TF -f '%M %e %U %S' nice -n 5 $B run $S --method $M --seed 1 --threads $T --out $OUT --quiet \
  --set composition.count=$N --set container.diameter=$D --set container.height=$H $EXTRA
RJ=$(python3 -c "import json;r=json.load(open('$OUT/run.json'));print(r['wall_s'],r['cpu_s'],round(r['packing_fraction'],5))")
echo "$M $N $T $D $H $(cat $TF) $RJ load:$(cut -d' ' -f1-3 /proc/loadavg)" | tee -a $OUTDIR/m1_cli.raw
rm -f $TF $OUT/packing.vtk $OUT/packing.dump $OUT/packing.csv
