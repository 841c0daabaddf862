format: baton-db/1
name: panda2
description: "Derived by baton db derive from scene 'panda_pair' (objects: box, cylinder)."
objects:
  - id: box
    name: Box
    shape: {type: box, size: [0.05, 0.05, 0.05]}
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.025, height: 0.12}
end_effectors:
  - id: left_hand
    name: "Left Hand"
    movable: true
    workspaces: [middle, left]
  - id: right_hand
    name: "Right Hand"
    movable: true
    workspaces: [left, right]
  - id: table
    name: Table
    movable: false
    workspaces: [middle, left, right]
workspaces:
  - id: middle
    name: Middle
    adjacent: [left]
    polygon: [[-0.32, -0.44], [-0.16, -0.44], [-0.16, -0.28], [-0.24, -0.28], [-0.24, -0.12], [-0.08, -0.12], [-0.08, 0.12], [-0.24, 0.12], [-0.24, 0.28], [-0.16, 0.28], [-0.16, 0.44], [-0.32, 0.44]]
    z: [0.42, 1.02]
  - id: left
    name: Left
    adjacent: [middle, right]
    polygon: [[-0.24, -0.28], [-0.16, -0.28], [-0.16, -0.44], [0.16, -0.44], [0.16, -0.28], [0.24, -0.28], [0.24, -0.12], [0.08, -0.12], [0.08, 0.12], [0.24, 0.12], [0.24, 0.28], [0.16, 0.28], [0.16, 0.44], [-0.16, 0.44], [-0.16, 0.28], [-0.24, 0.28], [-0.24, 0.12], [-0.08, 0.12], [-0.08, -0.12], [-0.24, -0.12]]
    z: [0.42, 1.02]
  - id: right
    name: Right
    adjacent: [left]
    polygon: [[0.08, -0.12], [0.24, -0.12], [0.24, -0.28], [0.16, -0.28], [0.16, -0.44], [0.32, -0.44], [0.32, 0.44], [0.16, 0.44], [0.16, 0.28], [0.24, 0.28], [0.24, 0.12], [0.08, 0.12]]
    z: [0.42, 1.02]
