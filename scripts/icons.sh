#!/usr/bin/env bash
# Renders the application icon assets/icon/cg-workbench.svg into the PNGs beside it
# (cg-workbench-16.png ... cg-workbench-512.png; the window uses the 256 px one).
# Needs rsvg-convert (Debian: apt-get install librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")/../assets/icon"

command -v rsvg-convert >/dev/null || {
  echo "icons.sh: rsvg-convert is missing (apt-get install librsvg2-bin)" >&2
  exit 1
}
for size in 16 32 48 64 128 256 512; do
  rsvg-convert --width "$size" --height "$size" --format png \
    --output "cg-workbench-$size.png" cg-workbench.svg
done
ls -l cg-workbench-*.png
