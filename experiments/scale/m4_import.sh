#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 4: import time of the module alone: python3 -c 'import beadpack' (A) against python3 -c 'pass' (B)
export PYTHONPATH=$ROOT/build/python
uptime
farm-bench -n 20 --warmup 2 --timeout 100 --vs "nice -n 5 /usr/bin/python3 -c pass" -- nice -n 5 /usr/bin/python3 -c "import beadpack"
