#!/usr/bin/env bash
# Benchmark: `lampyris run` on 1 and 2 MPI ranks (and 1 rank on 2 threads) on the same
# closed mirror sphere; ray segments per second of tracing (run.json: the segments every rank
# traced over the far field's seconds, start-up and output excluded).
#   tests/bench/scaling/bench_ranks.sh BUILD/apps/lampyris [PHOTONS_PER_PASS] [PASSES]
set -euo pipefail
exe=${1:?usage: bench_ranks.sh path/to/lampyris [photons_per_pass] [passes]}
photons=${2:-100000}
passes=${3:-4}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/scene.yaml" <<YAML
version: 1
geometry:
  - {name: shell, shape: {type: sphere, center: [0, 0, 0], radius: 50}, material: al}
materials:
  al: {type: mirror, reflectance: 0.9}
sources:
  - {name: led, position: [3, -2, 1], axis: [0.2, 0.3, 1], emitter_mm: [1, 1], flux_lm: 10, distribution: lambertian,
     spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-30, 30, 1], v_deg: [-20, 20, 1]}
trace: {photons_per_pass: $photons, min_passes: $passes, max_passes: $passes, target_noise: 0.0001, max_seconds: 1000}
YAML
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun+=(--allow-run-as-root)
rate() {  # segments per second from run.json
  local json=$1
  local segs secs
  segs=$(grep -o '"segments_per_rank":\[[0-9,]*\]' "$json" | grep -o '[0-9][0-9,]*' | tr ',' '\n' | awk '{s += $1} END {print s}')
  secs=$(grep -o '"seconds":[0-9.e+-]*' "$json" | head -1 | cut -d: -f2)
  echo "$segs $secs" | awk '{printf "%12.4g segments/s  (%d segments in %.2f s)", $1 / $2, $1, $2}'
}
printf "%-6s %-8s %s\n" ranks threads "tracing rate"
"$exe" run "$dir/scene.yaml" --threads 1 --out "$dir/r1t1" >/dev/null
printf "%-6s %-8s %s\n" 1 1 "$(rate "$dir/r1t1/run.json")"
"$exe" run "$dir/scene.yaml" --threads 2 --out "$dir/r1t2" >/dev/null
printf "%-6s %-8s %s\n" 1 2 "$(rate "$dir/r1t2/run.json")"
"${mpirun[@]}" -n 2 "$exe" run "$dir/scene.yaml" --threads 1 --out "$dir/r2t1" >/dev/null
printf "%-6s %-8s %s\n" 2 1 "$(rate "$dir/r2t1/run.json")"
cmp -s "$dir/r1t1/intensity.csv" "$dir/r2t1/intensity.csv" && echo "2 ranks: intensity.csv bit-identical to 1 rank" || echo "2 ranks: intensity.csv DIFFERS from 1 rank"
