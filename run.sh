#!/usr/bin/env bash
# The main job: the window where there is a display, else the demo's cue stills into out/.
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec build/app/previs "$@"
fi
mkdir -p out
show=${1:-venues/demo/show.json}
for camera in foh side top; do
  build/app/previs render "$show" --camera "$camera" --size 1920x1080 --out "out/demo-$camera.png"
done
