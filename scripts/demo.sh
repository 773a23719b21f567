#!/usr/bin/env bash
# Installs what is needed, builds (Release), generates the default synthetic sequence if it
# is not there, and opens it in the workbench window. Without a display it says so and runs
# the same job headless, printing a short report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
SEQ=${1:-data/demo}
if [ ! -f "$SEQ/rig.yaml" ]; then
  echo "demo: generating the default synthetic sequence in $SEQ" >&2
  build/app/triact synth "$SEQ" --progress
fi
if [ -n "${DISPLAY:-}" ] && [ -x build/app/triact-gui ]; then
  exec build/app/triact-gui "$SEQ"
fi
echo "demo: no display (DISPLAY is not set): running headless instead of opening the window" >&2
build/app/triact info "$SEQ"
echo "demo: stage 1 (scene flow, moving objects) on every 30th frame against the ground truth:" >&2
build/app/triact sceneflow "$SEQ" --every 30
