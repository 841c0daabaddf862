# Binds the end-effectors and objects of databases/vito_pair.yaml to scene.xml (generated
# by generate.py: two Vito robots, A at y = -0.6 and B at y = +0.6, names prefixed a_ / b_).
scene: vito_pair
mjcf: scene.xml
home_keyframe: home
end_effectors:
  a_left_hand:
    kind: hand
    site: a_left_ee
    arm_joints: [a_left_j1, a_left_j2, a_left_j3, a_left_j4, a_left_j5, a_left_j6, a_left_j7]
    arm_actuators: [a_left_j1, a_left_j2, a_left_j3, a_left_j4, a_left_j5, a_left_j6, a_left_j7]
    hand:
      actuators: [a_left_finger_a, a_left_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [a_left_finger_a, a_left_finger_b]
  a_right_hand:
    kind: hand
    site: a_right_ee
    arm_joints: [a_right_j1, a_right_j2, a_right_j3, a_right_j4, a_right_j5, a_right_j6, a_right_j7]
    arm_actuators: [a_right_j1, a_right_j2, a_right_j3, a_right_j4, a_right_j5, a_right_j6, a_right_j7]
    hand:
      actuators: [a_right_finger_a, a_right_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [a_right_finger_a, a_right_finger_b]
  b_left_hand:
    kind: hand
    site: b_left_ee
    arm_joints: [b_left_j1, b_left_j2, b_left_j3, b_left_j4, b_left_j5, b_left_j6, b_left_j7]
    arm_actuators: [b_left_j1, b_left_j2, b_left_j3, b_left_j4, b_left_j5, b_left_j6, b_left_j7]
    hand:
      actuators: [b_left_finger_a, b_left_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [b_left_finger_a, b_left_finger_b]
  b_right_hand:
    kind: hand
    site: b_right_ee
    arm_joints: [b_right_j1, b_right_j2, b_right_j3, b_right_j4, b_right_j5, b_right_j6, b_right_j7]
    arm_actuators: [b_right_j1, b_right_j2, b_right_j3, b_right_j4, b_right_j5, b_right_j6, b_right_j7]
    hand:
      actuators: [b_right_finger_a, b_right_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [b_right_finger_a, b_right_finger_b]
  table:
    kind: surface
    geom: table_top
    frame_site: table_surface
objects:
  cylinder:
    body: cylinder
    geoms: [cylinder]
