#!/usr/bin/env bash
# bench_smoke.sh CURVAO SOURCE_DIR - the benchmark end to end on one scene
# (quick mode): it must exit 0 and write every report, plot and sheet, with
# one row per preset and no NaN in the error columns.
set -euo pipefail
curvao=$1
src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$src"
"$curvao" bench --quick --scene bench/scenes/spheres.json --no-stiff \
  --sizes 160x90,320x180 --frames 5 --seconds 0.2 --out "$out" --images "$out/images" >"$out/log.txt"
for f in results.csv results.json results.md images/sheet_spheres.png \
         images/error_vs_time_spheres.png images/fps_vs_pixels.png images/time_vs_radius.png \
         images/error_vs_radius.png; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
rows=$(grep -c ',main,' "$out/results.csv" || true)
echo "main rows: $rows"
[ "$rows" -ge 8 ] || { echo "expected at least 8 main rows"; exit 1; }
if grep ',main,' "$out/results.csv" | grep -qi 'nan'; then echo "NaN in results"; exit 1; fi
# The radius sweep: every sweep method at every radius, each with its error
# against the reference traced at that radius.
radius=$(grep -c ',radius,' "$out/results.csv" || true)
echo "radius rows: $radius"
[ "$radius" -ge 36 ] || { echo "expected 6 radii x 6 methods"; exit 1; }
if grep ',radius,' "$out/results.csv" | grep -qi 'nan'; then echo "NaN in radius rows"; exit 1; fi
grep -q '## Time and error against AO radius' "$out/results.md" || { echo "no radius table"; exit 1; }
grep -q '| `curv-ball` |' "$out/log.txt" || { echo "no Markdown table on stdout"; exit 1; }
echo "bench smoke: ok"