grasps:
  - id: box.left_x_from_py
    object: box
    end_effector: left_hand
    name: left_x_from_py
    transitions: [{to: box.right_z_from_my, cost: 0.191}, {to: box.table_face_my, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.125, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.005, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_my
    object: box
    end_effector: left_hand
    name: left_x_from_my
    transitions: [{to: box.right_z_from_py, cost: 0.191}, {to: box.table_face_py, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, -0.125, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.005, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_pz
    object: box
    end_effector: left_hand
    name: left_x_from_pz
    transitions: [{to: box.table_face_mz, cost: 0.4}]
    quality: 0.64
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_mz
    object: box
    end_effector: left_hand
    name: left_x_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, -0.125], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.005], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_px
    object: box
    end_effector: left_hand
    name: left_y_from_px
    transitions: [{to: box.right_z_from_mx, cost: 0.191}, {to: box.table_face_mx, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.125, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.005, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_mx
    object: box
    end_effector: left_hand
    name: left_y_from_mx
    transitions: [{to: box.right_z_from_px, cost: 0.191}, {to: box.table_face_px, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [-0.125, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.005, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_pz
    object: box
    end_effector: left_hand
    name: left_y_from_pz
    transitions: [{to: box.table_face_mz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_mz
    object: box
    end_effector: left_hand
    name: left_y_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, -0.125], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.left_z_from_px
    object: box
    end_effector: left_hand
    name: left_z_from_px
    transitions: [{to: box.right_y_from_mx, cost: 0.191}, {to: box.table_face_mx, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.125, 0.0, 0.0], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
      - {position: [0.005, 0.0, 0.0], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_z_from_mx
    object: box
    end_effector: left_hand
    name: left_z_from_mx
    transitions: [{to: box.right_y_from_px, cost: 0.191}, {to: box.table_face_px, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [-0.125, 0.0, 0.0], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
      - {position: [-0.005, 0.0, 0.0], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.left_z_from_py
    object: box
    end_effector: left_hand
    name: left_z_from_py
    transitions: [{to: box.right_x_from_my, cost: 0.191}, {to: box.table_face_my, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.125, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, 0.5]}
      - {position: [0.0, 0.005, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, -0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.left_z_from_my
    object: box
    end_effector: left_hand
    name: left_z_from_my
    transitions: [{to: box.right_x_from_py, cost: 0.191}, {to: box.table_face_py, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, -0.125, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
      - {position: [0.0, -0.005, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_py
    object: box
    end_effector: right_hand
    name: right_x_from_py
    transitions: [{to: box.left_z_from_my, cost: 0.191}, {to: box.table_face_my, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.125, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.005, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_my
    object: box
    end_effector: right_hand
    name: right_x_from_my
    transitions: [{to: box.left_z_from_py, cost: 0.191}, {to: box.table_face_py, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, -0.125, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.005, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_pz
    object: box
    end_effector: right_hand
    name: right_x_from_pz
    transitions: [{to: box.table_face_mz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_mz
    object: box
    end_effector: right_hand
    name: right_x_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, -0.125], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.005], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_px
    object: box
    end_effector: right_hand
    name: right_y_from_px
    transitions: [{to: box.left_z_from_mx, cost: 0.191}, {to: box.table_face_mx, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.125, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.005, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_mx
    object: box
    end_effector: right_hand
    name: right_y_from_mx
    transitions: [{to: box.left_z_from_px, cost: 0.191}, {to: box.table_face_px, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [-0.125, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.005, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_pz
    object: box
    end_effector: right_hand
    name: right_y_from_pz
    transitions: [{to: box.table_face_mz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_mz
    object: box
    end_effector: right_hand
    name: right_y_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.0, -0.125], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.right_z_from_px
    object: box
    end_effector: right_hand
    name: right_z_from_px
    transitions: [{to: box.left_y_from_mx, cost: 0.191}, {to: box.table_face_mx, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.125, 0.0, 0.0], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
      - {position: [0.005, 0.0, 0.0], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_z_from_mx
    object: box
    end_effector: right_hand
    name: right_z_from_mx
    transitions: [{to: box.left_y_from_px, cost: 0.191}, {to: box.table_face_px, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [-0.125, 0.0, 0.0], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
      - {position: [-0.005, 0.0, 0.0], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 0.7071067811865475, 0.0, 0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.right_z_from_py
    object: box
    end_effector: right_hand
    name: right_z_from_py
    transitions: [{to: box.left_x_from_my, cost: 0.191}, {to: box.table_face_my, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, 0.125, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, 0.5]}
      - {position: [0.0, 0.005, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, -0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.right_z_from_my
    object: box
    end_effector: right_hand
    name: right_z_from_my
    transitions: [{to: box.left_x_from_py, cost: 0.191}, {to: box.table_face_py, cost: 0.382}]
    quality: 0.698
    approach:
      - {position: [0.0, -0.125, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
      - {position: [0.0, -0.005, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_top
    object: cylinder
    end_effector: left_hand
    name: left_top
    transitions: [{to: cylinder.table_upright, cost: 0.113}]
    quality: 0.599
    approach:
      - {position: [0.0, 0.0, 0.1416], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.0216], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0216], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_0_a0
    object: cylinder
    end_effector: left_hand
    name: left_side_0_a0
    transitions: [{to: cylinder.right_side_2_a1, cost: 0.446}, {to: cylinder.table_lying, cost: 0.418}]
    quality: 0.748
    approach:
      - {position: [-0.12, 0.0, -0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.018, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_1_a0
    object: cylinder
    end_effector: left_hand
    name: left_side_1_a0
    transitions: [{to: cylinder.table_lying, cost: 0.376}, {to: cylinder.table_upright, cost: 0.226}]
    quality: 0.898
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_1_a1
    object: cylinder
    end_effector: left_hand
    name: left_side_1_a1
    transitions: [{to: cylinder.table_upright, cost: 0.246}]
    quality: 0.823
    approach:
      - {position: [0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_2_a0
    object: cylinder
    end_effector: left_hand
    name: left_side_2_a0
    transitions: [{to: cylinder.table_lying, cost: 0.418}, {to: cylinder.table_upright, cost: 0.088}]
    quality: 0.748
    approach:
      - {position: [-0.12, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.018, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_2_a1
    object: cylinder
    end_effector: left_hand
    name: left_side_2_a1
    transitions: [{to: cylinder.right_side_0_a0, cost: 0.479}, {to: cylinder.table_upright, cost: 0.125}]
    quality: 0.623
    approach:
      - {position: [0.12, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
      - {position: [0.0, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, -0.018, 0.0], quaternion_wxyz: [0.5, -0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_top
    object: cylinder
    end_effector: right_hand
    name: right_top
    transitions: [{to: cylinder.table_upright, cost: 0.113}]
    quality: 0.599
    approach:
      - {position: [0.0, 0.0, 0.1416], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.0216], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0216], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_0_a0
    object: cylinder
    end_effector: right_hand
    name: right_side_0_a0
    transitions: [{to: cylinder.left_side_2_a1, cost: 0.479}, {to: cylinder.table_lying, cost: 0.418}, {to: cylinder.table_upright, cost: 0.448}]
    quality: 0.748
    approach:
      - {position: [-0.12, 0.0, -0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.018, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_1_a0
    object: cylinder
    end_effector: right_hand
    name: right_side_1_a0
    transitions: [{to: cylinder.table_lying, cost: 0.376}, {to: cylinder.table_upright, cost: 0.226}]
    quality: 0.898
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_1_a1
    object: cylinder
    end_effector: right_hand
    name: right_side_1_a1
    transitions: [{to: cylinder.table_upright, cost: 0.226}]
    quality: 0.898
    approach:
      - {position: [0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_2_a0
    object: cylinder
    end_effector: right_hand
    name: right_side_2_a0
    transitions: [{to: cylinder.table_lying, cost: 0.418}, {to: cylinder.table_upright, cost: 0.088}]
    quality: 0.748
    approach:
      - {position: [-0.12, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.018, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_2_a1
    object: cylinder
    end_effector: right_hand
    name: right_side_2_a1
    transitions: [{to: cylinder.left_side_0_a0, cost: 0.446}, {to: cylinder.table_upright, cost: 0.088}]
    quality: 0.748
    approach:
      - {position: [0.12, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
      - {position: [0.0, 0.0, 0.018], quaternion_wxyz: [0.5, 0.5, -0.5, -0.5]}
    object_in_end_effector: {position: [0.0, -0.018, 0.0], quaternion_wxyz: [0.5, -0.5, 0.5, 0.5]}
    hand: [0.0, 1.0]
  - id: box.table_face_mz
    object: box
    end_effector: table
    name: box.table_face_mz
    transitions: [{to: box.left_x_from_pz, cost: 0.4}, {to: box.left_y_from_pz, cost: 0.382}, {to: box.right_x_from_pz, cost: 0.382}, {to: box.right_y_from_pz, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: box.table_face_pz
    object: box
    end_effector: table
    name: box.table_face_pz
    transitions: [{to: box.left_x_from_mz, cost: 0.382}, {to: box.left_y_from_mz, cost: 0.382}, {to: box.right_x_from_mz, cost: 0.382}, {to: box.right_y_from_mz, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
  - id: box.table_face_mx
    object: box
    end_effector: table
    name: box.table_face_mx
    transitions: [{to: box.left_y_from_px, cost: 0.382}, {to: box.left_z_from_px, cost: 0.382}, {to: box.right_y_from_px, cost: 0.382}, {to: box.right_z_from_px, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
  - id: box.table_face_px
    object: box
    end_effector: table
    name: box.table_face_px
    transitions: [{to: box.left_y_from_mx, cost: 0.382}, {to: box.left_z_from_mx, cost: 0.382}, {to: box.right_y_from_mx, cost: 0.382}, {to: box.right_z_from_mx, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: box.table_face_my
    object: box
    end_effector: table
    name: box.table_face_my
    transitions: [{to: box.left_x_from_py, cost: 0.382}, {to: box.left_z_from_py, cost: 0.382}, {to: box.right_x_from_py, cost: 0.382}, {to: box.right_z_from_py, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
  - id: box.table_face_py
    object: box
    end_effector: table
    name: box.table_face_py
    transitions: [{to: box.left_x_from_my, cost: 0.382}, {to: box.left_z_from_my, cost: 0.382}, {to: box.right_x_from_my, cost: 0.382}, {to: box.right_z_from_my, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
  - id: cylinder.table_upright
    object: cylinder
    end_effector: table
    name: cylinder.table_upright
    transitions: [{to: cylinder.left_side_1_a0, cost: 0.226}, {to: cylinder.left_side_1_a1, cost: 0.246}, {to: cylinder.left_side_2_a0, cost: 0.088}, {to: cylinder.left_side_2_a1, cost: 0.125}, {to: cylinder.left_top, cost: 0.113}, {to: cylinder.right_side_0_a0, cost: 0.448}, {to: cylinder.right_side_1_a0, cost: 0.226}, {to: cylinder.right_side_1_a1, cost: 0.226}, {to: cylinder.right_side_2_a0, cost: 0.088}, {to: cylinder.right_side_2_a1, cost: 0.088}, {to: cylinder.right_top, cost: 0.113}]
    object_in_end_effector: {position: [0.0, 0.0, 0.06], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: cylinder.table_lying
    object: cylinder
    end_effector: table
    name: cylinder.table_lying
    transitions: [{to: cylinder.left_side_0_a0, cost: 0.418}, {to: cylinder.left_side_1_a0, cost: 0.376}, {to: cylinder.left_side_2_a0, cost: 0.418}, {to: cylinder.right_side_0_a0, cost: 0.418}, {to: cylinder.right_side_1_a0, cost: 0.376}, {to: cylinder.right_side_2_a0, cost: 0.418}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
derived:
  tool: "baton db derive"
  version: "0.1.0"
  scene: panda_pair
  seed: 0
  stages: [start, grasps, placements, workspaces, reachability, transitions]
  parameters:
    grasps.side_heights: 3
    grasps.side_band: 0.3
    grasps.angles: 2
    grasps.symmetric: 1
    grasps.pregrasp: 0.12
    grasps.width_margin: 0.005
    workspaces.cell: 0.08
    workspaces.height: 0.6
    workspaces.rotations: 4
    workspaces.min_cells: 3
    reachability.positions: 6
    reachability.rotations: 2
    reachability.threshold: 0.5
    reachability.margin: 0.01
    handoffs.samples: 3
    handoffs.rotations: 6
    ik.probe_seeds: 2
    ik.seeds: 4
    ik.max_iterations: 40
  capability:
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: middle, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: left, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: middle, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: left, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_pz, workspace: left, placement: box.table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: middle, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: left, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: middle, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: left, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_pz, workspace: left, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_px, workspace: middle, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_px, workspace: left, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_mx, workspace: middle, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_mx, workspace: left, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_py, workspace: middle, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_py, workspace: left, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_my, workspace: middle, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_z_from_my, workspace: left, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: left, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: right, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: left, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: right, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_pz, workspace: left, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_pz, workspace: right, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_mz, workspace: right, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: left, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: right, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: left, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: right, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_pz, workspace: left, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_pz, workspace: right, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mz, workspace: right, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_px, workspace: left, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_px, workspace: right, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_mx, workspace: left, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_mx, workspace: right, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_py, workspace: left, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_py, workspace: right, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_my, workspace: left, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_z_from_my, workspace: right, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_top, workspace: middle, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_top, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a0, workspace: middle, placement: cylinder.table_upright, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a0, workspace: left, placement: cylinder.table_upright, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a0, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a1, workspace: middle, placement: cylinder.table_upright, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0_a1, workspace: left, placement: cylinder.table_upright, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a0, workspace: middle, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a0, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a0, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a1, workspace: middle, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1_a1, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a0, workspace: middle, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a0, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a0, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a1, workspace: middle, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2_a1, workspace: left, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_top, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_top, workspace: right, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a0, workspace: left, placement: cylinder.table_upright, fraction: 0.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a0, workspace: right, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a0, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a1, workspace: left, placement: cylinder.table_upright, fraction: 0.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0_a1, workspace: right, placement: cylinder.table_upright, fraction: 0.167, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a0, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a0, workspace: right, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a0, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a1, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1_a1, workspace: right, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a0, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a0, workspace: right, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a0, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a1, workspace: left, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2_a1, workspace: right, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
