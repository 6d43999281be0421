#!/usr/bin/env bash
# Regenerates tests/data/reference/rear-lamp.json, the long-run reference of the sample lamp's
# main job that tests/apps/test_sample_lamp_values.cpp compares with: `lampyris evaluate` on
# data/lamps/rear-lamp/lamp.yaml without its image, PASSES passes of PHOTONS photons (50 times
# the test's 30 × 200 000, so its noise is a seventh of the test's and adds 1 % to the combined
# sigma), seed 1001 (the test uses 7: independent photons).
# Run it after a change that moves the sample lamp's physics (its geometry, materials or LEDs),
# never to make a failing tracer pass. About 11 minutes on 2 idle cores (4.2 µs of one core per
# photon).
#   tests/reference/make_rear_lamp_reference.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
PHOTONS=2000000
PASSES=150
SEED=1001
cmake --build "$BUILD" --target lampyris make_rear_lamp_reference
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
"$BUILD"/tests/reference/make_rear_lamp_reference --out tests/data/reference/rear-lamp.json --seed "$SEED" \
  --photons-per-pass "$PHOTONS" --passes "$PASSES" \
  --made "tests/reference/make_rear_lamp_reference.sh at $commit ($(date -u +%Y-%m-%d))"
