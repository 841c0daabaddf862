# Binds a database's end-effectors "arm" and "table" and object "can" to scene.xml without
# editing it: tool frame as body + offset, actuators found from the joints, the table's mesh
# top face, home as joint values.
scene: byo
mjcf: scene.xml
home:
  shoulder_lift: 0.4
  elbow: 1.2
  wrist_pitch: 1.0
end_effectors:
  arm:
    kind: hand
    tool:
      body: arm6_hand
      # Baton's tool frame: z along the approach (out of the palm), x along the closing axis
      # (this gripper closes along the hand body's y: a quarter turn about z)
      offset: {position: [0.0, 0.0, 0.09], quaternion_wxyz: [0.70710678, 0.0, 0.0, 0.70710678]}
    arm_joints: [shoulder_pan, shoulder_lift, elbow, wrist_roll, wrist_pitch, wrist_twist]
    hand:
      joints: [finger_left, finger_right]
      open: [0.0, 0.0]
      closed: [0.04, 0.04]
  table:
    kind: surface
    geom: table
objects:
  can:
    body: can
    geoms: [can]
