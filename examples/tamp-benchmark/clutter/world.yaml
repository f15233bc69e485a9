# Imported by `asymov import-tamp-xml` from clutter.xml (the TAMP benchmark's XML format: docs/tamp-benchmark.md).
# Every warning and rule of the import is printed by the command; the file's own object names are kept.
asymov_world: 1
name: clutter
workspace: {min: [-1.001, -1.427, -0.771], max: [1.941, 2.27, 1.331]}

static:
  - name: table1
    shapes: [{mesh: {file: ../problem1/hanoi_meshes/table_narrow.obj}}]
    pose: {xyz: [0.9, -0.4, -0.67]}
    surfaces:
      - {name: sssp-0, pose: {xyz: [-0.34, 0.415, 0.7653]}, size: [0.48, 0.63]}
  - name: table2
    shapes: [{mesh: {file: ../problem1/hanoi_meshes/table_narrow.obj}}]
    pose: {xyz: [0.9, 0.45, -0.67]}
    surfaces:
      - {name: sssp-0, pose: {xyz: [-0.34, 0.415, 0.7653]}, size: [0.48, 0.63]}

robots:
  - name: pr2
    urdf: ../../robots/pr2_description/urdf/pr2_simplified.urdf
    base: {xyz: [0, 0, -0.67]}
    groups:
      base: [x, y, theta]
      torso: [torso_lift_joint]
      right_arm: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      left_arm: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      torso-right_arm: [torso_lift_joint, r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      torso-left_arm: [torso_lift_joint, l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      head: [head_pan_joint, head_tilt_joint]
      torso-arms: [torso_lift_joint, r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint, l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint, l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
    moves: right_arm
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
      x: 0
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
  - name: stick_red1
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.46, -0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red2
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.46, -0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red3
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.46, 0, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red4
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.46, 0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red5
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.46, 0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red6
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.57, -0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red7
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.57, -0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_blue1
    color: [0.1, 0.2, 0.8]
    shapes: [{mesh: {file: clutter_meshes/stick_blue.obj}}]
    pose: {xyz: [0.57, 0, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red8
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.57, 0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red9
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.57, 0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red10
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.68, -0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red11
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.68, -0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red12
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.68, 0, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red13
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.68, 0.11, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
  - name: stick_red14
    color: [0.8, 0.1, 0.1]
    shapes: [{mesh: {file: clutter_meshes/stick_red.obj}}]
    pose: {xyz: [0.68, 0.22, 0.0963]}    # on table1/sssp-0
    grasps:
      - {name: side-r, frame: r_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
      - {name: side-l, frame: l_gripper, pose: {xyz: [0, 0, -0.12]}, approach: {direction: [-1, 0, 0], distance: 0.08}, family: {axis: [0, 0, 1], angles: 8}}
    placements:
      - {on: [table1, table2], offset: {xyz: [0, 0, 0.001]}, lift: 0.1}
