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
      offset: {position: [0.0, 0.0, 0.09]}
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
