#!/usr/bin/env bash
# main.sh - the main job (README's first quick-start command): set-up, then
# the default benchmark (still frames, then the path suite along each
# scene's camera_path) on the built-in scenes and the real-model scenes
# (bench/scenes/real/, models from Debian's assimp-testmodels). Writes bench/results/<run>/
# (CSV, JSON, Markdown, EXRs), the comparison sheets and plots into images/,
# and the results table into README.md between its bench markers.
# Extra arguments go to `curvao bench` (e.g. --quick); when they name scenes
# (--scene), those replace the default list.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/bench/setup.sh"
cd "$root"
id=$(date +%Y%m%d-%H%M%S)
out=bench/results/$id
# `curvao bench` runs its built-in four unless given --scene (repeatable);
# giving any replaces them, so the four are named here beside the real set.
scenes=()
given=0
for a in "$@"; do
  case $a in --scene | --scene=*) given=1 ;; esac
done
if [ "$given" = 0 ]; then
  for f in spheres room suzanne dragon; do scenes+=(--scene "bench/scenes/$f.json"); done
  for f in bench/scenes/real/*.json; do scenes+=(--scene "$f"); done
fi
"${CURVAO_BUILD_DIR:-$root/build}/curvao" bench --path --id "$id" --out "$out" --images images "${scenes[@]}" "$@"

# The summary table README shows is the one this run produced; the full
# tables stay in the run's results.md.
if [ -f "$out/summary.md" ] && grep -q '<!-- bench:begin -->' README.md; then
  tmp=$(mktemp README.md.XXXXXX)
  awk -v table="$out/summary.md" -v full="$out/results.md" '
    /<!-- bench:begin -->/ {
      print
      while ((getline line < table) > 0) print line
      print ""
      print "Full tables of this run (every setting, MAE, bias, p95, edge band, contact capture, sweeps, stiff set): [docs/results.md](docs/results.md); CSV and JSON in `bench/results/<run>/`."
      skip = 1; next
    }
    /<!-- bench:end -->/ { skip = 0 }
    !skip' README.md > "$tmp"
  mv "$tmp" README.md
  cp "$out/results.md" docs/results.md.tmp && mv docs/results.md.tmp docs/results.md
fi
echo "main: results in $out, images in images/"
