"""Parts of the TAMP benchmark's XML format (Lagriffoul et al., RA-L 2018) shared by the scripts
that write our own instances (clutter/make_xml.py, non-monotonic/make_xml.py): box meshes, poses,
standing sticks, the benchmark's table_narrow in front of the PR2, and the PR2 with a fixed base."""
import os

TABLE = "../../problem1/hanoi_meshes/table_narrow.obj"   # the benchmark's mesh, referenced
TABLE_TOP = 0.7653          # the top of table_narrow.obj in its frame (its mesh's highest z)
TABLE_Z = -0.67             # the table's frame, as in hanoi3.xml (the PR2's base at -0.67)
CLEAR = 0.001               # objects 1 mm above their support (resting contact counts as collision)


def box_obj(folder, name, sx, sy, sz, rgb):
    """A box sx x sy x sz, centred on x and y, from z = 0 up: Wavefront OBJ and its material,
    written into `folder`."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name + ".mtl"), "w") as f:
        f.write(f"# {name}: written by make_xml.py\nnewmtl {name}\nKd {rgb[0]} {rgb[1]} {rgb[2]}\n")
    x, y = sx / 2, sy / 2
    v = [(-x, -y, 0), (x, -y, 0), (x, y, 0), (-x, y, 0), (-x, -y, sz), (x, -y, sz), (x, y, sz), (-x, y, sz)]
    faces = [(1, 3, 2), (1, 4, 3), (5, 6, 7), (5, 7, 8), (1, 2, 6), (1, 6, 5),
             (2, 3, 7), (2, 7, 6), (3, 4, 8), (3, 8, 7), (4, 1, 5), (4, 5, 8)]
    with open(os.path.join(folder, name + ".obj"), "w") as f:
        f.write(f"# {name}: a {sx} x {sy} x {sz} m box, base at z = 0 (written by make_xml.py)\n")
        f.write(f"mtllib {name}.mtl\nusemtl {name}\n")
        for p in v:
            f.write("v %g %g %g\n" % p)
        for t in faces:
            f.write("f %d %d %d\n" % t)


def pose(x, y, z):
    return f"1.000 0.000 0.000 {x:.3f} 0.000 1.000 0.000 {y:.3f} 0.000 0.000 1.000 {z:.4f}"


def stick(name, mesh, x, y, z, comment=""):
    """A movable stick standing at (x, y, z): a side grasp family and standing at any turn.
    `comment` follows <obj> as written (an XML comment, or nothing)."""
    return f"""      <obj>{comment}
         <name>{name}</name>
         <geom>{mesh}</geom>
         <pose>{pose(x, y, z)}</pose>
         <moveable>true</moveable>
         <grasps>
            <gc type="side"> <!-- the gripper 12 cm up the stick, horizontal, any turn about z -->
               <template>1.000 0.000 0.000 0.000 0.000 1.000 0.000 0.000 0.000 0.000 1.000 0.120</template>
               <axis>0.0 0.0 1.0</axis>
            </gc>
         </grasps>
         <sop> <!-- standing, any turn about z -->
            <template>1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0</template>
            <axis>0.0 0.0 1.0</axis>
            <distance>0.0</distance>
         </sop>
      </obj>
"""


def table(name, y, held, comment):
    """The benchmark's table_narrow at (0.9, y), its top a support; `held`: the objects on it."""
    att = ""
    if held:
        att = "         <attachments>\n" + "".join(f"            <name>{n}</name>\n" for n in held) + \
              "         </attachments>\n"
    return f"""      <obj> <!-- {comment} -->
         <name>{name}</name>
         <geom>{TABLE}</geom>
         <pose>{pose(0.9, y, TABLE_Z)}</pose>
         <moveable>false</moveable>
         <sssp> <!-- its top, at the mesh's top -->
            <xmin>-0.58</xmin><xmax>-0.1</xmax>
            <ymin>0.1</ymin><ymax>0.73</ymax>
            <zmin>{TABLE_TOP}</zmin><zmax>{TABLE_TOP}</zmax>
         </sssp>
{att}      </obj>
"""


ROBOT = """   </objects>

   <robots>
      <robot>
         <name>pr2</name>
         <urdf>models/pr2.urdf</urdf>
         <basepose>1.000 0.000 0.000 0.000 0.000 1.000 0.000 0.000 0.000 0.000 1.000 -0.670</basepose>
         <movebase>false</movebase>
         <torso>0.1</torso>
         <left_arm>0.5 0.0 0.0 -0.16 0.0 -0.11 0.0</left_arm>
         <right_arm>-0.5 0.0 0.0 -0.16 0.0 -0.11 0.0</right_arm>
      </robot>
   </robots>
</problem>"""


def write_problem(path, comment_lines, objs):
    """The problem file: the comment, the objects, and the PR2 with its base fixed."""
    out = ["<problem>"] + comment_lines + ["   <objects>", ""] + objs + [ROBOT]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")
