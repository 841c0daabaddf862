# An outside tester's cell: a UR5e-like arm with a 2F-85-like linkage gripper (pads on followers
# closed to the driven links by connect constraints), a Panda-like 7-joint arm with two slide
# fingers, a main table turned 30 degrees and a side table turned -20 degrees (arm_b only).
scene: mixed
mjcf: scene.xml
home_keyframe: home
end_effectors:
  arm_a:
    kind: hand
    tool:
      body: gripper_base
      # between the pads; z out of the palm, x along the closing axis (the base's y)
      offset: {position: [0, 0, 0.14], quaternion_wxyz: [0.70710678, 0, 0, 0.70710678]}
    arm_joints: [ur_shoulder_pan, ur_shoulder_lift, ur_elbow, ur_wrist_1, ur_wrist_2, ur_wrist_3]
    hand:
      actuators: [fingers_actuator]
      open: [0]
      closed: [255]
  arm_b:
    kind: hand
    tool:
      body: pb_hand
      offset: {position: [0, 0, 0.08], quaternion_wxyz: [0.70710678, 0, 0, 0.70710678]}
    arm_joints: [pb_j1, pb_j2, pb_j3, pb_j4, pb_j5, pb_j6, pb_j7]
    hand:
      joints: [pb_left_finger, pb_right_finger]
      open: [0, 0]
      closed: [0.04, 0.04]
  main_table:
    kind: surface
    geom: main_table_top
  side_table:
    kind: surface
    geom: side_table_top
objects:
  box:
    body: box
  cylinder:
    body: cylinder
