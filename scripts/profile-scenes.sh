#!/usr/bin/env bash
# Where the time goes (docs/benchmarks.md): each shared scene rendered by the path tracer at 1/4
# resolution, 16 spp, under a sampling profiler (perf from Debian's linux-perf: `apt-get install
# linux-perf`; not a build dependency), its self time summed into buckets by
# scripts/profile_buckets.py. The load phase (parse, PLY, textures, BVH) is in the profile too;
# --stats gives its wall time separately.
# Usage: scripts/profile-scenes.sh [SPP]   (from the checkout, after make build)
set -euo pipefail
cd "$(dirname "$0")/.."
SPP=${1:-16}
P=build/pathlab
SH=../shared/scenes
OUT=out/profile
mkdir -p "$OUT"
command -v perf >/dev/null || { echo "profile-scenes: perf not found (apt-get install linux-perf)"; exit 1; }
header=--header
for entry in cornell-box:256x256 staircase:180x320 material-testball:320x180 classroom:320x180 \
             spaceship:320x180 dining-room:240x135; do
  name=${entry%%:*}
  res=${entry#*:}
  [ -f "$SH/$name/scene.pbrt" ] || { echo "$name: not found, skipped" >&2; continue; }
  perf record -q -e cpu-clock -F 999 -o "$OUT/$name.perf.data" -- \
    $P render "$SH/$name/scene.pbrt" --integrator path --resolution "$res" --spp "$SPP" \
    -o "$OUT/$name.exr" --stats "$OUT/$name.json" --quiet 2>/dev/null
  perf report -i "$OUT/$name.perf.data" --no-children --sort dso,sym --stdio -q 2>/dev/null |
    python3 scripts/profile_buckets.py "$name" $header
  header=
done
