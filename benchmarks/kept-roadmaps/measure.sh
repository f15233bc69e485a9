#!/usr/bin/env bash
# The second problem in a world, with the roadmaps of the first kept (docs/roadmaps-format.md)
# and from empty ones: forklift problem 1 is solved once (seed 1) with --roadmaps, then each of
# the 20 goal variants of goals/ (make_goals.py) is benched over seeds 1..RUNS twice, from empty
# roadmaps and from that file (every run from the file as problem 1 left it), one goal after the
# other in the same sitting. Post-processing runs too (--post: its fine check must pass).
#   benchmarks/kept-roadmaps/measure.sh [ASYMOV] [RUNS]     (defaults: build/bin/asymov, 10)
# Writes results/empty.csv, results/kept.csv and results/problem1.roadmaps.json, then prints
# the summary (summarize.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
binary=${1:-$root/build/bin/asymov}
runs=${2:-10}
# A copy of the binary, so that a rebuild during the measurement changes nothing.
asymov=$(mktemp /tmp/asymov-kept-XXXXXX)
cp "$binary" "$asymov"
chmod +x "$asymov"
trap 'rm -f "$asymov"' EXIT
out="$here/results"
mkdir -p "$out"
rm -f "$out/problem1.roadmaps.json"
nice -n 10 "$asymov" solve "$root/examples/forklifts/problem1.links.yaml" --seed 1 \
  --roadmaps "$out/problem1.roadmaps.json" | grep -E "^status|^kept roadmaps"
rm -f "$out/empty.csv" "$out/kept.csv"
for goal in "$here"/goals/goal-*.links.yaml; do
  for mode in empty kept; do
    extra=()
    [ "$mode" = kept ] && extra=(--roadmaps "$out/problem1.roadmaps.json")
    nice -n 10 "$asymov" bench "$goal" --runs "$runs" --configs hybrid-learning --post -q \
      --csv "$out/run.csv" "${extra[@]}" >/dev/null
    # The header as bench writes it, once.
    [ -f "$out/$mode.csv" ] || head -n 1 "$out/run.csv" >"$out/$mode.csv"
    tail -n +2 "$out/run.csv" >>"$out/$mode.csv"
  done
  echo "$(basename "$goal") done" >&2
done
rm -f "$out/run.csv"
python3 "$here/summarize.py" "$out/empty.csv" "$out/kept.csv"
