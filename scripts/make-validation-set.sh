#!/usr/bin/env bash
# Makes a validation set for tuning without the benchmark's sequences, by persons and viewpoints
# of their own: none of the benchmark set's, nor of the wrist model's training sequences
# (scripts/train-wrist-model.sh). Sequences already complete in VAL_DIR are kept.
# - For stage 3 (default): VAL_DIR/val_NN, 10 sequences like the test ones, 420 frames with an
#   interruption each (seed 5000 + NN, person 600 + NN, viewpoint 600 + NN). Then, for example:
#     for s in VAL_DIR/val_*; do build/app/triact run "$s"; done; build/app/triact eval VAL_DIR/val_*
# - For stage 2 (--tracking): VAL_DIR/v_NN, 8 sequences like the tracking ones, 320 frames
#   without interruptions (seed 7000 + NN, person 700 + NN, viewpoint 700 + NN). Then:
#     for s in VAL_DIR/v_*; do build/app/triact run "$s" --model none; done; build/app/triact eval VAL_DIR/v_*
# Usage: scripts/make-validation-set.sh [--tracking] [VAL_DIR] [COUNT]
#   (about 2 minutes for 10 on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TRIACT:-build/app/triact}
tracking=0
if [ "${1:-}" = "--tracking" ]; then
  tracking=1
  shift
fi
if [ "$tracking" = 1 ]; then
  VAL=${1:-/tmp/triact-tracking-validation}
  COUNT=${2:-8}
  prefix=v seed=7000 who=700 frames=320 interruptions=0
else
  VAL=${1:-/tmp/triact-validation}
  COUNT=${2:-10}
  prefix=val seed=5000 who=600 frames=420 interruptions=1
fi
mkdir -p "$VAL"
for n in $(seq 1 "$COUNT"); do
  dir=$(printf "%s/%s_%02d" "$VAL" "$prefix" "$n")
  if [ -f "$dir/synth.json" ] && grep -q '"complete": true' "$dir/synth.json"; then continue; fi
  "$BIN" synth "$dir" --seed $((seed + n)) --person $((who + n)) --viewpoint $((who + n)) --frames "$frames" \
    --interruptions "$interruptions" >/dev/null
done
echo "validation set: $COUNT sequences in $VAL"
