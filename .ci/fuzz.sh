#!/usr/bin/env bash
# fuzz.sh - CI's fuzzing step (docs: fuzz/CMakeLists.txt): builds the
# libFuzzer targets with clang (ASan + UBSan, float-cast-overflow included)
# in build-fuzz, runs each for a bounded time on a copy of its seed corpus
# (fuzz/corpus/<target>/) with its dictionary, and fails on any crash,
# timeout, leak or sanitizer report. Idempotent: a second run rebuilds only
# what changed and starts again from the committed corpus.
#
# Needs the project's build dependencies (bench/setup.sh installs them; .ci/run
# calls this after the tests). Environment:
#   CURVAO_FUZZ_TIME   seconds per target (default 45; the issue caps it at 60)
#   CURVAO_CMAKE_ARGS  extra configure options (e.g. a ccache launcher)
# The test suite under clang's sanitizers is .ci/run's last step.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=$root/build-fuzz
targets=(fuzz_scene fuzz_method_spec)
secs=${CURVAO_FUZZ_TIME:-45}
start=$SECONDS

# clang with libFuzzer (Debian 12: clang 14; the runtime is libclang-rt-14-dev).
have_fuzzer() {
  command -v clang >/dev/null && command -v clang++ >/dev/null &&
    [ -f "$(clang -print-file-name=libclang_rt.fuzzer-x86_64.a)" ]
}
if ! have_fuzzer; then
  echo "fuzz: installing clang" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq clang >/dev/null
  have_fuzzer || apt-get install -y -qq "libclang-rt-$(clang -dumpversion | cut -d. -f1)-dev" >/dev/null
  have_fuzzer || { echo "fuzz: clang has no libFuzzer runtime" >&2; exit 1; }
fi

# shellcheck disable=SC2086
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  ${CURVAO_CMAKE_ARGS:-} -DCURVAO_FUZZ=ON >/dev/null
cmake --build "$build" --target "${targets[@]}" -j"$(nproc)"

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${targets[@]}"; do
  run=$build/fuzz-run/$t
  rm -rf "$run"
  mkdir -p "$run/artifacts"
  cp -r "$root/fuzz/corpus/$t" "$run/corpus"
  echo "fuzz: $t for ${secs}s" >&2
  rc=0
  "$build/fuzz/$t" "$run/corpus" -dict="$root/fuzz/$t.dict" \
    -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$run/artifacts/" -print_final_stats=1 \
    >"$run/log" 2>&1 || rc=$?
  runs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$run/log" | tail -1)
  if [ "$rc" -ne 0 ] || grep -q -e 'ERROR: AddressSanitizer' -e 'runtime error:' \
      -e 'ERROR: LeakSanitizer' -e 'ERROR: libFuzzer' "$run/log"; then
    failed+=("$t")
    echo "fuzz: $t FAILED (exit $rc); log $run/log, inputs:" >&2
    ls "$run/artifacts" >&2 || true
    grep -m1 -A20 -e 'ERROR:' -e 'runtime error:' "$run/log" >&2 || tail -30 "$run/log" >&2
  else
    echo "fuzz: $t ok, ${runs:-?} runs, corpus $(find "$run/corpus" -type f | wc -l) files" >&2
  fi
done

echo "fuzz: $((SECONDS - start))s" >&2
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
