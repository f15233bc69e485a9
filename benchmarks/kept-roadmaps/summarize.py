#!/usr/bin/env python3
"""The figure of measure.sh: medians of the search time (learning included) over every run of
every goal, from empty roadmaps and from kept ones, their ratio, the successes, and per goal."""
import csv
import statistics
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def median(values):
    return statistics.median(values) if values else float("nan")


empty, kept = rows(sys.argv[1]), rows(sys.argv[2])
for name, runs in (("empty roadmaps", empty), ("kept roadmaps", kept)):
    solved = [r for r in runs if r["solved"] == "1"]
    fine = sum(1 for r in solved if r["fine_check_ok"] == "1")
    search = median([float(r["search_seconds"]) for r in solved])
    learning = median([float(r["learning_actions"]) for r in solved])
    checks = median([float(r["collision_checks"]) for r in solved])
    post = median([float(r["post_seconds"]) for r in solved if r["post_seconds"]])
    print(f"{name}: solved {len(solved)}/{len(runs)}, fine check passed {fine}/{len(solved)}; median search "
          f"{search * 1000:.1f} ms, {learning:.0f} learning actions, {checks:.0f} collision checks; "
          f"median post-processing {post:.3f} s")
se = median([float(r["search_seconds"]) for r in empty if r["solved"] == "1"])
sk = median([float(r["search_seconds"]) for r in kept if r["solved"] == "1"])
print(f"ratio of the medians (empty / kept): {se / sk:.2f}")
print("| goal | solved (empty) | median search, empty (ms) | solved (kept) | median search, kept (ms) | ratio |")
print("|---|---|---|---|---|---|")
for goal in sorted({r["problem"] for r in empty}):
    e = [r for r in empty if r["problem"] == goal]
    k = [r for r in kept if r["problem"] == goal]
    me = median([float(r["search_seconds"]) for r in e if r["solved"] == "1"])
    mk = median([float(r["search_seconds"]) for r in k if r["solved"] == "1"])
    ns = lambda runs: f"{sum(r['solved'] == '1' for r in runs)}/{len(runs)}"
    print(f"| {goal.split('.')[0]} | {ns(e)} | {me * 1000:.1f} | {ns(k)} | {mk * 1000:.1f} | {me / mk:.1f} |")
