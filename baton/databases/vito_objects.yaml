format: baton-db/1
name: vito_objects
description: "Derived by baton db derive from scene 'vito_objects' (objects: box, cylinder, sphere)."
objects:
  - id: box
    name: Box
    shape: {type: box, size: [0.05, 0.05, 0.15]}
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.035, height: 0.2}
  - id: sphere
    name: Sphere
    shape: {type: sphere, radius: 0.04}
end_effectors:
  - id: left_hand
    name: "Left Hand"
    movable: true
    workspaces: [middle, left]
  - id: right_hand
    name: "Right Hand"
    movable: true
    workspaces: [middle, right]
  - id: table
    name: Table
    movable: false
    workspaces: [middle, right, left]
workspaces:
  - id: middle
    name: Middle
    adjacent: [right, left]
    polygon: [[0.28, -0.16], [0.36, -0.16], [0.36, -0.24], [0.44, -0.24], [0.44, -0.16], [0.6, -0.16], [0.6, -0.08], [0.68, -0.08], [0.68, 0.08], [0.6, 0.08], [0.6, 0.16], [0.52, 0.16], [0.52, 0.24], [0.36, 0.24], [0.36, 0.16], [0.28, 0.16]]
    z: [0.7, 1.3]
  - id: right
    name: Right
    adjacent: [middle, left]
    polygon: [[0.44, -0.64], [0.84, -0.64], [0.84, -0.16], [0.76, -0.16], [0.76, 0.0], [0.68, 0.0], [0.68, -0.08], [0.6, -0.08], [0.6, -0.16], [0.44, -0.16], [0.44, -0.4], [0.52, -0.4], [0.52, -0.48], [0.44, -0.48]]
    z: [0.7, 1.3]
  - id: left
    name: Left
    adjacent: [middle, right]
    polygon: [[0.44, 0.24], [0.52, 0.24], [0.52, 0.16], [0.6, 0.16], [0.6, 0.08], [0.68, 0.08], [0.68, 0.0], [0.76, 0.0], [0.76, 0.16], [0.84, 0.16], [0.84, 0.64], [0.44, 0.64]]
    z: [0.7, 1.3]
