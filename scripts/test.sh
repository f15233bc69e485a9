#!/usr/bin/env bash
# Sets asymov up (scripts/setup.sh) and runs the whole test suite with ctest.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   address + undefined sanitizers, in build-sanitize/
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$@"
build_dir=build
for arg in "$@"; do [ "$arg" = --sanitize ] && build_dir=build-sanitize; done
cd "$here/$build_dir"
ctest --output-on-failure -j "${ASYMOV_JOBS:-$(nproc)}"
