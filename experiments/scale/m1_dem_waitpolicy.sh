#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Side check: DEM 2000 beads, --threads 2, with OMP_WAIT_POLICY=passive (vs default, see m1_cli.raw)
OMP_WAIT_POLICY=passive $HERE/m1_cli.sh dem 2000 2
