# The exemplary database of the paper's Fig. 4 (Marino et al., "High-Level Planning for
# Dual Arm Object Passing Tasks"): one cylinder, a table and two arms, three workspaces in a
# row on the table, nine grasps and the grasp transitions of the figure. Its state graph
# (Fig. 5) has 21 nodes.
#
# Geometry (not in the figure, chosen to be plausible): the robot stands at the origin facing
# +x, its left is +y; the table top is the plane z = 0 and the workspaces are 0.3 m wide
# strips on it. The object frame is at the cylinder's centre, z along its axis. Hand poses
# have their z axis along the approach direction.
format: baton-db/1
name: paper-fig4
description: The exemplary database of Fig. 4 of Marino et al. (3 end-effectors, 3 workspaces, 9 grasps).

objects:
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.035, height: 0.20}

end_effectors:
  - id: e1
    name: Table
    movable: false
    workspaces: [w1, w2, w3]
  - id: e2
    name: LeftArm
    movable: true
    workspaces: [w1, w2]
  - id: e3
    name: RightArm
    movable: true
    workspaces: [w2, w3]

workspaces:
  - id: w1
    name: Left
    adjacent: [w2]
    polygon: [[0.35, 0.15], [0.75, 0.15], [0.75, 0.45], [0.35, 0.45]]
    z: [0.0, 0.6]
  - id: w2
    name: Middle
    adjacent: [w1, w3]
    polygon: [[0.35, -0.15], [0.75, -0.15], [0.75, 0.15], [0.35, 0.15]]
    z: [0.0, 0.6]
  - id: w3
    name: Right
    adjacent: [w2]
    polygon: [[0.35, -0.45], [0.75, -0.45], [0.75, -0.15], [0.35, -0.15]]
    z: [0.0, 0.6]

grasps:
  # Table "grasps": resting poses of the object in the surface frame.
  - id: g1
    object: cylinder
    end_effector: e1
    name: TopTable        # standing upright
    transitions: [g5, g6, g8, g9]
    object_in_end_effector: {position: [0.0, 0.0, 0.10], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: g2
    object: cylinder
    end_effector: e1
    name: SideTable       # lying on its side
    transitions: [g5, g8]
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
  - id: g3
    object: cylinder
    end_effector: e1
    name: BottomTable     # standing upside down
    transitions: [g4, g5, g7, g8]
    object_in_end_effector: {position: [0.0, 0.0, 0.10], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}

  # Left arm: top (from above), side (horizontal, mid height), bottom (horizontal, low).
  - id: g4
    object: cylinder
    end_effector: e2
    name: TopLeftArm
    transitions: [g3, g8, g9]
    approach:
      - {position: [0.0, 0.0, 0.25], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.14], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.14], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 0.6, 1.0]
  - id: g5
    object: cylinder
    end_effector: e2
    name: SideLeftArm
    transitions: [g1, g2, g3, g7, g9]
    approach:
      - {position: [-0.20, 0.0, 0.0], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
      - {position: [-0.06, 0.0, 0.0], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.06], quaternion_wxyz: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}
    hand: [0.0, 0.6, 1.0]
  - id: g6
    object: cylinder
    end_effector: e2
    name: BottomLeftArm
    transitions: [g1, g7, g8]
    approach:
      - {position: [-0.20, 0.0, -0.06], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
      - {position: [-0.06, 0.0, -0.06], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    object_in_end_effector: {position: [-0.06, 0.0, 0.06], quaternion_wxyz: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}
    hand: [0.0, 0.6, 1.0]

  # Right arm: the same three grasps.
  - id: g7
    object: cylinder
    end_effector: e3
    name: TopRightArm
    transitions: [g3, g5, g6]
    approach:
      - {position: [0.0, 0.0, 0.25], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.14], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.14], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 0.6, 1.0]
  - id: g8
    object: cylinder
    end_effector: e3
    name: SideRightArm
    transitions: [g1, g2, g3, g4, g6]
    approach:
      - {position: [-0.20, 0.0, 0.0], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
      - {position: [-0.06, 0.0, 0.0], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.06], quaternion_wxyz: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}
    hand: [0.0, 0.6, 1.0]
  - id: g9
    object: cylinder
    end_effector: e3
    name: BottomRightArm
    transitions: [g1, g4, g5]
    approach:
      - {position: [-0.20, 0.0, -0.06], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
      - {position: [-0.06, 0.0, -0.06], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    object_in_end_effector: {position: [-0.06, 0.0, 0.06], quaternion_wxyz: [0.7071067811865476, 0.0, -0.7071067811865476, 0.0]}
    hand: [0.0, 0.6, 1.0]
