#!/usr/bin/env bash
# The `pathlab compare` pages of README.md and docs/comparisons.md, and their screenshots
# (docs/images/compare-*.png, cut off below --max-height: the images, the error table and the
# error maps). Needs ../shared/scenes (cornell-box, veach-mis) and headless Chromium.
# Usage: scripts/compare-figures.sh [SECONDS]   (default 20 s per integrator for the Cornell box,
# half that for the others; run from the checkout after `make demo`)
set -euo pipefail
cd "$(dirname "$0")/.."
T=${1:-20}
P=${PATHLAB:-build/pathlab}
SH=../shared/scenes
OUT=out/compare-figures
mkdir -p "$OUT" docs/images
shot() {  # page, png, max height
  python3 scripts/headless_browser.py screenshot "$1" "$2" --width 1280 --max-height "$3"
}

# 1. The issue's command: the Cornell box at its own 1024x1024, path vs lighttracer vs bdpt.
$P compare $SH/cornell-box/scene.pbrt --integrators path,lighttracer,bdpt --time "$T" \
  --ref $SH/cornell-box/reference.exr -o out/compare
shot out/compare/index.html docs/images/compare-cornell-box.png 1500

# 2. The glass sphere: scenes/demo (a Cornell-like room with a glass sphere), no reference.
$P compare scenes/demo/scene.pbrt --integrators path,lighttracer,bdpt,vcm --time $((T / 2)) \
  --resolution 256x256 -o "$OUT/demo"
shot "$OUT/demo/index.html" docs/images/compare-demo.png 1100

# 3. scenes/veach-bidir: light reaches the room only via the ceiling. Reference: 1024-spp BDPT.
$P render scenes/veach-bidir/scene.pbrt --resolution 128x128 --spp 1024 --seed 1000 \
  -o "$OUT/veach-bidir-ref.exr" --quiet
$P compare scenes/veach-bidir/scene.pbrt --integrators path,bdpt,vcm --time $((T / 2)) \
  --resolution 128x128 --ref "$OUT/veach-bidir-ref.exr" -o "$OUT/veach-bidir"
shot "$OUT/veach-bidir/index.html" docs/images/compare-veach-bidir.png 1150

# 4. veach-mis: MIS against its two techniques alone (Veach thesis fig. 9.2).
$P compare $SH/veach-mis/scene.pbrt --integrators path,path:strategy=light,path:strategy=bsdf \
  --time $((T / 2)) --resolution 640x360 --ref $SH/veach-mis/reference.exr -o "$OUT/veach-mis"
shot "$OUT/veach-mis/index.html" docs/images/compare-veach-mis.png 1250
