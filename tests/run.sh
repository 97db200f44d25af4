#!/usr/bin/env bash
# run.sh - the test suite (README's second quick-start command): set-up,
# build, then every test through ctest, one test a core (CURVAO_TEST_JOBS
# overrides; the tests assert no timings, so running them side by side
# changes no result).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/bench/setup.sh"
cd "${CURVAO_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j"${CURVAO_TEST_JOBS:-$(nproc)}" "$@"
