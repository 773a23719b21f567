#!/usr/bin/env bash
# Makes a validation set for tuning stage 3 without the benchmark's test sequences: VAL_DIR/val_NN
# (10 sequences like the test ones, 420 frames with an interruption each) by persons and
# viewpoints of their own (seed 5000 + NN, person 600 + NN, viewpoint 600 + NN): none of the
# benchmark set's, nor of the wrist model's training sequences (scripts/train-wrist-model.sh).
# Sequences already complete in VAL_DIR are kept. Then, for example:
#   for s in VAL_DIR/val_*; do build/app/triact run "$s"; done; build/app/triact eval VAL_DIR/val_*
# Usage: scripts/make-validation-set.sh [VAL_DIR] [COUNT]   (about 2 minutes for 10 on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TRIACT:-build/app/triact}
VAL=${1:-/tmp/triact-validation}
COUNT=${2:-10}
mkdir -p "$VAL"
for n in $(seq 1 "$COUNT"); do
  dir=$(printf "%s/val_%02d" "$VAL" "$n")
  if [ -f "$dir/synth.json" ] && grep -q '"complete": true' "$dir/synth.json"; then continue; fi
  "$BIN" synth "$dir" --seed $((5000 + n)) --person $((600 + n)) --viewpoint $((600 + n)) --frames 420 \
    --interruptions 1 >/dev/null
done
echo "validation set: $COUNT sequences in $VAL"
