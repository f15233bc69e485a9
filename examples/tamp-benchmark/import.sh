#!/bin/sh
# Imports the problems of the TAMP benchmark into hanoi3/, blocksworld-C/, hanoi4/, clutter/ and non-monotonic/ (the
# world files next to this script; the meshes stay in problem*/ and are referenced). Run from
# the repository's root after building: examples/tamp-benchmark/import.sh
set -e
B=examples/tamp-benchmark
ASYMOV=${ASYMOV:-build/bin/asymov}
PR2="--robot examples/robots/pr2_description/urdf/pr2_simplified.urdf --robot-template examples/robots/pr2-world.yaml"
# Hanoi's middle peg is at the edge of the right arm's reach: the torso moves with the arm.
$ASYMOV import-tamp-xml $B/problem1/hanoi_xml/hanoi3.xml $PR2 --pddl $B/problem1/hanoi_pb_3.pddl \
  --moves torso-right_arm --meshes reference -o $B/hanoi3
# The PR2's base is 0.73 m below the table's legs in this file: put on their floor (rule 'floor').
# Block b on the blue tray is out of the right arm's reach, block c on the red tray out of the
# left one's: both arms and the torso move.
$ASYMOV import-tamp-xml $B/problem2/blocksworld_xml/blocksworldC.xml $PR2 --pddl $B/problem2/blocksworld_pb_C.pddl \
  --base-height floor --moves torso-arms --meshes reference -o $B/blocksworld-C
# Instances of our own in the benchmark's format (each folder's README says what and why): a
# 4-disc Hanoi on problem 1's meshes; clutter and non-monotonic after the paper's problems 3 and
# 4, with their XML written by make_xml.py in their folders (the table mesh is problem 1's).
$ASYMOV import-tamp-xml $B/hanoi4/hanoi_xml/hanoi4.xml $PR2 --moves torso-right_arm --meshes reference -o $B/hanoi4
$ASYMOV import-tamp-xml $B/clutter/clutter_xml/clutter.xml $PR2 --moves right_arm --meshes reference -o $B/clutter
$ASYMOV import-tamp-xml $B/non-monotonic/nonmono_xml/nonmono.xml $PR2 --moves right_arm --meshes reference \
  -o $B/non-monotonic
