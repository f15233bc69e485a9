# The PR2 of ../robots/pr2_description in two rooms joined by a doorway: two boxes stand on
# table-1 in the west room, and the PR2 brings both to table-2 in the east room, one in each
# gripper. Configurations and the figures behind them: geometry.md.
asymov_world: 1
name: pr2-two-tables
workspace: {min: [-2.2, -1.3, 0], max: [2.2, 1.3, 2.0]}

static:
  - name: floor
    collides: false
    color: [0.8, 0.8, 0.8]
    shapes: [{box: {size: [4.4, 2.6, 0.02]}, pose: {xyz: [0, 0, -0.01]}}]
  - name: wall                               # at x = 0, a doorway 1.2 m wide at y in [-0.6, 0.6]
    color: [0.6, 0.6, 0.65]
    shapes:
      # Each piece runs past the workspace's y limit by more than half the base (0.334 m): the
      # only way between the rooms is the doorway.
      - {name: south, box: {size: [0.1, 1.1, 1.6]}, pose: {xyz: [0, -1.15, 0.8]}}
      - {name: north, box: {size: [0.1, 1.1, 1.6]}, pose: {xyz: [0, 1.15, 0.8]}}
  - name: table-1
    pose: {xyz: [-1.6, -0.4, 0]}
    color: "#8b5a2b"
    shapes:
      - {name: top, box: {size: [0.5, 0.9, 0.04]}, pose: {xyz: [0, 0, 0.68]}}
      - {name: legs, box: {size: [0.4, 0.8, 0.66]}, pose: {xyz: [0, 0, 0.33]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.7]}, size: [0.5, 0.9]}
  - name: table-2
    pose: {xyz: [1.6, 0.4, 0]}
    color: "#8b5a2b"
    shapes:
      - {name: top, box: {size: [0.5, 0.9, 0.04]}, pose: {xyz: [0, 0, 0.68]}}
      - {name: legs, box: {size: [0.4, 0.8, 0.66]}, pose: {xyz: [0, 0, 0.33]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.7]}, size: [0.5, 0.9]}

robots:
  - name: pr2
    urdf: ../robots/pr2_description/urdf/pr2_simplified.urdf   # its meshes are relative to the URDF file
    base: {xyz: [0, 0, 0]}
    groups:
      base: [x, y, theta]
      torso: [torso_lift_joint]
      right_arm: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint,
                  r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      left_arm: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint,
                 l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      head: [head_pan_joint, head_tilt_joint]
    # The roadmaps move the base; an arm moves alone between the base's roadmap and a grasp
    # (the links file's `reach`), the torso, the head and the other arm still.
    moves: base
    frames:
      # The tool frames between the finger tips (0.18 m along the palm's x axis); the fingers and
      # their tips may touch what the gripper holds.
      - {name: r_gripper, link: r_gripper_tool_frame,
         touch_links: [r_gripper_l_finger_link, r_gripper_r_finger_link, r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]}
      - {name: l_gripper, link: l_gripper_tool_frame,
         touch_links: [l_gripper_l_finger_link, l_gripper_r_finger_link, l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link]}
    # The first 16 pairs as in ../robots/pr2-world.yaml (why: there). The last six have convex
    # hulls (what the search checks) that overlap where their meshes touch nowhere in the joint
    # range (tests/e2e/pr2_two_tables_world_test.cpp, geometry.md): each upper arm and its forearm
    # (across the elbow flex and forearm roll joints) whenever the elbow is bent past -1.8 rad
    # (the tuck below bends it to -1.862), and each forearm and its two finger links (across the
    # wrist flex, wrist roll and finger joints) when the wrist is bent past -1.77 rad with the
    # fingers open (the tuck: -1.831).
    disabled_collisions:
      - [r_shoulder_pan_link, r_upper_arm_link]
      - [l_shoulder_pan_link, l_upper_arm_link]
      - [base_link, r_shoulder_pan_link]
      - [base_link, l_shoulder_pan_link]
      - [torso_lift_link, r_shoulder_lift_link]
      - [torso_lift_link, l_shoulder_lift_link]
      - [r_shoulder_pan_link, r_upper_arm_roll_link]
      - [l_shoulder_pan_link, l_upper_arm_roll_link]
      - [r_upper_arm_link, r_forearm_roll_link]
      - [l_upper_arm_link, l_forearm_roll_link]
      - [r_forearm_link, r_wrist_roll_link]
      - [l_forearm_link, l_wrist_roll_link]
      - [r_forearm_link, r_gripper_palm_link]
      - [l_forearm_link, l_gripper_palm_link]
      - [r_forearm_link, r_gripper_motor_accelerometer_link]
      - [l_forearm_link, l_gripper_motor_accelerometer_link]
      - [r_upper_arm_link, r_forearm_link]
      - [l_upper_arm_link, l_forearm_link]
      - [r_forearm_link, r_gripper_l_finger_link]
      - [r_forearm_link, r_gripper_r_finger_link]
      - [l_forearm_link, l_gripper_l_finger_link]
      - [l_forearm_link, l_gripper_r_finger_link]
    # The arms tucked: each gripper in front of the chest, horizontal, turned inward (the right
    # gripper's tool frame 0.35 m ahead of the base centre, 0.10 m right, 1.30 m high, pointing
    # 1.2 rad left of ahead; the left arm the mirror image). The same arm values are the carry
    # configuration of each arm (a box held by any of its grasps stays within 0.341 m of the
    # base's centre line, the base's half width being 0.334 m). geometry.md.
    initial:
      x: -1.2
      y: 0.8
      theta: 0
      torso_lift_joint: 0.15
      r_shoulder_pan_joint: -0.104
      r_shoulder_lift_joint: -0.2
      r_upper_arm_roll_joint: 0.145
      r_elbow_flex_joint: -1.862
      r_forearm_roll_joint: -1.771
      r_wrist_flex_joint: -1.831
      r_wrist_roll_joint: -2.696
      l_shoulder_pan_joint: 0.104
      l_shoulder_lift_joint: -0.2
      l_upper_arm_roll_joint: -0.145
      l_elbow_flex_joint: -1.862
      l_forearm_roll_joint: 1.771
      l_wrist_flex_joint: -1.831
      l_wrist_roll_joint: 2.696
      r_gripper_l_finger_joint: 0.54
      l_gripper_l_finger_joint: 0.54

