#!/usr/bin/env bash
# The main job: the window where there is a display (serving the control network on
# 127.0.0.1:1502), else the demo's cue stills and their review page into out/.
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec build/app/previs "$@"
fi
show=${1:-venues/demo/show.json}
build/app/previs stills "$show" --out out --size 1920x1080
echo "review page: out/index.html, contact sheet: out/contact-sheet.png"
