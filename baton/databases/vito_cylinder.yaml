format: baton-db/1
name: vito_cylinder
description: >
  A Vito-like dual-arm robot (two 7-DoF KUKA LWR-like arms with parallel grippers) and a
  table, moving one cylinder. Scene: scenes/vito (world z up, robot faces +x, left arm on
  +y, table top at z = 0.70). Workspaces are regions of the table top (x, y in the world
  frame) with a height band from the table top up. Grasp approach poses are end-effector
  site poses in the object frame (object frame: cylinder centre, z along its axis; hand
  site: origin between the finger pads, z along the approach, x along the closing axis).
  Table grasps give the resting pose in the table's surface frame (z along the normal).
  The workspace polygons follow the arms' reach (the region near a shoulder and the far
  side of the middle are out of reach), checked with `baton reach` (IK sampling of every
  grasp's approach and a 10 cm lift, collision-free): every hand reaches every position
  of the workspaces it lists, and hands off in the middle at 15-25 cm above the table.

objects:
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.035, height: 0.20}

end_effectors:
  - id: table
    name: Table
    movable: false
    workspaces: [left, middle, right]
  - id: left_hand
    name: LeftHand
    movable: true
    workspaces: [left, middle]
  - id: right_hand
    name: RightHand
    movable: true
    workspaces: [middle, right]

workspaces:
  - id: left
    name: Left
    adjacent: [middle]
    polygon: [[0.47, 0.12], [0.50, 0.38], [0.72, 0.38], [0.70, 0.12]]
    z: [0.70, 1.30]
  - id: middle
    name: Middle
    adjacent: [left, right]
    polygon: [[0.40, -0.12], [0.52, -0.12], [0.60, -0.04], [0.60, 0.04], [0.52, 0.12], [0.40, 0.12]]
    z: [0.70, 1.30]
  - id: right
    name: Right
    adjacent: [middle]
    polygon: [[0.47, -0.12], [0.70, -0.12], [0.72, -0.38], [0.50, -0.38]]
    z: [0.70, 1.30]

grasps:
  # ------------------------------------------------------------ table (resting poses)
  - id: table_upright
    object: cylinder
    end_effector: table
    name: TableUpright
    transitions: [right_top, right_bottom, left_top, left_bottom]
    object_in_end_effector: {position: [0.0, 0.0, 0.10], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: table_lying
    object: cylinder
    end_effector: table
    name: TableLying
    transitions: [right_side, left_side]
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.70710678, 0.0, 0.70710678, 0.0]}

  # ------------------------------------------------------------ right hand
  - id: right_top
    object: cylinder
    end_effector: right_hand
    name: RightTop
    transitions: [table_upright, left_bottom]
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: right_side
    object: cylinder
    end_effector: right_hand
    name: RightSide
    transitions: [table_lying]
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: right_bottom
    object: cylinder
    end_effector: right_hand
    name: RightBottom
    transitions: [table_upright]
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]

  # ------------------------------------------------------------ left hand
  - id: left_top
    object: cylinder
    end_effector: left_hand
    name: LeftTop
    transitions: [table_upright, right_bottom]
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: left_side
    object: cylinder
    end_effector: left_hand
    name: LeftSide
    transitions: [table_lying]
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: left_bottom
    object: cylinder
    end_effector: left_hand
    name: LeftBottom
    transitions: [table_upright, right_top]
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
