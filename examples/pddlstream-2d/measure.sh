#!/usr/bin/env bash
# Solves each problem of examples/pddlstream-2d over seeds 1-20 with `asymov solve`, timing the
# whole process (start-up included) with the shell's clock, checks every plan with
# `asymov validate-plan` (exit 0 of solve also means every motion certified and the fine check of
# the trajectories collision-free), and prints per problem: solved, median and slowest wall time,
# and the median CPU time (user + system, /usr/bin/time: what a loaded machine does not inflate).
#   examples/pddlstream-2d/measure.sh [ASYMOV] [PROBLEM...] [-- SOLVE OPTIONS...]
# ASYMOV defaults to build/bin/asymov; PROBLEMs default to tight blocked dual mirror.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
asymov=${1:-build/bin/asymov}
shift || true
problems=()
while [[ $# -gt 0 && $1 != -- ]]; do problems+=("$1"); shift; done
[[ ${1:-} == -- ]] && shift
[[ ${#problems[@]} -eq 0 ]] && problems=(tight blocked dual mirror)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for p in "${problems[@]}"; do
  dir=$here/$p
  times=()
  cpus=()
  solved=0
  slowest=0
  slowestSeed=0
  for seed in $(seq 1 20); do
    start=$(date +%s.%N)
    rc=0
    /usr/bin/time -f "%U %S" -o "$out/cpu" "$asymov" solve "$dir/problem.links.yaml" --seed "$seed" \
      --out "$out/$p-$seed" -qq "$@" >/dev/null || rc=$?
    end=$(date +%s.%N)
    cpus+=("$(awk '/^[0-9.]+ [0-9.]+$/ {print $1 + $2}' "$out/cpu")")
    t=$(echo "$end - $start" | bc -l)
    times+=("$t")
    if [[ $rc -eq 0 ]] && "$asymov" validate-plan "$dir/domain.pddl" "$dir/problem.pddl" "$out/$p-$seed/plan.txt" \
        >/dev/null; then
      solved=$((solved + 1))
    else
      echo "$p seed $seed: exit $rc (or plan invalid)" >&2
    fi
    if (($(echo "$t > $slowest" | bc -l))); then slowest=$t; slowestSeed=$seed; fi
  done
  median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (a[NR/2]+a[NR/2+1])/2}'; }
  printf '%-8s solved %2d/20  median %.3f s  slowest %.3f s (seed %d)  median cpu %.3f s\n' "$p" "$solved" \
    "$(median "${times[@]}")" "$slowest" "$slowestSeed" "$(median "${cpus[@]}")"
done
