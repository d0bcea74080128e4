#!/usr/bin/env bash
# Renders scenes/sds-glass/reference.exr, the long reference of tests/integrators/vcm_sds_test.cpp
# and of the SDS table in docs/vcm.md: vcm, 4096 iterations at 128x128 (one light path per pixel,
# the default radius shrinking with alpha = 0.75), seed 1000 — about 10 minutes on 2 cores.
# Consistency check (docs/vcm.md): an unbiased 2048-spp BDPT render has mean ratio ~1 to it.
set -euo pipefail
cd "$(dirname "$0")"
../../build/pathlab render scene.pbrt --spp 4096 --seed 1000 -o reference.exr "$@"
