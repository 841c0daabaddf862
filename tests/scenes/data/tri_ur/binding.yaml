# The tester's binding of scene.xml (both pads listed; test_tri_ur.py binds the hands by
# their actuators alone too).
scene: tri_ur
mjcf: scene.xml
home_keyframe: home
end_effectors:
  arm_a:
    kind: hand
    site: a_tcp
    arm_joints: [a_j1, a_j2, a_j3, a_j4, a_j5, a_j6]
    hand: {actuators: [a_grip], open: [0.0], closed: [0.045]}
    finger_geoms: [a_pad_l, a_pad_r]
  arm_b:
    kind: hand
    site: b_tcp
    arm_joints: [b_j1, b_j2, b_j3, b_j4, b_j5, b_j6]
    hand: {actuators: [b_grip], open: [0.0], closed: [0.045]}
    finger_geoms: [b_pad_l, b_pad_r]
  arm_c:
    kind: hand
    site: c_tcp
    arm_joints: [c_j1, c_j2, c_j3, c_j4, c_j5, c_j6]
    hand: {actuators: [c_grip], open: [0.0], closed: [0.045]}
    finger_geoms: [c_pad_l, c_pad_r]
  table: {kind: surface, geom: table}
  shelf: {kind: surface, geom: shelf}
objects:
  box: {body: box}
