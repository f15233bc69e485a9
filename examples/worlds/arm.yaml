# A three-link arm on a fixed base next to a table, with a bottle to pick and a post in the way.
# All three joints turn about the vertical axis (a SCARA-like arm), so the arm's tip follows
#   x = l1 cos q1 + l2 cos(q1 + q2) + l3 cos(q1 + q2 + q3), y likewise with sin,
# with l1 = 0.5, l2 = 0.4, l3 = 0.3. Angles in this file are in degrees.
asymov_world: 1
name: arm
units: {length: m, angle: deg}
workspace: {min: [-1.5, -1.5, 0], max: [1.5, 1.5, 1.5]}

static:
  - name: table
    pose: {xyz: [0.8, 0, 0]}
    color: "#a0784c"
    shapes:
      - {box: {size: [0.6, 1.0, 0.05]}, pose: {xyz: [0, 0, 0.225]}}    # top at z = 0.25
      - {box: {size: [0.05, 0.05, 0.2]}, pose: {xyz: [0.25, 0.45, 0.1]}}
      - {box: {size: [0.05, 0.05, 0.2]}, pose: {xyz: [-0.25, 0.45, 0.1]}}
      - {box: {size: [0.05, 0.05, 0.2]}, pose: {xyz: [0.25, -0.45, 0.1]}}
      - {box: {size: [0.05, 0.05, 0.2]}, pose: {xyz: [-0.25, -0.45, 0.1]}}
  - name: post
    pose: {xyz: [-0.6, 0.6, 0]}
    shapes:
      - cylinder: {radius: 0.08, length: 1.0}
        pose: {xyz: [0, 0, 0.5]}

robots:
  - name: arm
    color: [0.2, 0.4, 0.8]
    links:
      - name: base
        shapes:
          - cylinder: {radius: 0.15, length: 0.45}
            pose: {xyz: [0, 0, 0.225]}
      - name: link1
        shapes: [{box: {size: [0.5, 0.1, 0.1]}, pose: {xyz: [0.25, 0, 0]}}]
      - name: link2
        shapes: [{box: {size: [0.4, 0.08, 0.08]}, pose: {xyz: [0.2, 0, 0]}}]
      - name: link3
        shapes: [{box: {size: [0.3, 0.06, 0.06]}, pose: {xyz: [0.15, 0, 0]}}]
    joints:
      - {name: mount, type: fixed, parent: world, child: base}
      - {name: shoulder, type: revolute, parent: base, child: link1, origin: {xyz: [0, 0, 0.5]}}   # continuous
      - {name: elbow, type: revolute, parent: link1, child: link2, origin: {xyz: [0.5, 0, 0]}, limits: [-170, 170]}
      - {name: wrist, type: revolute, parent: link2, child: link3, origin: {xyz: [0.4, 0, 0]}, limits: [-170, 170]}
    frames:
      - {name: gripper, link: link3, pose: {xyz: [0.3, 0, 0]}}
    initial: {shoulder: 90, elbow: 0, wrist: 0}

objects:
  - name: bottle
    color: [0.3, 0.7, 0.4]
    shapes:
      - cylinder: {radius: 0.04, length: 0.22}
        pose: {xyz: [0, 0, 0.11]}
    pose: {xyz: [0.8, 0.2, 0.251]}     # standing on the table (top at z = 0.25), 1 mm above it
    grasps:
      # Held by its top just under the gripper frame, 0.05 m past the arm's tip; the arm's
      # links are at z = 0.5, so a held bottle hangs at the height it stands at on the table.
      - {name: top, frame: gripper, pose: {xyz: [0.05, 0, -0.249]}}
    placements:
      - {on: table, offset: {xyz: [0, 0, 0.001]}}
