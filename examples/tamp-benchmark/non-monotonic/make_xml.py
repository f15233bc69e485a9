#!/usr/bin/env python3
"""Writes nonmono_xml/nonmono.xml and nonmono_meshes/ (boxes): a non-monotonic problem in the XML
format of the TAMP benchmark of Lagriffoul et al. (RA-L 2018), for the PR2 with a fixed base.

Its problem 4 ("non-monotonic") has green sticks to bring onto green targets; red sticks stand on
red targets in front of the green sticks, blue sticks on blue targets in front of the green
targets, and red and blue sticks must end on their own targets: each must be moved out of the way
and moved back. Here, on one table in front of the robot (the benchmark's table_narrow, placed
as in hanoi3.xml): on the right, three green sticks in a row, each behind a red stick on its red
target; on the left, three green targets, each behind a blue stick on its blue target. Thin walls
close each row of three at the back and the sides (as the benchmark's "split" walls do), so
that a green stick or target is reached only from the front, past the red or blue stick there.
Run from this folder: python3 make_xml.py (the files are committed; the script says how they
were made)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True   # no __pycache__ beside the shared parts
sys.path.insert(0, os.path.dirname(HERE))
from tamp_xml_parts import CLEAR, TABLE_TOP, TABLE_Z, box_obj, pose, stick, table, write_problem  # noqa: E402

MESHES = os.path.join(HERE, "nonmono_meshes")
TOP = TABLE_Z + TABLE_TOP   # the table's top in the world
PLATE = 0.002               # the targets' thickness
FRONT, BACK = 0.58, 0.68    # x of the red/blue row and of the green row
RIGHT = [-0.28, -0.18, -0.08]   # y of the green sticks (and the red ones before them)
LEFT = [0.08, 0.18, 0.28]       # y of the green targets (and the blue sticks before them)
WALL_H, WALL_T = 0.2, 0.01


def standing(name, mesh, x, y, z, comment):
    """A stick standing at (x, y) on a support whose top is at z."""
    return stick(name, mesh, x, y, z + CLEAR, f" <!-- {comment} -->")


def target(name, mesh, x, y, held):
    att = f"""         <attachments>
            <name>{held}</name>
         </attachments>
""" if held else ""
    return f"""      <obj>
         <name>{name}</name>
         <geom>{mesh}</geom>
         <pose>{pose(x, y, TOP)}</pose>
         <moveable>false</moveable>
         <sssp> <!-- a single point on its top: a stick on it stands at the target -->
            <xmin>0.0</xmin><xmax>0.0</xmax>
            <ymin>0.0</ymin><ymax>0.0</ymax>
            <zmin>{PLATE}</zmin><zmax>{PLATE}</zmax>
         </sssp>
{att}      </obj>
"""


def wall(name, mesh, x, y):
    return f"""      <obj>
         <name>{name}</name>
         <geom>{mesh}</geom>
         <pose>{pose(x, y, TOP)}</pose>
         <moveable>false</moveable>
      </obj>
"""


def main():
    box_obj(MESHES, "stick_red", 0.04, 0.04, 0.2, (0.8, 0.1, 0.1))
    box_obj(MESHES, "stick_green", 0.04, 0.04, 0.2, (0.1, 0.7, 0.1))
    box_obj(MESHES, "stick_blue", 0.04, 0.04, 0.2, (0.1, 0.2, 0.8))
    box_obj(MESHES, "target_red", 0.06, 0.06, PLATE, (0.9, 0.5, 0.5))
    box_obj(MESHES, "target_green", 0.06, 0.06, PLATE, (0.5, 0.9, 0.5))
    box_obj(MESHES, "target_blue", 0.06, 0.06, PLATE, (0.5, 0.6, 0.9))
    # The walls: one along the back of both rows, and one on each side of each row of three.
    back_x = BACK + 0.07
    side_x0 = FRONT + 0.045          # the side walls start just behind the red/blue row
    side_len = back_x - WALL_T / 2 - side_x0
    box_obj(MESHES, "wall_back", WALL_T, 0.72, WALL_H, (0.6, 0.6, 0.6))
    box_obj(MESHES, "wall_side", side_len, WALL_T, WALL_H, (0.6, 0.6, 0.6))
    side_x = side_x0 + side_len / 2
    objs, table_held = [], []
    for i, y in enumerate(RIGHT, 1):
        objs.append(standing(f"stick_green{i}", "stick_green.obj", BACK, y, TOP,
                          f"to target_green{i}; behind stick_red{i}"))
        table_held.append(f"stick_green{i}")
    for i, y in enumerate(RIGHT, 1):
        objs.append(standing(f"stick_red{i}", "stick_red.obj", FRONT, y, TOP + PLATE,
                          f"on target_red{i}, where it must end"))
    for i, y in enumerate(LEFT, 1):
        objs.append(standing(f"stick_blue{i}", "stick_blue.obj", FRONT, y, TOP + PLATE,
                          f"on target_blue{i}, where it must end; before target_green{i}"))
    for i, y in enumerate(RIGHT, 1):
        objs.append(target(f"target_red{i}", "target_red.obj", FRONT, y, f"stick_red{i}"))
    for i, y in enumerate(LEFT, 1):
        objs.append(target(f"target_blue{i}", "target_blue.obj", FRONT, y, f"stick_blue{i}"))
    for i, y in enumerate(LEFT, 1):
        objs.append(target(f"target_green{i}", "target_green.obj", BACK, y, None))
    objs.append(wall("wall_back", "wall_back.obj", back_x, 0.0))
    for k, y in enumerate([-0.355, 0.0, 0.355], 1):
        objs.append(wall(f"wall_side{k}", "wall_side.obj", side_x, y))
    objs.append(table("table", -0.4, table_held, "in front of the robot, as the table of hanoi3.xml"))
    write_problem(os.path.join(HERE, "nonmono_xml", "nonmono.xml"),
                  ["   <!-- Non-monotonic (after problem 4 of the TAMP benchmark of Lagriffoul et al., RA-L 2018),",
                   "        for a PR2 with a fixed base: stick_greenN to target_greenN; the red and blue sticks",
                   "        must end on their targets, where they start, but stand in the way. Written by",
                   "        make_xml.py for asymov. -->"], objs)


main()
