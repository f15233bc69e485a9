# A Franka Emika Panda (examples/robots/franka_description, read from its URDF) bolted to the
# floor beside a table: it picks the block at the table's right and puts it down at its left; a
# post stands on the table between the two, in the way of the straight path.
asymov_world: 1
name: panda-table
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
  - name: post                             # on the table, between the block and its goal
    color: [0.5, 0.5, 0.55]
    shapes:
      - cylinder: {radius: 0.04, length: 0.4}
        pose: {xyz: [0.55, 0, 0.5]}        # from the table top (z = 0.3) to z = 0.7

robots:
  - name: panda
    # The Panda of ../robots/franka_description; its motions move the arm's seven joints
    # (`moves: arm`), the fingers stay open at their initial 0.04 m except while it holds the
    # block (the grasps' `fingers`).
    urdf: ../robots/franka_description/robots/panda_arm_hand.urdf
    # The Panda's collision meshes are convex already (their hulls have their 2364 triangles);
    # hulls for the fingers too (32 triangles each, kept as meshes by `auto`) halved the
    # post-processing time (seeds 1 and 3: 0.68 -> 0.28 s, 0.80 -> 0.37 s), the search's the same.
    collision_model: hull
    package_path: [../robots]             # package://franka_description/... is ../robots/franka_description/...
    color: [0.95, 0.95, 0.95]
    groups:
      arm: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    moves: arm
    frames:
      # The tool centre point, between the finger pads: 0.1034 m along the hand's z axis.
      - {name: gripper, link: panda_hand, pose: {xyz: [0, 0, 0.1034]}, touch_links: [panda_leftfinger, panda_rightfinger]}
    initial: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: -2.356, panda_joint5: 0,
              panda_joint6: 1.571, panda_joint7: 0.785, panda_finger_joint1: 0.04}

objects:
  - name: block
    color: [0.85, 0.2, 0.2]
    shapes: [{box: {size: [0.03, 0.03, 0.08]}, pose: {xyz: [0, 0, 0.04]}}]   # its frame at the bottom centre
    pose: {xyz: [-0.05, -0.3, 0.001], relative_to: table/top}
    grasps:
      # From above: the gripper frame's z axis (out of the hand) points down, the tool centre
      # point 0.015 m below the block's top, so the fingers hold its top 0.024 m and the hand's
      # palm stays 0.022 m above it; two yaws 90 degrees apart. The search plans with the
      # fingers open (0.04: 0.08 m apart); holding the block they are closed on its 0.03 m
      # (0.015 each), closing after the pick and opening before the Panda leaves the place.
      # The approach: the gripper comes down onto the block, and lifts it, along a straight
      # vertical line 0.08 m long (backing off is -z of the gripper frame, up in the world).
      - name: top
        frame: gripper
        pose: {xyz: [0, 0, 0.065], rpy: [3.14159265358979, 0, 0]}
        approach: {direction: [0, 0, -1], distance: 0.08}
        fingers: {panda_finger_joint1: 0.015}
      - name: top-turned
        frame: gripper
        pose: {xyz: [0, 0, 0.065], rpy: [3.14159265358979, 0, 1.5707963267949]}
        approach: {direction: [0, 0, -1], distance: 0.08}
        fingers: {panda_finger_joint1: 0.015}
    placements:
      - {on: table, offset: {xyz: [0, 0, 0.001]}}
