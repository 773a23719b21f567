#!/usr/bin/env bash
# Trains the built-in wrist model, resources/hand/wrist_model.yaml.gz (see core/tracking/wrist_model.h):
# `triact train-wrist` on 128 synthetic sequences of persons and viewpoints of their own
# (w_NN: seed 4000 + NN, person 400 + NN, viewpoint 400 + NN, 320 frames; w_33 to w_64 and the
# even ones of w_65 to w_128 with an interruption, the hand to the face or the toolbox) and the
# benchmark set's two training sequences (train_01, train_02, as synth-set makes them). None of
# the benchmark's tracking or test sequences, persons or viewpoints is among them. Sequences
# already in WORK_DIR are used as they are.
# Usage: scripts/train-wrist-model.sh [WORK_DIR] [OUT]   (about 70 minutes on 2 cores; 40 when the sequences are there)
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
for n in $(seq 1 128); do
  # w_33 to w_64 with an interruption; of w_65 to w_128 every other one.
  interruptions=0
  if { [ "$n" -gt 32 ] && [ "$n" -le 64 ]; } || { [ "$n" -gt 64 ] && [ $((n % 2)) -eq 0 ]; }; then interruptions=1; fi
  dir=$(printf "%s/w_%02d" "$WORK" "$n")
  synth "$dir" --seed $((4000 + n)) --person $((400 + n)) --viewpoint $((400 + n)) --frames 320 \
    --interruptions "$interruptions"
  seqs+=("$dir")
done
synth "$WORK/train_01" --seed 2000 --person 100 --viewpoint 0 --frames 640 --interruptions 1
synth "$WORK/train_02" --seed 2001 --person 101 --viewpoint 200 --frames 640 --interruptions 1
"$BIN" train-wrist "${seqs[@]}" "$WORK/train_01" "$WORK/train_02" --out "$OUT" --progress
