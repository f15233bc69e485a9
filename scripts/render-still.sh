#!/usr/bin/env bash
# Renders a still PNG of a page written by `asymov view`, through the same page, in headless
# Chromium (for the README and docs pictures).
#
#   scripts/render-still.sh PAGE.html OUT.png [--time SECONDS] [--size WxH] [--roadmaps]
#                           [--no-paths] [--panel]
#
#   --time     the replay time to show (default 0)     --size     canvas size (default 1200x700)
#   --roadmaps show every roadmap                        --no-paths hide the robots' paths
#   --panel    keep the side panel (steps, toggles)
#
# Needs the build's node packages (`npm ci` run by the build): $ASYMOV_BUILD_DIR (default
# build/) /viewer/npm/node_modules, or $ASYMOV_NODE_MODULES; and /usr/bin/chromium.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${ASYMOV_BUILD_DIR:-$here/build}
export ASYMOV_NODE_MODULES=${ASYMOV_NODE_MODULES:-$build_dir/viewer/npm/node_modules}
if [ ! -d "$ASYMOV_NODE_MODULES/playwright-core" ]; then
  echo "render-still.sh: no playwright-core in $ASYMOV_NODE_MODULES; build asymov first (scripts/setup.sh) or set ASYMOV_BUILD_DIR" >&2
  exit 1
fi
exec node "$here/viewer/tools/render-still.mjs" "$@"
