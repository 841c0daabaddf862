# Binds the end-effectors and object of databases/twin6_cylinder.yaml to scene.xml, which
# includes the robot (twin6.xml) as published models are written: no tool site, unnamed
# actuators (found from the joints they drive), no keyframe, the table a plain box geom.
scene: twin6
mjcf: scene.xml
# arms raised beside the table, grippers pointing down 40 cm above it, outside the
# workspaces, fingers open (joints not named keep qpos0: fingers open, cylinder as placed)
home:
  left_shoulder_pan: 1.164
  left_shoulder_lift: -0.412
  left_elbow: 1.806
  left_wrist_1: 0.177
  left_wrist_2: 1.571
  left_wrist_3: 0.406
  right_shoulder_pan: -1.164
  right_shoulder_lift: -0.412
  right_elbow: 1.806
  right_wrist_1: 0.177
  right_wrist_2: -1.571
  right_wrist_3: 0.406
end_effectors:
  left_hand:
    kind: hand
    # midway between the finger pads, 15 mm back from the fingertips; z along the
    # approach, x along the closing axis (the convention the grasps assume)
    tool:
      body: left_gripper
      offset: {position: [0.0, 0.0, 0.125]}
    arm_joints: [left_shoulder_pan, left_shoulder_lift, left_elbow, left_wrist_1, left_wrist_2, left_wrist_3]
    hand:
      joints: [left_finger_a, left_finger_b]
      open: [0.0, 0.0]
      closed: [0.9, 0.9]
    finger_geoms: [left_finger_a, left_finger_b]
  right_hand:
    kind: hand
    tool:
      body: right_gripper
      offset: {position: [0.0, 0.0, 0.125]}
    arm_joints: [right_shoulder_pan, right_shoulder_lift, right_elbow, right_wrist_1, right_wrist_2, right_wrist_3]
    hand:
      joints: [right_finger_a, right_finger_b]
      open: [0.0, 0.0]
      closed: [0.9, 0.9]
    finger_geoms: [right_finger_a, right_finger_b]
  table:
    kind: surface
    geom: table_top
objects:
  cylinder:
    body: cylinder
    geoms: [cylinder]
