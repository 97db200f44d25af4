#!/usr/bin/env bash
# path_suite.sh CURVAO SOURCE_DIR - the path suite end to end (quick mode,
# one scene): it must exit 0 and write its rows, frame trace, plots, EXRs
# and animation; an independent script (bench/recompute_temporal.py, numpy)
# recomputes every frame-time, flicker and still-noise figure from the files
# and must agree with results.csv; and the curvature methods' still-camera
# noise must be exactly 0 (issue: bit-identical frames). The presets that
# share a G-buffer are drawn on one per frame (bench_path.c): gtao alone must
# give the figures it gives among them, to the digit; the per-vertex preset
# is a group of its own.
set -euo pipefail
curvao=$1
src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$src"
"$curvao" bench --path-only --quick --scene bench/scenes/spheres.json \
  --path-method curv --path-method curv-ball --path-method gtao \
  --path-method gtao:denoise=1 --path-method curv-ball:source=mesh \
  --out "$out" --images "$out/images" >"$out/log.txt"
"$curvao" bench --path-only --quick --scene bench/scenes/spheres.json \
  --path-method gtao --out "$out/alone" --images "$out/alone/images" >"$out/alone.txt"
for f in results.csv path_frames.csv path/spheres/cameras.json \
         path/spheres/reference/ao_00.exr path/spheres/curv/ao_00.exr \
         path/spheres/curv/still_15.exr images/frametime_spheres.png \
         images/flicker_vs_time_spheres.png images/motion_spheres.gif; do
  [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
rows=$(grep -c ',path,' "$out/results.csv" || true)
[ "$rows" -eq 6 ] || { echo "expected 6 path rows (5 methods + reference), got $rows"; exit 1; }
/usr/bin/python3 "$src/bench/recompute_temporal.py" "$out"
/usr/bin/python3 - "$out/results.csv" "$out/alone/results.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["kind"] == "path"]
curv = [r for r in rows if r["method"].startswith("curv")]
assert curv, "no curvature rows"
for r in curv:
    assert float(r["still_noise_mean"]) == 0.0 and float(r["still_noise_p95"]) == 0.0, r["setting"]
gtao = [r for r in rows if r["setting"] == "gtao"]
assert gtao and float(gtao[0]["still_noise_mean"]) > 0, "gtao: per-frame noise expected"
print("still-camera noise: curvature exactly 0, gtao", gtao[0]["still_noise_mean"])
alone = [r for r in csv.DictReader(open(sys.argv[2])) if r["kind"] == "path" and r["setting"] == "gtao"]
assert alone, "gtao alone: no row"
for k in ("flicker_rms", "flicker_excess", "still_noise_mean", "still_noise_p95"):
    assert alone[0][k] == gtao[0][k], (k, alone[0][k], gtao[0][k])
print("gtao alone and among the presets: the same flicker and still noise")
PY
echo "path suite: ok"
