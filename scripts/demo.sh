#!/usr/bin/env bash
# Installs what is needed, builds (Release), generates the default synthetic sequence if it
# is not there, runs the pipeline on it (scene flow, tracking, recognition with the built-in
# model; results in SEQ/triact/) and opens it in the workbench window. Without a display it
# says so and prints the scores of the run instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
SEQ=${1:-data/demo}
if [ ! -f "$SEQ/rig.yaml" ]; then
  echo "demo: generating the default synthetic sequence in $SEQ" >&2
  build/app/triact synth "$SEQ" --progress
fi
echo "demo: running the pipeline on $SEQ (results in $SEQ/triact/)" >&2
build/app/triact run "$SEQ" --progress
if [ -n "${DISPLAY:-}" ] && [ -x build/app/triact-gui ]; then
  exec build/app/triact-gui "$SEQ"
fi
echo "demo: no display (DISPLAY is not set): running headless instead of opening the window" >&2
build/app/triact info "$SEQ"
echo "demo: the run scored against the ground truth (hand tracking, Fig. 5; recognition, Table 1):" >&2
build/app/triact eval "$SEQ"
