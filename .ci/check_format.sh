#!/usr/bin/env bash
# check_format.sh - CI's format check; changes nothing.
#   1. Every tracked C, C++ source and header (*.c *.h *.cpp) is as
#      clang-format leaves it with the repository's .clang-format
#      (clang-format --dry-run -Werror).
#   2. No line of the GLSL under shaders/ (*.glsl *.frag *.vert), which
#      clang-format does not format, nor of src/curvao/cao_constants.h (read
#      by the GLSL too), is longer than .clang-format's ColumnLimit.
# Prints each offender (file, or file:line for long lines) and exits 1 on any
# finding; 2 if it cannot run. Fix with `clang-format -i FILE` and by hand.
#   usage: .ci/check_format.sh   (CLANG_FORMAT=path picks the binary)
set -euo pipefail
cd "$(dirname "$0")/.."

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null 2>&1; then
    echo "check_format: $clang_format not found" >&2
    exit 2
fi
if [[ ! -f .clang-format ]]; then
    echo "check_format: no .clang-format at the repository root" >&2
    exit 2
fi

# A key of .clang-format, else what the style it is based on says.
style_value() {
    local v
    v=$(sed -n "s/^$1:[[:space:]]*\([0-9][0-9]*\).*/\1/p" .clang-format |
        head -n 1)
    if [[ -z $v ]]; then
        v=$("$clang_format" --style=file --assume-filename=x.c --dump-config |
            sed -n "s/^$1:[[:space:]]*\([0-9][0-9]*\).*/\1/p" | head -n 1)
    fi
    echo "$v"
}
limit=$(style_value ColumnLimit)
tab=$(style_value TabWidth)
if [[ -z $limit ]]; then
    echo "check_format: cannot read ColumnLimit from .clang-format" >&2
    exit 2
fi

findings=0

# 1. clang-format: one run over all files, then each offender is named
# with its first few places.
files=()
while IFS= read -r -d '' f; do
    [[ -f $f ]] && files+=("$f") # (tracked but deleted in the work tree)
done < <(git ls-files -z -- '*.c' '*.h' '*.cpp')
unformatted=0
if ((${#files[@]})); then
    out=$(printf '%s\0' "${files[@]}" |
        xargs -0 "$clang_format" --style=file --dry-run -Werror 2>&1 || true)
    for f in "${files[@]}"; do
        mine=$(awk -v p="$f:" 'index($0, p) == 1 && /: error:/' <<<"$out")
        if [[ -n $mine ]]; then
            places=$(wc -l <<<"$mine")
            echo "$f: not clang-formatted ($places places; clang-format -i $f)"
            head -n 3 <<<"$mine" | sed 's/^/    /'
            unformatted=$((unformatted + 1))
        fi
    done
    # A failure that names no file (a bad .clang-format, a crash).
    if ((unformatted == 0)) && grep -q 'error' <<<"$out"; then
        echo "$out" | head -n 20
        unformatted=1
    fi
fi
findings=$((findings + unformatted))

# 2. Line length: characters (UTF-8 continuation bytes not counted), tabs
# expanded to TabWidth columns, as clang-format measures them.
long=0
while IFS= read -r -d '' f; do
    [[ -f $f ]] || continue
    report=$(expand -t "${tab:-8}" "$f" | LC_ALL=C awk -v lim="$limit" \
        -v f="$f" '
        { s = $0; gsub(/[\200-\277]/, "", s) }
        length(s) > lim {
            printf "%s:%d: %d columns (limit %d)\n", f, NR, length(s), lim
        }')
    if [[ -n $report ]]; then
        echo "$report"
        long=$((long + $(wc -l <<<"$report")))
    fi
done < <(git ls-files -z -- 'shaders/*.glsl' 'shaders/*.frag' \
    'shaders/*.vert' src/curvao/cao_constants.h)
findings=$((findings + long))

if ((findings)); then
    echo "check_format: $unformatted file(s) not clang-formatted," \
        "$long line(s) over $limit columns" >&2
    exit 1
fi
echo "check_format: clean (clang-format, GLSL lines <= $limit columns)"
