#!/bin/bash
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); OUTDIR=${OUTDIR:-/tmp/beadpack-scale}; mkdir -p "$OUTDIR"
# Item 4: Python module (A) against the CLI (B) on quick.toml, one run each, output written, D removed first.
cd "$OUTDIR"
B=${BEADPACK:-$ROOT/build/beadpack}; S=$ROOT/experiments/scenes/quick.toml
export PYTHONPATH=$ROOT/build/python
M=${1:-deposition}; N=${2:-10}; W=${3:-1}; TO=${4:-200}
uptime
farm-bench -n $N --warmup $W --timeout $TO \
  --vs "sh -c 'rm -rf /tmp/meas-DB && exec nice -n 5 $B run $S --method $M --seed 1 --threads 2 --out /tmp/meas-DB --quiet'" \
  -- sh -c "rm -rf /tmp/meas-DA && exec nice -n 5 /usr/bin/python3 -c \"import beadpack; s=beadpack.Scene.from_toml('$S'); beadpack.run(s, method='$M', seed=1, threads=2, out='/tmp/meas-DA')\""
uptime
# same packing either way?
python3 - <<PY
import json
a=json.load(open('/tmp/meas-DA/run.json')); b=json.load(open('/tmp/meas-DB/run.json'))
print('phi python', a['packing_fraction'], 'cli', b['packing_fraction'], 'same' if a['packing_fraction']==b['packing_fraction'] else 'DIFFERENT')
print('run.json wall_s python', a['wall_s'], 'cli', b['wall_s'])
PY
cmp /tmp/meas-DA/packing.csv /tmp/meas-DB/packing.csv && echo "packing.csv identical"
ls /tmp/meas-DA /tmp/meas-DB | tr '\n' ' '; echo
