#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# driver: m1_py.sh METHOD N THREADS -> appends to m1_py.raw
cd "$OUTDIR"
PYTHONPATH=$ROOT/build/python nice -n 5 /usr/bin/python3 m1_py.py "$@" | tee -a m1_py.raw
