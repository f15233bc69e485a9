# A Franka Emika Panda (examples/robots/franka_description, read from its URDF) bolted to the
# floor beside a table with three blocks. Block c starts on block a; the goal is a tower a, b, c
# (a at the bottom) at the table's left. Each block offers one support surface: a 1 cm square at
# the centre of its top, so that a block resting on it stands centred (its frame is its bottom
# centre).
asymov_world: 1
name: panda-stack
workspace: {min: [-1.5, -1.5, 0], max: [1.5, 1.5, 1.5]}

static:
  - name: floor
    collides: false
    color: [0.8, 0.8, 0.8]
    shapes: [{box: {size: [1.4, 1.4, 0.02]}, pose: {xyz: [0.35, 0, -0.01]}}]
  - name: table
    pose: {xyz: [0.6, 0, 0]}
    color: "#8b5a2b"
    shapes:
      - {name: top, box: {size: [0.5, 1.0, 0.04]}, pose: {xyz: [0, 0, 0.28]}}
      - {name: legs, box: {size: [0.4, 0.9, 0.26]}, pose: {xyz: [0, 0, 0.13]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.3]}, size: [0.5, 1.0]}

robots:
  - name: panda
    # As in examples/panda-table: the arm's seven joints move, the fingers stay open at 0.04 m.
    urdf: ../robots/franka_description/robots/panda_arm_hand.urdf
    collision_model: hull
    package_path: [../robots]
    color: [0.95, 0.95, 0.95]
    groups:
      arm: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    moves: arm
    frames:
      - {name: gripper, link: panda_hand, pose: {xyz: [0, 0, 0.1034]}, touch_links: [panda_leftfinger, panda_rightfinger]}
    initial: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: -2.356, panda_joint5: 0,
              panda_joint6: 1.571, panda_joint7: 0.785, panda_finger_joint1: 0.04}

# Three 4 x 4 x 5 cm blocks, each graspable from above at two yaws (the gripper frame's z axis
# down, the tool centre point 1.5 cm below the block's top), each able to rest on the table or on
# either other block's top.
objects:
  - name: block-a
    color: [0.85, 0.2, 0.2]
    shapes: [{box: {size: [0.04, 0.04, 0.05]}, pose: {xyz: [0, 0, 0.025]}}]
    surfaces: [{name: top, pose: {xyz: [0, 0, 0.05]}, size: [0.01, 0.01]}]
    pose: {xyz: [-0.05, -0.3, 0.001], relative_to: table/top}
    grasps: &grasps
      # The fingers close on the block's 4 cm (0.02 each) while it is held; the gripper comes down
      # onto the block, and lifts it, along a straight vertical line 6 cm long.
      - {name: top, frame: gripper, pose: {xyz: [0, 0, 0.035], rpy: [3.14159265358979, 0, 0]},
         approach: {direction: [0, 0, -1], distance: 0.06}, fingers: {panda_finger_joint1: 0.02}}
      - {name: top-turned, frame: gripper, pose: {xyz: [0, 0, 0.035], rpy: [3.14159265358979, 0, 1.5707963267949]},
         approach: {direction: [0, 0, -1], distance: 0.06}, fingers: {panda_finger_joint1: 0.02}}
    placements: [{on: [table, block-b, block-c], offset: {xyz: [0, 0, 0.001]}}]
  - name: block-b
    color: [0.2, 0.6, 0.25]
    shapes: [{box: {size: [0.04, 0.04, 0.05]}, pose: {xyz: [0, 0, 0.025]}}]
    surfaces: [{name: top, pose: {xyz: [0, 0, 0.05]}, size: [0.01, 0.01]}]
    pose: {xyz: [0.05, 0.0, 0.001], relative_to: table/top}
    grasps: *grasps
    placements: [{on: [table, block-a, block-c], offset: {xyz: [0, 0, 0.001]}}]
  - name: block-c
    color: [0.2, 0.35, 0.85]
    shapes: [{box: {size: [0.04, 0.04, 0.05]}, pose: {xyz: [0, 0, 0.025]}}]
    surfaces: [{name: top, pose: {xyz: [0, 0, 0.05]}, size: [0.01, 0.01]}]
    pose: {xyz: [0, 0, 0.001], relative_to: block-a/top}    # c starts on a
    grasps: *grasps
    placements: [{on: [table, block-a, block-b], offset: {xyz: [0, 0, 0.001]}}]
