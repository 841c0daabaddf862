# The Vito binding (baton/scenes/vito/binding.yaml) and the side table of scene.xml.
scene: vito_side
mjcf: scene.xml
home_keyframe: home
end_effectors:
  left_hand:
    kind: hand
    site: left_ee
    arm_joints: [left_j1, left_j2, left_j3, left_j4, left_j5, left_j6, left_j7]
    arm_actuators: [left_j1, left_j2, left_j3, left_j4, left_j5, left_j6, left_j7]
    hand:
      actuators: [left_finger_a, left_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [left_finger_a, left_finger_b]
  right_hand:
    kind: hand
    site: right_ee
    arm_joints: [right_j1, right_j2, right_j3, right_j4, right_j5, right_j6, right_j7]
    arm_actuators: [right_j1, right_j2, right_j3, right_j4, right_j5, right_j6, right_j7]
    hand:
      actuators: [right_finger_a, right_finger_b]
      open: [0.0, 0.0]
      closed: [0.05, 0.05]
    finger_geoms: [right_finger_a, right_finger_b]
  table:
    kind: surface
    geom: table_top
    frame_site: table_surface
  side:
    kind: surface
    geom: side_top
    frame_site: side_surface
objects:
  cylinder:
    body: cylinder
    geoms: [cylinder]
