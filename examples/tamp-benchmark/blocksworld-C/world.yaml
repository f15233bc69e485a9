# Imported by `asymov import-tamp-xml` from blocksworldC.xml (the TAMP benchmark's XML format: docs/tamp-benchmark.md).
# Every warning and rule of the import is printed by the command; the file's own object names are kept.
asymov_world: 1
name: blocksworldC
workspace: {min: [-0.901, -1.751, -1.041], max: [1.951, 1.751, 1.061]}

static:
  - name: blue_tray
    color: [0.016269, 0, 0.8]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/tray_blue.obj}}]
    pose: {xyz: [0.45, 0.45, -0.205]}
    surfaces:
      - {name: sssp-0, pose: {xyz: [-0.15, 0.15, 0]}, size: [0.3, 0.3]}
  - name: red_tray
    color: [0.8, 0, 0]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/tray_red.obj}}]
    pose: {xyz: [0.45, -0.75, -0.655]}
    surfaces:
      - {name: sssp-0, pose: {xyz: [-0.15, 0.15, 0]}, size: [0.3, 0.3]}
  - name: table
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/table_narrow.obj}}]
    pose: {xyz: [0.9, -0.4, -0.97]}
    surfaces:
      - {name: sssp-0, pose: {xyz: [-0.34, 0.415, 0.78]}, size: [0.48, 0.63]}
  - name: table_ceiling
    color: [0.8, 0.8, 0.8]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/table_ceiling.obj}}]
    pose: {xyz: [0.95, -0.43, 0.33]}

robots:
  - name: pr2
    urdf: ../../robots/pr2_description/urdf/pr2_simplified.urdf
    base: {xyz: [0, 0, -0.94]}
    groups:
      base: [x, y, theta]
      torso: [torso_lift_joint]
      right_arm: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      left_arm: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      torso-right_arm: [torso_lift_joint, r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      torso-left_arm: [torso_lift_joint, l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      head: [head_pan_joint, head_tilt_joint]
      torso-arms: [torso_lift_joint, r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint, l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
    moves: torso-arms
    frames:
      - {name: r_gripper, link: r_gripper_tool_frame, touch_links: [r_gripper_l_finger_link, r_gripper_r_finger_link, r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]}
      - {name: l_gripper, link: l_gripper_tool_frame, touch_links: [l_gripper_l_finger_link, l_gripper_r_finger_link, l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link]}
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
      - [torso_lift_link, r_upper_arm_link]
      - [torso_lift_link, l_upper_arm_link]
      - [r_upper_arm_link, r_forearm_link]
      - [l_upper_arm_link, l_forearm_link]
      - [r_forearm_link, r_gripper_r_finger_link]
      - [r_forearm_link, r_gripper_l_finger_link]
      - [l_forearm_link, l_gripper_l_finger_link]
      - [l_forearm_link, l_gripper_r_finger_link]
      - [base_link, r_upper_arm_link]
      - [base_link, l_upper_arm_link]
      - [l_shoulder_pan_link, l_elbow_flex_link]
      - [r_upper_arm_link, r_forearm_cam_frame]
      - [l_upper_arm_link, l_forearm_cam_frame]
      - [r_shoulder_pan_link, r_forearm_roll_link]
      - [l_shoulder_pan_link, l_forearm_roll_link]
      - [torso_lift_link, r_upper_arm_roll_link]
      - [torso_lift_link, l_upper_arm_roll_link]
    initial:
      x: 0.1
      y: 0
      theta: 0
      torso_lift_joint: 0.1
      r_shoulder_pan_joint: -0.5
      r_shoulder_lift_joint: 0
      r_upper_arm_roll_joint: 0
      r_elbow_flex_joint: -0.16
      r_forearm_roll_joint: 0
      r_wrist_flex_joint: -0.11
      r_wrist_roll_joint: 0
      l_shoulder_pan_joint: 0.5
      l_shoulder_lift_joint: 0
      l_upper_arm_roll_joint: 0
      l_elbow_flex_joint: -0.16
      l_forearm_roll_joint: 0
      l_wrist_flex_joint: -0.11
      l_wrist_roll_joint: 0
      r_gripper_l_finger_joint: 0.548
      l_gripper_l_finger_joint: 0.548

objects:
  - name: block_a
    color: [1, 1, 1]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/cubeA.obj}}]
    pose: {xyz: [0.6, -0.1, -0.189]}    # on table/sssp-0
    surfaces:
      - {name: sssp-0, pose: {xyz: [0, 0, 0.08]}, size: [0.001, 0.001]}
    grasps:
      - {name: top-r, frame: r_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: top-l, frame: l_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [blue_tray, red_tray, block_b, block_c, table], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: block_b
    color: [1, 1, 1]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/cubeB.obj}}]
    pose: {xyz: [0.3, 0.6, -0.204]}    # on blue_tray/sssp-0
    surfaces:
      - {name: sssp-0, pose: {xyz: [0, 0, 0.08]}, size: [0.001, 0.001]}
    grasps:
      - {name: top-r, frame: r_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: top-l, frame: l_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [blue_tray, red_tray, block_a, block_c, table], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: block_c
    color: [1, 1, 1]
    shapes: [{mesh: {file: ../problem2/blocksworld_meshes/cubeC.obj}}]
    pose: {xyz: [0.3, -0.6, -0.654]}    # on red_tray/sssp-0
    surfaces:
      - {name: sssp-0, pose: {xyz: [0, 0, 0.08]}, size: [0.001, 0.001]}
    grasps:
      - {name: top-r, frame: r_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: top-l, frame: l_gripper, pose: {xyz: [0.06, 0, 0], rpy: [0, 1.570796327, -3.141592654]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [blue_tray, red_tray, block_a, block_b, table], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
