#!/usr/bin/env bash
# The VCM figures of README.md and docs/vcm.md (what they show and the numbers: docs/vcm.md):
#  - scenes/sds-glass at equal time (path, bdpt, vcm; SECONDS each, one after the other), their
#    errors against scenes/sds-glass/reference.exr, and the PNGs docs/images/sds-*.png;
#  - the connection and merging technique grids of vcm on the same scene.
# Usage: scripts/vcm-figures.sh [SECONDS] [SEED]   (default 20 s, seed 7; run from the checkout)
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-20}
SEED=${2:-7}
P=build/pathlab
S=scenes/sds-glass/scene.pbrt
OUT=out/vcm-figures
mkdir -p "$OUT" docs/images
for I in path bdpt vcm; do
  $P render $S --integrator $I --maxdepth 10 --time "$SECONDS_EACH" --seed "$SEED" \
    -o "$OUT/sds-$I.exr" --stats "$OUT/sds-$I.json" --quiet
  echo "== $I, $SECONDS_EACH s"
  $P diff "$OUT/sds-$I.exr" scenes/sds-glass/reference.exr
  $P convert "$OUT/sds-$I.exr" "docs/images/sds-$I.png" --exposure 2
done
$P convert scenes/sds-glass/reference.exr docs/images/sds-reference.png --exposure 2
# Length 6 holds the SDS paths E S S D S S L (merged at D, x_3).
$P render $S --spp 256 --seed "$SEED" --write-techniques "$OUT/techniques" \
  --set techniquesmaxlength=6 -o "$OUT/sds-vcm-256.exr" --quiet
cp "$OUT/techniques/vcm_merge_techniques_weighted.png" docs/images/vcm-merge-techniques-sds.png
cp "$OUT/techniques/vcm_connect_techniques_weighted.png" docs/images/vcm-connect-techniques-sds.png
