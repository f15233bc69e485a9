# PDDLStream's `mirror` (examples/continuous_tamp of caelan/pddlstream), at a tenth of its scale
# (PDDLStream's unit is 0.1 m here; the gantry and the ground as in ../tight/world.yaml): two
# gantries r0 and r1 on the same rail, starting at x -0.5 and 0.5 (gripper height 0.6): they
# cannot pass each other. Block a at x -0.2 must end at x 0.2, its mirror image, and both
# gantries where they started (the goals are in meta.yaml).
#
#   z
#   ^   rail (z 0.905) ==========================================
#   |     [r0]                               [r1]
#   |
#   |               [a]  (a's goal)
#   +----------------------------------------------------------> x
asymov_world: 1
name: pddlstream-2d-mirror
workspace: {min: [-1.2, -0.2, 0], max: [1.2, 0.2, 1.0]}

static:
  - name: ground
    color: [0.55, 0.55, 0.55]
    shapes: [{box: {size: [2.0, 0.4, 0.1]}, pose: {xyz: [0, 0, -0.05]}}]
    # Block frames (bottom centres) within x -0.9 .. 0.9: every block wholly on the ground.
    surfaces: [{name: top, pose: {xyz: [0, 0, 0]}, size: [1.8, 0.02]}]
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
  - name: r1
    model: gantry
    color: "#1e8ae0"
    limits: {x: {velocity: 0.5, acceleration: 1.0}, z: {velocity: 0.3, acceleration: 1.0}}
    initial: {x: 0.5, z: 0.6}

objects:
  - name: a
    color: [0.2, 0.6, 0.3]
    shapes: [{box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}]
    pose: {xyz: [-0.2, 0, 0.001]}
    # Held by its top face, 1 mm under the cup.
    grasps: [{name: top, frame: gripper, pose: {xyz: [0, 0, -0.201]}}]
    placements: [{on: ground/top, offset: {xyz: [0, 0, 0.001]}}]
