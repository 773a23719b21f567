#!/usr/bin/env bash
# Runs the same scenes with the rig upright, upside down (--roll 180) and with its partners on
# the other sides (cam1 left, cam2 above), then scores each mounting with triact eval.
# Usage: scripts/mounting-invariance.sh [OUT] [SCENES]   (default /tmp/triact-mounting, 6 scenes
#   of the benchmark's test kind; about a minute per scene and mounting on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TRIACT:-build/app/triact}
OUT=${1:-/tmp/triact-mounting}
SCENES=${2:-6}
for n in $(seq 1 "$SCENES"); do
  base=(--seed $((3000 + n - 1)) --person $((300 + (n - 1) % 8)) --viewpoint $((300 + n - 1)) --frames 420 --interruptions 1)
  for m in upright roll180 other; do
    case $m in
      upright) extra=() ;;
      roll180) extra=(--roll 180) ;;
      other) extra=(--partner-side left --vertical-partner above) ;;
    esac
    dir=$(printf "%s/%s/s%02d" "$OUT" "$m" "$n")
    [ -f "$dir/triact/segments.csv" ] && continue
    "$BIN" synth "$dir" "${base[@]}" "${extra[@]}" >/dev/null
    "$BIN" run "$dir" >/dev/null
  done
done
for m in upright roll180 other; do
  echo "== $m"
  "$BIN" eval "$OUT/$m"/s* --json "$OUT/$m.json" | sed -n '1,/^over the/p;/^frame accuracy/p'
done
