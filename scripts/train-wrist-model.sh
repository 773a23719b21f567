#!/usr/bin/env bash
# Trains the built-in wrist model, resources/hand/wrist_model.yaml.gz (see core/tracking/wrist_model.h):
# `triact train-wrist` on 64 synthetic sequences of persons and viewpoints of their own
# (w_NN: seed 40NN, person 4NN, viewpoint 4NN, 320 frames; w_33 to w_64 with an interruption,
# the hand to the face or the toolbox) and the benchmark set's two training sequences
# (train_01, train_02, as synth-set makes them). None of the benchmark's tracking or test
# sequences is among them. Sequences already in WORK_DIR are used as they are.
# Usage: scripts/train-wrist-model.sh [WORK_DIR] [OUT]   (about 35 minutes on 2 cores; 20 when the sequences are there)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TRIACT:-build/app/triact}
WORK=${1:-/tmp/triact-wrist-training}
OUT=${2:-resources/hand/wrist_model.yaml.gz}
mkdir -p "$WORK"
synth() {  # DIR ARGS...: unless DIR holds a complete sequence already
  local dir=$1
  shift
  [ -f "$dir/synth.json" ] && grep -q '"complete": true' "$dir/synth.json" && return 0
  "$BIN" synth "$dir" "$@" >/dev/null
}
seqs=()
for n in $(seq -w 1 64); do
  interruptions=0
  [ "$n" -gt 32 ] && interruptions=1
  synth "$WORK/w_$n" --seed "40$n" --person "4$n" --viewpoint "4$n" --frames 320 --interruptions "$interruptions"
  seqs+=("$WORK/w_$n")
done
synth "$WORK/train_01" --seed 2000 --person 100 --viewpoint 0 --frames 640 --interruptions 1
synth "$WORK/train_02" --seed 2001 --person 101 --viewpoint 200 --frames 640 --interruptions 1
"$BIN" train-wrist "${seqs[@]}" "$WORK/train_01" "$WORK/train_02" --out "$OUT" --progress
