# The tester's binding of scene.xml.
scene: beamcell
mjcf: scene.xml
home: {l_j2: -0.8, l_j4: 2.0, l_j6: -1.2, r_j2: -0.8, r_j4: 2.0, r_j6: -1.2}
end_effectors:
  left:
    kind: hand
    tool: {body: l_hand, offset: {position: [0, 0, 0.09], quaternion_wxyz: [1, 0, 0, 0]}}
    arm_joints: [l_j1, l_j2, l_j3, l_j4, l_j5, l_j6, l_j7]
    hand: {joints: [l_fa, l_fb], open: [0, 0], closed: [0.05, 0.05]}
  right:
    kind: hand
    tool: {body: r_hand, offset: {position: [0, 0, 0.09], quaternion_wxyz: [1, 0, 0, 0]}}
    arm_joints: [r_j1, r_j2, r_j3, r_j4, r_j5, r_j6, r_j7]
    hand: {joints: [r_fa, r_fb], open: [0, 0], closed: [0.05, 0.05]}
  table: {kind: surface, geom: table_top}
  tray: {kind: surface, geom: tray}
objects:
  cylinder: {body: cyl}
  sphere: {body: ball}
