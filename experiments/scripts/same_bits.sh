#!/usr/bin/env bash
# Packs a fixed set of scenes with one beadpack binary, so that a refactor can be checked to
# leave every packing bit-identical: run it with the binary before and after, then
#   experiments/scripts/same_bits.sh --compare DIR_BEFORE DIR_AFTER
# which `cmp`s every packing.csv and packing.dump and exits 1 on the first difference.
#
#   experiments/scripts/same_bits.sh BINARY OUT_DIR [--threads N]
#
# The set: quick.toml and paper-mono-18mm.toml with every method; the two 35 mm paper scenes
# with deposition and ls, and the mono one with dem on 1500 beads (the whole pours take 22 min
# and more; a smaller bed in the same vessel runs every contact path, the walls and insertion;
# quick.toml is the binary dem case); quick.toml with ls in a periodic box. Seed 3 throughout (any seed would do; one is enough
# to see a changed trajectory, which diverges within a few steps).
set -euo pipefail
cd "$(dirname "$0")/../.."

if [ "${1:-}" = "--compare" ]; then
  before=$2 after=$3 status=0 compared=0
  while IFS= read -r f; do
    rel=${f#"$before"/}
    if ! cmp -s "$f" "$after/$rel"; then
      echo "differs: $rel" >&2
      status=1
    fi
    compared=$((compared + 1))
  done < <(find "$before" -name 'packing.csv' -o -name 'packing.dump' | sort)
  [ "$compared" -gt 0 ] || { echo "no packings under $before" >&2; exit 2; }
  echo "$compared files compared, $( [ $status = 0 ] && echo 'all identical' || echo 'some differ')"
  exit $status
fi

binary=${1:?usage: same_bits.sh BINARY OUT_DIR [--threads N] | --compare BEFORE AFTER}
out=${2:?usage: same_bits.sh BINARY OUT_DIR [--threads N]}
threads=${4:-2}
export OMP_NUM_THREADS=$threads
mkdir -p "$out"
scenes=experiments/scenes
run() {  # name scene method [--set ...]
  local name=$1 scene=$2 method=$3
  shift 3
  "$binary" run "$scenes/$scene" --method "$method" --seed 3 --quiet --out "$out/$name/$method" "$@"
}
for m in dem deposition ls; do
  run quick quick.toml $m
  run mono18 paper-mono-18mm.toml $m
done
run quick-periodic quick.toml ls --set ls.boundary=periodic
for s in paper-mono-35mm paper-binary-35mm-25; do
  run "$s" "$s.toml" deposition
  run "$s" "$s.toml" ls
done
run paper-mono-35mm paper-mono-35mm.toml dem --set composition.count=1500
echo "packed into $out"
