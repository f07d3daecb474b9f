#!/usr/bin/env bash
# Renders the hicolor PNG icons from the window's SVG icon (resources/icons/footnav.svg),
# the single source of the artwork. Run it after the SVG changes and commit the PNGs:
# the build does not need librsvg (apt-get install librsvg2-bin provides rsvg-convert).
set -euo pipefail
cd "$(dirname "$0")"
svg=../resources/icons/footnav.svg
for size in 16 22 24 32 48 64 128 256; do
  mkdir -p "icons/$size"
  rsvg-convert --width "$size" --height "$size" --keep-aspect-ratio \
    --output "icons/$size/io.github.footnav.Footnav.png" "$svg"
done
