#!/usr/bin/env python3
"""Writes clutter_xml/clutter.xml and clutter_meshes/ (stick boxes): a clutter problem in the XML
format of the TAMP benchmark of Lagriffoul et al. (RA-L 2018), for the PR2 with a fixed base.

Its problem 3 ("clutter") has sticks of three colours on tables around a PR2, 14 red ones in the
way of those to be moved. Here: one table in front of the robot (the benchmark's table_narrow,
placed as in hanoi3.xml) with a blue target stick in the middle of a 3 x 5 grid whose 14 other
cells hold red sticks, 11 cm apart (7 cm between faces: too narrow for the open PR2 gripper);
a second table_narrow on the robot's left, empty, holds the goal region. Run from this folder:
python3 make_xml.py (the files are committed; the script says how they were made)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True   # no __pycache__ beside the shared parts
sys.path.insert(0, os.path.dirname(HERE))
from tamp_xml_parts import CLEAR, TABLE_TOP, TABLE_Z, box_obj, stick, table, write_problem  # noqa: E402

MESHES = os.path.join(HERE, "clutter_meshes")
Z = TABLE_Z + TABLE_TOP + CLEAR   # the sticks' base, on the table's top


def main():
    box_obj(MESHES, "stick_red", 0.04, 0.04, 0.2, (0.8, 0.1, 0.1))
    box_obj(MESHES, "stick_blue", 0.04, 0.04, 0.2, (0.1, 0.2, 0.8))
    rows = [0.46, 0.57, 0.68]          # x: away from the robot
    cols = [-0.22, -0.11, 0.0, 0.11, 0.22]  # y
    objs, names = [], []
    k = 0
    for x in rows:
        for y in cols:
            if (x, y) == (0.57, 0.0):
                objs.append(stick("stick_blue1", "stick_blue.obj", x, y, Z,
                                  " <!-- the target: to the goal region on table2 -->"))
                names.append("stick_blue1")
            else:
                k += 1
                objs.append(stick(f"stick_red{k}", "stick_red.obj", x, y, Z))
                names.append(f"stick_red{k}")
    assert k == 14
    objs.append(table("table1", -0.4, names, "in front of the robot, as the table of hanoi3.xml"))
    objs.append(table("table2", 0.45, [], "on the robot's left, the goal region's table"))
    write_problem(os.path.join(HERE, "clutter_xml", "clutter.xml"),
                  ["   <!-- Clutter (after problem 3 of the TAMP benchmark of Lagriffoul et al., RA-L 2018), for",
                   "        a PR2 with a fixed base: the blue stick must go to table2 (on the robot's left); 14 red",
                   "        sticks stand around it on table1, 11 cm apart, and are only in the way. Written by",
                   "        make_xml.py for asymov. -->"], objs)


main()
