scene: panda_pair
mjcf: scene.xml
home_keyframe: home
end_effectors:
  left_hand:
    kind: hand
    tool:
      body: left_hand
      offset: {position: [0, 0, 0.1034], quaternion_wxyz: [0.70710678, 0, 0, 0.70710678]}
    arm_joints: [left_joint1, left_joint2, left_joint3, left_joint4, left_joint5, left_joint6, left_joint7]
    hand:
      actuators: [left_gripper]
      open: [255]
      closed: [0]
  right_hand:
    kind: hand
    tool:
      body: right_hand
      offset: {position: [0, 0, 0.1034], quaternion_wxyz: [0.70710678, 0, 0, 0.70710678]}
    arm_joints: [right_joint1, right_joint2, right_joint3, right_joint4, right_joint5, right_joint6, right_joint7]
    hand:
      actuators: [right_gripper]
      open: [255]
      closed: [0]
  table:
    kind: surface
    geom: table_top
objects:
  box:
    body: box
  cylinder:
    body: cylinder
