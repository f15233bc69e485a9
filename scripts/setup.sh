#!/usr/bin/env bash
# Installs the Debian packages asymov needs (scripts/packages.txt) when they are missing,
# then configures and builds asymov in Release mode.
#
#   scripts/setup.sh              build into build/
#   scripts/setup.sh --sanitize   build with address + undefined-behaviour sanitizers into build-sanitize/
#
# Environment: ASYMOV_JOBS (parallel build jobs, default: number of cores).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

build_dir=build
build_type=Release
sanitize=OFF
for arg in "$@"; do
  case "$arg" in
    --sanitize) build_dir=build-sanitize; build_type=RelWithDebInfo; sanitize=ON ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

missing=()
while read -r pkg; do
  [ -z "$pkg" ] && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' scripts/packages.txt)

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=${ASYMOV_JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" -DASYMOV_SANITIZE="$sanitize" >/dev/null
cmake --build "$build_dir" -j "$jobs"
