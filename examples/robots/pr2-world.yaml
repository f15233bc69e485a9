# A Willow Garage PR2 (examples/robots/pr2_description) on the floor before a table, torso half up,
# arms raised at its sides, gripper fingers half open. `asymov check` reports no collision.
asymov_world: 1
name: pr2-table
workspace: {min: [-3, -3, 0], max: [3, 3, 2.5]}

static:
  - name: floor
    collides: false
    color: [0.8, 0.8, 0.8]
    shapes: [{box: {size: [6, 6, 0.02]}, pose: {xyz: [0, 0, -0.01]}}]
  - name: table
    pose: {xyz: [1.3, 0, 0]}
    color: "#8b5a2b"
    shapes:
      - {name: top, box: {size: [0.8, 1.2, 0.04]}, pose: {xyz: [0, 0, 0.72]}}
      - {name: legs, box: {size: [0.7, 1.1, 0.7]}, pose: {xyz: [0, 0, 0.35]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.74]}, size: [0.8, 1.2]}

robots:
  - name: pr2
    urdf: pr2_description/urdf/pr2_simplified.urdf   # its meshes are relative to the URDF file
    base: {xyz: [0, 0, 0]}          # the URDF's world_link; the base moves by its joints x, y, theta
    groups:
      base: [x, y, theta]
      torso: [torso_lift_joint]
      right_arm: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint,
                  r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
      left_arm: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint,
                 l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
      head: [head_pan_joint, head_tilt_joint]
    # The collision meshes are the visual ones: each shoulder's pan link and upper arm (two moving
    # joints apart, lift and roll) overlap around the roll joint at nearly every configuration
    # (tried shoulder lift 0 to 1.2 with upper arm roll -3 to 0): never checked.
    # The search checks the links' convex hulls (collision_model, docs/world-format.md): the
    # next pairs, two moving joints apart, have hulls that overlap at every one of 2000 random
    # configurations (bench/geometry/collision_model_bench), while their meshes touched at none.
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
      # These pairs' hulls overlap at 100 or more of 20000 random configurations of the torso
      # and both arms (up to 35%: the torso and an upper arm), their meshes at none (MoveIt's
      # "never in collision" test, on the meshes): with them checked, every configuration that
      # folds an arm close to the body was refused, such as the left arm's top grasps of
      # blocksworld C's block b. A pair left out is never checked, by the fine check either.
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
      torso_lift_joint: 0.15
      r_shoulder_pan_joint: -0.39
      r_shoulder_lift_joint: 0.33
      r_upper_arm_roll_joint: 0
      r_elbow_flex_joint: -1.52
      r_forearm_roll_joint: 0
      r_wrist_flex_joint: -1.22
      r_wrist_roll_joint: 0
      l_shoulder_pan_joint: 0.39
      l_shoulder_lift_joint: 0.33
      l_upper_arm_roll_joint: 0
      l_elbow_flex_joint: -1.52
      l_forearm_roll_joint: 0
      l_wrist_flex_joint: -1.22
      l_wrist_roll_joint: 0
      r_gripper_l_finger_joint: 0.3
      l_gripper_l_finger_joint: 0.3