grasps:
  - id: box.left_x_from_py
    object: box
    end_effector: left_hand
    name: left_x_from_py
    transitions: [{to: box.right_x_from_pz, cost: 0.555}, {to: box.table_face_my, cost: 0.382}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, 0.13, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.01, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_my
    object: box
    end_effector: left_hand
    name: left_x_from_my
    transitions: [{to: box.right_x_from_pz, cost: 0.555}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_py, cost: 0.382}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, -0.13, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.01, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_pz
    object: box
    end_effector: left_hand
    name: left_x_from_pz
    transitions: [{to: box.right_x_from_my, cost: 0.555}, {to: box.right_x_from_py, cost: 0.555}, {to: box.table_face_mz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, 0.16], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_x_from_mz
    object: box
    end_effector: left_hand
    name: left_x_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, -0.16], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.04], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_px
    object: box
    end_effector: left_hand
    name: left_y_from_px
    transitions: [{to: box.right_y_from_pz, cost: 0.555}, {to: box.table_face_mx, cost: 0.382}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.13, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.01, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_mx
    object: box
    end_effector: left_hand
    name: left_y_from_mx
    transitions: [{to: box.right_y_from_pz, cost: 0.555}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_px, cost: 0.382}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [-0.13, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.01, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_pz
    object: box
    end_effector: left_hand
    name: left_y_from_pz
    transitions: [{to: box.right_y_from_mx, cost: 0.568}, {to: box.right_y_from_px, cost: 0.568}, {to: box.table_face_mz, cost: 0.139}]
    quality: 0.52
    approach:
      - {position: [0.0, 0.0, 0.16], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.left_y_from_mz
    object: box
    end_effector: left_hand
    name: left_y_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, -0.16], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.04], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_py
    object: box
    end_effector: right_hand
    name: right_x_from_py
    transitions: [{to: box.table_face_my, cost: 0.382}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, 0.13, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.01, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_my
    object: box
    end_effector: right_hand
    name: right_x_from_my
    transitions: [{to: box.left_x_from_pz, cost: 0.555}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_py, cost: 0.382}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, -0.13, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.01, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_pz
    object: box
    end_effector: right_hand
    name: right_x_from_pz
    transitions: [{to: box.left_x_from_my, cost: 0.555}, {to: box.left_x_from_py, cost: 0.555}, {to: box.table_face_mz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, 0.16], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_x_from_mz
    object: box
    end_effector: right_hand
    name: right_x_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, -0.16], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.04], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_px
    object: box
    end_effector: right_hand
    name: right_y_from_px
    transitions: [{to: box.left_y_from_pz, cost: 0.568}, {to: box.table_face_mx, cost: 0.382}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.13, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.01, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_mx
    object: box
    end_effector: right_hand
    name: right_y_from_mx
    transitions: [{to: box.left_y_from_pz, cost: 0.568}, {to: box.table_face_mz, cost: 0.082}, {to: box.table_face_px, cost: 0.382}, {to: box.table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [-0.13, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.01, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_pz
    object: box
    end_effector: right_hand
    name: right_y_from_pz
    transitions: [{to: box.left_y_from_mx, cost: 0.555}, {to: box.left_y_from_px, cost: 0.555}, {to: box.table_face_mz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, 0.16], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.right_y_from_mz
    object: box
    end_effector: right_hand
    name: right_y_from_mz
    transitions: [{to: box.table_face_pz, cost: 0.124}]
    quality: 0.567
    approach:
      - {position: [0.0, 0.0, -0.16], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.04], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: cylinder.left_top
    object: cylinder
    end_effector: left_hand
    name: left_top
    transitions: [{to: cylinder.right_side_0, cost: 0.2}, {to: cylinder.right_side_1, cost: 0.421}, {to: cylinder.table_upright, cost: 0.153}]
    quality: 0.481
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_0
    object: cylinder
    end_effector: left_hand
    name: left_side_0
    transitions: [{to: cylinder.right_top, cost: 0.186}, {to: cylinder.table_lying, cost: 0.367}, {to: cylinder.table_upright, cost: 0.117}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_1
    object: cylinder
    end_effector: left_hand
    name: left_side_1
    transitions: [{to: cylinder.right_top, cost: 0.406}, {to: cylinder.table_lying, cost: 0.326}, {to: cylinder.table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.left_side_2
    object: cylinder
    end_effector: left_hand
    name: left_side_2
    transitions: [{to: cylinder.table_lying, cost: 0.367}, {to: cylinder.table_upright, cost: 0.067}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_top
    object: cylinder
    end_effector: right_hand
    name: right_top
    transitions: [{to: cylinder.left_side_0, cost: 0.186}, {to: cylinder.left_side_1, cost: 0.406}, {to: cylinder.table_upright, cost: 0.138}]
    quality: 0.525
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_0
    object: cylinder
    end_effector: right_hand
    name: right_side_0
    transitions: [{to: cylinder.left_top, cost: 0.2}, {to: cylinder.table_lying, cost: 0.367}, {to: cylinder.table_upright, cost: 0.117}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_1
    object: cylinder
    end_effector: right_hand
    name: right_side_1
    transitions: [{to: cylinder.left_top, cost: 0.421}, {to: cylinder.table_lying, cost: 0.326}, {to: cylinder.table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.right_side_2
    object: cylinder
    end_effector: right_hand
    name: right_side_2
    transitions: [{to: cylinder.table_lying, cost: 0.367}, {to: cylinder.table_upright, cost: 0.067}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: sphere.left_top
    object: sphere
    end_effector: left_hand
    name: left_top
    transitions: [{to: sphere.table_resting, cost: 0.253}]
    quality: 0.8
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: sphere.right_top
    object: sphere
    end_effector: right_hand
    name: right_top
    transitions: [{to: sphere.table_resting, cost: 0.253}]
    quality: 0.8
    approach:
      - {position: [0.0, 0.0, 0.125], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.005], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.table_face_mz
    object: box
    end_effector: table
    name: box.table_face_mz
    transitions: [{to: box.left_x_from_my, cost: 0.082}, {to: box.left_x_from_py, cost: 0.082}, {to: box.left_x_from_pz, cost: 0.124}, {to: box.left_y_from_mx, cost: 0.082}, {to: box.left_y_from_px, cost: 0.082}, {to: box.left_y_from_pz, cost: 0.139}, {to: box.right_x_from_my, cost: 0.082}, {to: box.right_x_from_py, cost: 0.082}, {to: box.right_x_from_pz, cost: 0.124}, {to: box.right_y_from_mx, cost: 0.082}, {to: box.right_y_from_px, cost: 0.082}, {to: box.right_y_from_pz, cost: 0.124}]
    object_in_end_effector: {position: [0.0, 0.0, 0.075], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: box.table_face_pz
    object: box
    end_effector: table
    name: box.table_face_pz
    transitions: [{to: box.left_x_from_my, cost: 0.082}, {to: box.left_x_from_mz, cost: 0.124}, {to: box.left_x_from_py, cost: 0.082}, {to: box.left_y_from_mx, cost: 0.082}, {to: box.left_y_from_mz, cost: 0.124}, {to: box.left_y_from_px, cost: 0.082}, {to: box.right_x_from_my, cost: 0.082}, {to: box.right_x_from_mz, cost: 0.124}, {to: box.right_x_from_py, cost: 0.082}, {to: box.right_y_from_mx, cost: 0.082}, {to: box.right_y_from_mz, cost: 0.124}, {to: box.right_y_from_px, cost: 0.082}]
    object_in_end_effector: {position: [0.0, 0.0, 0.075], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
  - id: box.table_face_mx
    object: box
    end_effector: table
    name: box.table_face_mx
    transitions: [{to: box.left_y_from_px, cost: 0.382}, {to: box.right_y_from_px, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
  - id: box.table_face_px
    object: box
    end_effector: table
    name: box.table_face_px
    transitions: [{to: box.left_y_from_mx, cost: 0.382}, {to: box.right_y_from_mx, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: box.table_face_my
    object: box
    end_effector: table
    name: box.table_face_my
    transitions: [{to: box.left_x_from_py, cost: 0.382}, {to: box.right_x_from_py, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
  - id: box.table_face_py
    object: box
    end_effector: table
    name: box.table_face_py
    transitions: [{to: box.left_x_from_my, cost: 0.382}, {to: box.right_x_from_my, cost: 0.382}]
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
  - id: cylinder.table_upright
    object: cylinder
    end_effector: table
    name: cylinder.table_upright
    transitions: [{to: cylinder.left_side_0, cost: 0.117}, {to: cylinder.left_side_1, cost: 0.026}, {to: cylinder.left_side_2, cost: 0.067}, {to: cylinder.left_top, cost: 0.153}, {to: cylinder.right_side_0, cost: 0.117}, {to: cylinder.right_side_1, cost: 0.026}, {to: cylinder.right_side_2, cost: 0.067}, {to: cylinder.right_top, cost: 0.138}]
    object_in_end_effector: {position: [0.0, 0.0, 0.1], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: cylinder.table_lying
    object: cylinder
    end_effector: table
    name: cylinder.table_lying
    transitions: [{to: cylinder.left_side_0, cost: 0.367}, {to: cylinder.left_side_1, cost: 0.326}, {to: cylinder.left_side_2, cost: 0.367}, {to: cylinder.right_side_0, cost: 0.367}, {to: cylinder.right_side_1, cost: 0.326}, {to: cylinder.right_side_2, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: sphere.table_resting
    object: sphere
    end_effector: table
    name: sphere.table_resting
    transitions: [{to: sphere.left_top, cost: 0.253}, {to: sphere.right_top, cost: 0.253}]
    object_in_end_effector: {position: [0.0, 0.0, 0.04], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
derived:
  tool: "baton db derive"
  version: "0.1.0"
  scene: vito_objects
  seed: 0
  stages: [start, grasps, placements, workspaces, reachability, transitions]
  parameters:
    grasps.side_heights: 3
    grasps.side_band: 0.3
    grasps.angles: 1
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
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: left, placement: box.table_face_mz, fraction: 0.5, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: left, placement: box.table_face_pz, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: middle, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_py, workspace: left, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: middle, placement: box.table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: left, placement: box.table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: middle, placement: box.table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: left, placement: box.table_face_pz, fraction: 0.333, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: middle, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_my, workspace: left, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_pz, workspace: left, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_x_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: middle, placement: box.table_face_mz, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: left, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: middle, placement: box.table_face_pz, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: left, placement: box.table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: middle, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_px, workspace: left, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: middle, placement: box.table_face_mz, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: left, placement: box.table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: middle, placement: box.table_face_pz, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: left, placement: box.table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: middle, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mx, workspace: left, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_pz, workspace: left, placement: box.table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: box.left_y_from_mz, workspace: left, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: right, placement: box.table_face_mz, fraction: 0.333, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: right, placement: box.table_face_pz, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: middle, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_py, workspace: right, placement: box.table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: right, placement: box.table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: right, placement: box.table_face_pz, fraction: 0.5, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: middle, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_my, workspace: right, placement: box.table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_pz, workspace: right, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_x_from_mz, workspace: right, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: middle, placement: box.table_face_mz, fraction: 0.167, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: right, placement: box.table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: middle, placement: box.table_face_pz, fraction: 0.167, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: right, placement: box.table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: middle, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_px, workspace: right, placement: box.table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: middle, placement: box.table_face_mz, fraction: 0.167, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: right, placement: box.table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: middle, placement: box.table_face_pz, fraction: 0.333, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: right, placement: box.table_face_pz, fraction: 0.5, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: middle, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mx, workspace: right, placement: box.table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_pz, workspace: middle, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_pz, workspace: right, placement: box.table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mz, workspace: middle, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: box.right_y_from_mz, workspace: right, placement: box.table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_top, workspace: middle, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_top, workspace: left, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0, workspace: middle, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0, workspace: left, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_0, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1, workspace: middle, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1, workspace: left, placement: cylinder.table_upright, fraction: 0.833, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_1, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2, workspace: middle, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2, workspace: left, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: cylinder.left_side_2, workspace: left, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_top, workspace: middle, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_top, workspace: right, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0, workspace: middle, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0, workspace: right, placement: cylinder.table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_0, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1, workspace: middle, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1, workspace: right, placement: cylinder.table_upright, fraction: 0.333, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_1, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2, workspace: middle, placement: cylinder.table_upright, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2, workspace: right, placement: cylinder.table_upright, fraction: 0.5, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2, workspace: middle, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: cylinder.right_side_2, workspace: right, placement: cylinder.table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: sphere.left_top, workspace: middle, placement: sphere.table_resting, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: sphere.left_top, workspace: left, placement: sphere.table_resting, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: sphere.left_side, workspace: middle, placement: sphere.table_resting, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: sphere.left_side, workspace: left, placement: sphere.table_resting, fraction: 0.0, samples: 6}
    - {end_effector: right_hand, grasp: sphere.right_top, workspace: middle, placement: sphere.table_resting, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: sphere.right_top, workspace: right, placement: sphere.table_resting, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: sphere.right_side, workspace: middle, placement: sphere.table_resting, fraction: 0.0, samples: 6}
    - {end_effector: right_hand, grasp: sphere.right_side, workspace: right, placement: sphere.table_resting, fraction: 0.0, samples: 6}