objects:
  - name: box-a
    color: [0.85, 0.2, 0.2]
    shapes: [{box: {size: [0.05, 0.05, 0.12]}, pose: {xyz: [0, 0, 0.06]}}]   # its frame at the bottom centre
    pose: {xyz: [0.13, -0.18, 0.001], relative_to: table-1/top}
    grasps:
      # From the side, the gripper horizontal (its z axis up), the tool frame on the box's axis
      # 0.09 m above its bottom; four yaws, one per face (right-side-0 has the gripper's x axis
      # along the box's +x). The approach backs off 0.1 m along the gripper's -x (out of the
      # palm). The fingers close to 0.28 rad: their tips first touch the 0.05 m box at 0.295.
      - name: right-side
        frame: r_gripper
        pose: {xyz: [0, 0, -0.09]}
        family: {axis: [0, 0, 1], angles: 4}
        approach: {direction: [-1, 0, 0], distance: 0.1}
        fingers: {r_gripper_l_finger_joint: 0.28}
      - name: left-side
        frame: l_gripper
        pose: {xyz: [0, 0, -0.09]}
        family: {axis: [0, 0, 1], angles: 4}
        approach: {direction: [-1, 0, 0], distance: 0.1}
        fingers: {l_gripper_l_finger_joint: 0.28}
    placements:
      - {on: [table-1, table-2], offset: {xyz: [0, 0, 0.001]}}
  - name: box-b
    color: [0.2, 0.4, 0.85]
    shapes: [{box: {size: [0.05, 0.05, 0.12]}, pose: {xyz: [0, 0, 0.06]}}]
    pose: {xyz: [0.13, 0.18, 0.001], relative_to: table-1/top}
    grasps:
      - name: right-side
        frame: r_gripper
        pose: {xyz: [0, 0, -0.09]}
        family: {axis: [0, 0, 1], angles: 4}
        approach: {direction: [-1, 0, 0], distance: 0.1}
        fingers: {r_gripper_l_finger_joint: 0.28}
      - name: left-side
        frame: l_gripper
        pose: {xyz: [0, 0, -0.09]}
        family: {axis: [0, 0, 1], angles: 4}
        approach: {direction: [-1, 0, 0], distance: 0.1}
        fingers: {l_gripper_l_finger_joint: 0.28}
    placements:
      - {on: [table-1, table-2], offset: {xyz: [0, 0, 0.001]}}
