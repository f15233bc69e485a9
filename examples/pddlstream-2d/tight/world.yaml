# PDDLStream's `tight` (examples/continuous_tamp of caelan/pddlstream), at a tenth of its scale
# (PDDLStream's unit is 0.1 m here): a vertical plane; 0.2 m blocks on a ground line x -1 .. 1;
# a gantry whose suction gripper takes a block from above; blocks a at x 0 and b at -0.3, both
# into the red region x 0.5 .. 1.0 (the goals are in meta.yaml): side by side they leave 0.1 m.
# Everything is 0.2 m deep in y at most; the gantry has no wrist, so a block keeps its yaw.
#
#   z
#   ^   rail (z 0.905) ============================================
#   |     [r0] gripper at (-0.5, 0.6)
#   |
#   |           [b]   [a]                     [    red      ]
#   +----------------------------------------------------------> x
asymov_world: 1
name: pddlstream-2d-tight
workspace: {min: [-1.2, -0.2, 0], max: [1.2, 0.2, 1.0]}

static:
  - name: ground
    color: [0.55, 0.55, 0.55]
    shapes: [{box: {size: [2.0, 0.4, 0.1]}, pose: {xyz: [0, 0, -0.05]}}]
    # Block frames (bottom centres) within x -0.9 .. 0.9: every block wholly on the ground.
    surfaces: [{name: top, pose: {xyz: [0, 0, 0]}, size: [1.8, 0.02]}]
  - name: red
    color: [0.9, 0.2, 0.2]
    collides: false
    shapes: [{box: {size: [0.5, 0.4, 0.001]}, pose: {xyz: [0.75, 0, 0.0005]}}]
  - name: rail
    color: [0.5, 0.5, 0.55]
    collides: false   # drawn only: the carriage runs under it (joint x), it never moves up
    shapes: [{box: {size: [2.2, 0.1, 0.05]}, pose: {xyz: [0, 0, 0.93]}}]

models:
  # The gantry: a carriage along the rail (prismatic x) and a hoist (prismatic z: the height of
  # the suction cup's centre, PDDLStream's robot configuration (x, y)). The suction cup is
  # narrower than a block, so that it can take a block that touches another.
  - name: gantry
    links:
      - name: carriage
        shapes: [{box: {size: [0.2, 0.1, 0.1]}, pose: {xyz: [0, 0, 0.85]}}]
      - name: hoist
        shapes:
          - {name: bar, box: {size: [0.04, 0.04, 0.1]}, pose: {xyz: [0, 0, 0.1]}}
          - {name: cup, box: {size: [0.16, 0.1, 0.1]}, pose: {xyz: [0, 0, 0]}}
    joints:
      - {name: x, type: prismatic, parent: world, child: carriage, axis: [1, 0, 0], limits: [-1.0, 1.0]}
      - {name: z, type: prismatic, parent: carriage, child: hoist, axis: [0, 0, 1], limits: [0.2, 0.64]}
    # The cup's bottom face, where a block is held.
    frames: [{name: gripper, link: hoist, pose: {xyz: [0, 0, -0.05]}}]

robots:
  - name: r0
    model: gantry
    color: "#e08a1e"
    limits: {x: {velocity: 0.5, acceleration: 1.0}, z: {velocity: 0.3, acceleration: 1.0}}
    initial: {x: -0.5, z: 0.6}

objects:
  - name: a
    color: [0.2, 0.6, 0.3]
    shapes: [{box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}]
    pose: {xyz: [0, 0, 0.001]}
    # Held by its top face, 1 mm under the cup.
    grasps: [{name: top, frame: gripper, pose: {xyz: [0, 0, -0.201]}}]
    placements: [{on: ground/top, offset: {xyz: [0, 0, 0.001]}}]
  - name: b
    color: [0.2, 0.3, 0.7]
    shapes: [{box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}]
    pose: {xyz: [-0.3, 0, 0.001]}
    grasps: [{name: top, frame: gripper, pose: {xyz: [0, 0, -0.201]}}]
    placements: [{on: ground/top, offset: {xyz: [0, 0, 0.001]}}]
