format: baton-db/1
name: mixed
description: "Derived by baton db derive from scene 'mixed' (objects: box, cylinder)."
objects:
  - id: box
    name: Box
    shape: {type: box, size: [0.04, 0.06, 0.1]}
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.03, height: 0.1}
end_effectors:
  - id: arm_a
    name: "Arm A"
    movable: true
    workspaces: [main_table_right, main_table_middle]
  - id: arm_b
    name: "Arm B"
    movable: true
    workspaces: [main_table_middle, main_table_left, side_table_middle]
  - id: main_table
    name: "Main Table"
    movable: false
    workspaces: [main_table_right, main_table_middle, main_table_left]
  - id: side_table
    name: "Side Table"
    movable: false
    workspaces: [side_table_middle]
workspaces:
  - id: main_table_right
    name: "Main Table Right"
    adjacent: [main_table_middle]
    polygon: [[0.6968, -0.5011], [0.8354, -0.4211], [0.7954, -0.3518], [0.8646, -0.3118], [0.7446, -0.1039], [0.5368, -0.2239]]
    z: [0.7, 1.3]
  - id: main_table_middle
    name: "Main Table Middle"
    adjacent: [main_table_right, main_table_left]
    polygon: [[0.5368, -0.2239], [0.7446, -0.1039], [0.7046, -0.0346], [0.7739, 0.0054], [0.6939, 0.1439], [0.6246, 0.1039], [0.5046, 0.3118], [0.4354, 0.2718], [0.3954, 0.3411], [0.2568, 0.2611]]
    z: [0.7, 1.3]
  - id: main_table_left
    name: "Main Table Left"
    adjacent: [main_table_middle, side_table_middle]
    polygon: [[0.4354, 0.2718], [0.5046, 0.3118], [0.6246, 0.1039], [0.6939, 0.1439], [0.7739, 0.0054], [0.8432, 0.0454], [0.6032, 0.4611], [0.3954, 0.3411]]
    z: [0.7, 1.3]
  - id: side_table_middle
    name: "Side Table Middle"
    adjacent: [main_table_left]
    polygon: [[0.0962, 0.8783], [0.3217, 0.7962], [0.4038, 1.0217], [0.1783, 1.1038]]
    z: [0.8, 1.4]
grasps:
  - id: box.arm_a_x_from_py
    object: box
    end_effector: arm_a
    name: arm_a_x_from_py
    transitions: [{to: box.arm_b_y_from_pz, cost: 0.637}, {to: box.main_table_face_my, cost: 0.365}, {to: box.main_table_face_mz, cost: 0.395}, {to: box.main_table_face_pz, cost: 0.395}]
    quality: 0.371
    approach:
      - {position: [0.0, 0.124, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.004, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.004], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_a_x_from_my
    object: box
    end_effector: arm_a
    name: arm_a_x_from_my
    transitions: [{to: box.arm_b_y_from_pz, cost: 0.637}, {to: box.main_table_face_mz, cost: 0.395}, {to: box.main_table_face_py, cost: 0.365}, {to: box.main_table_face_pz, cost: 0.395}]
    quality: 0.371
    approach:
      - {position: [0.0, -0.124, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.004, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.004], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_a_x_from_pz
    object: box
    end_effector: arm_a
    name: arm_a_x_from_pz
    transitions: [{to: box.arm_b_x_from_my, cost: 0.676}, {to: box.arm_b_x_from_py, cost: 0.676}, {to: box.main_table_face_mz, cost: 0.246}]
    quality: 0.258
    approach:
      - {position: [0.0, 0.0, 0.144], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_a_x_from_mz
    object: box
    end_effector: arm_a
    name: arm_a_x_from_mz
    transitions: [{to: box.main_table_face_pz, cost: 0.235}]
    quality: 0.281
    approach:
      - {position: [0.0, 0.0, -0.144], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.024], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.024], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_a_y_from_px
    object: box
    end_effector: arm_a
    name: arm_a_y_from_px
    transitions: [{to: box.main_table_face_mx, cost: 0.372}, {to: box.main_table_face_mz, cost: 0.272}, {to: box.main_table_face_pz, cost: 0.272}]
    quality: 0.733
    approach:
      - {position: [0.121, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.001, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.001], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.arm_a_y_from_mx
    object: box
    end_effector: arm_a
    name: arm_a_y_from_mx
    transitions: [{to: box.main_table_face_mz, cost: 0.272}, {to: box.main_table_face_px, cost: 0.372}, {to: box.main_table_face_pz, cost: 0.272}]
    quality: 0.733
    approach:
      - {position: [-0.121, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.001, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.001], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.arm_a_y_from_pz
    object: box
    end_effector: arm_a
    name: arm_a_y_from_pz
    transitions: [{to: box.arm_b_y_from_mx, cost: 0.529}, {to: box.arm_b_y_from_px, cost: 0.529}, {to: box.main_table_face_mz, cost: 0.107}]
    quality: 0.618
    approach:
      - {position: [0.0, 0.0, 0.144], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_a_y_from_mz
    object: box
    end_effector: arm_a
    name: arm_a_y_from_mz
    transitions: [{to: box.main_table_face_pz, cost: 0.107}]
    quality: 0.618
    approach:
      - {position: [0.0, 0.0, -0.144], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.024], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: box.arm_b_x_from_py
    object: box
    end_effector: arm_b
    name: arm_b_x_from_py
    transitions: [{to: box.main_table_face_my, cost: 0.418}, {to: box.main_table_face_mz, cost: 0.368}, {to: box.main_table_face_pz, cost: 0.368}, {to: box.side_table_face_my, cost: 0.418}, {to: box.side_table_face_mz, cost: 0.368}, {to: box.side_table_face_pz, cost: 0.368}]
    quality: 0.583
    approach:
      - {position: [0.0, 0.135, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, 0.015, 0.0], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.015], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_b_x_from_my
    object: box
    end_effector: arm_b
    name: arm_b_x_from_my
    transitions: [{to: box.arm_a_x_from_pz, cost: 0.676}, {to: box.main_table_face_mz, cost: 0.368}, {to: box.main_table_face_py, cost: 0.418}, {to: box.main_table_face_pz, cost: 0.368}, {to: box.side_table_face_mz, cost: 0.368}, {to: box.side_table_face_py, cost: 0.418}, {to: box.side_table_face_pz, cost: 0.368}]
    quality: 0.583
    approach:
      - {position: [0.0, -0.135, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
      - {position: [0.0, -0.015, 0.0], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.015], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_b_x_from_pz
    object: box
    end_effector: arm_b
    name: arm_b_x_from_pz
    transitions: [{to: box.main_table_face_mz, cost: 0.165}, {to: box.side_table_face_mz, cost: 0.165}]
    quality: 0.45
    approach:
      - {position: [0.0, 0.0, 0.155], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_b_x_from_mz
    object: box
    end_effector: arm_b
    name: arm_b_x_from_mz
    transitions: [{to: box.main_table_face_pz, cost: 0.165}, {to: box.side_table_face_pz, cost: 0.165}]
    quality: 0.45
    approach:
      - {position: [0.0, 0.0, -0.155], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, -0.035], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_b_y_from_px
    object: box
    end_effector: arm_b
    name: arm_b_y_from_px
    transitions: [{to: box.arm_a_y_from_pz, cost: 0.529}, {to: box.main_table_face_mx, cost: 0.367}, {to: box.main_table_face_mz, cost: 0.317}, {to: box.main_table_face_pz, cost: 0.317}, {to: box.side_table_face_mx, cost: 0.367}, {to: box.side_table_face_mz, cost: 0.317}, {to: box.side_table_face_pz, cost: 0.317}]
    quality: 0.75
    approach:
      - {position: [0.145, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
      - {position: [0.025, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.5, 0.5, 0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.arm_b_y_from_mx
    object: box
    end_effector: arm_b
    name: arm_b_y_from_mx
    transitions: [{to: box.arm_a_y_from_pz, cost: 0.529}, {to: box.main_table_face_mz, cost: 0.317}, {to: box.main_table_face_px, cost: 0.367}, {to: box.main_table_face_pz, cost: 0.317}, {to: box.side_table_face_mz, cost: 0.317}, {to: box.side_table_face_px, cost: 0.367}, {to: box.side_table_face_pz, cost: 0.317}]
    quality: 0.75
    approach:
      - {position: [-0.145, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.025, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.025], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.arm_b_y_from_pz
    object: box
    end_effector: arm_b
    name: arm_b_y_from_pz
    transitions: [{to: box.arm_a_x_from_my, cost: 0.637}, {to: box.arm_a_x_from_py, cost: 0.637}, {to: box.main_table_face_mz, cost: 0.082}, {to: box.side_table_face_mz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, 0.0, 0.155], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
      - {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 0.7071067811865475, 0.7071067811865475, 0.0]}
    hand: [0.0, 1.0]
  - id: box.arm_b_y_from_mz
    object: box
    end_effector: arm_b
    name: arm_b_y_from_mz
    transitions: [{to: box.main_table_face_pz, cost: 0.082}, {to: box.side_table_face_pz, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, 0.0, -0.155], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
      - {position: [0.0, 0.0, -0.035], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, 0.7071067811865475]}
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.7071067811865475, 0.0, 0.0, -0.7071067811865475]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_a_top
    object: cylinder
    end_effector: arm_a
    name: arm_a_top
    transitions: [{to: cylinder.arm_b_side_0, cost: 0.508}, {to: cylinder.main_table_upright, cost: 0.107}]
    quality: 0.618
    approach:
      - {position: [0.0, 0.0, 0.144], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.024], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_a_side_0
    object: cylinder
    end_effector: arm_a
    name: arm_a_side_0
    transitions: [{to: cylinder.arm_b_top, cost: 0.393}, {to: cylinder.main_table_lying, cost: 0.214}, {to: cylinder.main_table_upright, cost: 0.394}]
    quality: 0.833
    approach:
      - {position: [-0.124, 0.0, -0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.004, 0.0, -0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.015, 0.004], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_a_side_1
    object: cylinder
    end_effector: arm_a
    name: arm_a_side_1
    transitions: [{to: cylinder.arm_b_top, cost: 0.477}, {to: cylinder.main_table_lying, cost: 0.174}, {to: cylinder.main_table_upright, cost: 0.204}]
    quality: 0.983
    approach:
      - {position: [-0.124, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.004, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.004], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_a_side_2
    object: cylinder
    end_effector: arm_a
    name: arm_a_side_2
    transitions: [{to: cylinder.main_table_lying, cost: 0.214}, {to: cylinder.main_table_upright, cost: 0.094}]
    quality: 0.833
    approach:
      - {position: [-0.124, 0.0, 0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.004, 0.0, 0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.015, 0.004], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_b_top
    object: cylinder
    end_effector: arm_b
    name: arm_b_top
    transitions: [{to: cylinder.arm_a_side_0, cost: 0.393}, {to: cylinder.arm_a_side_1, cost: 0.477}, {to: cylinder.main_table_upright, cost: 0.082}, {to: cylinder.side_table_upright, cost: 0.082}]
    quality: 0.7
    approach:
      - {position: [0.0, 0.0, 0.155], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_b_side_0
    object: cylinder
    end_effector: arm_b
    name: arm_b_side_0
    transitions: [{to: cylinder.arm_a_top, cost: 0.508}, {to: cylinder.main_table_lying, cost: 0.389}, {to: cylinder.main_table_upright, cost: 0.439}, {to: cylinder.side_table_lying, cost: 0.389}, {to: cylinder.side_table_upright, cost: 0.439}]
    quality: 0.85
    approach:
      - {position: [-0.13, 0.0, -0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.01, 0.0, -0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.015, 0.01], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_b_side_1
    object: cylinder
    end_effector: arm_b
    name: arm_b_side_1
    transitions: [{to: cylinder.main_table_lying, cost: 0.35}, {to: cylinder.main_table_upright, cost: 0.25}, {to: cylinder.side_table_lying, cost: 0.35}, {to: cylinder.side_table_upright, cost: 0.25}]
    quality: 1.0
    approach:
      - {position: [-0.13, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.01, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.01], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: cylinder.arm_b_side_2
    object: cylinder
    end_effector: arm_b
    name: arm_b_side_2
    transitions: [{to: cylinder.main_table_lying, cost: 0.389}, {to: cylinder.main_table_upright, cost: 0.139}, {to: cylinder.side_table_lying, cost: 0.389}, {to: cylinder.side_table_upright, cost: 0.139}]
    quality: 0.85
    approach:
      - {position: [-0.13, 0.0, 0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [-0.01, 0.0, 0.015], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.015, 0.01], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: box.main_table_face_mz
    object: box
    end_effector: main_table
    name: box.main_table_face_mz
    transitions: [{to: box.arm_a_x_from_my, cost: 0.395}, {to: box.arm_a_x_from_py, cost: 0.395}, {to: box.arm_a_x_from_pz, cost: 0.246}, {to: box.arm_a_y_from_mx, cost: 0.272}, {to: box.arm_a_y_from_px, cost: 0.272}, {to: box.arm_a_y_from_pz, cost: 0.107}, {to: box.arm_b_x_from_my, cost: 0.368}, {to: box.arm_b_x_from_py, cost: 0.368}, {to: box.arm_b_x_from_pz, cost: 0.165}, {to: box.arm_b_y_from_mx, cost: 0.317}, {to: box.arm_b_y_from_px, cost: 0.317}, {to: box.arm_b_y_from_pz, cost: 0.082}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: box.main_table_face_pz
    object: box
    end_effector: main_table
    name: box.main_table_face_pz
    transitions: [{to: box.arm_a_x_from_my, cost: 0.395}, {to: box.arm_a_x_from_mz, cost: 0.235}, {to: box.arm_a_x_from_py, cost: 0.395}, {to: box.arm_a_y_from_mx, cost: 0.272}, {to: box.arm_a_y_from_mz, cost: 0.107}, {to: box.arm_a_y_from_px, cost: 0.272}, {to: box.arm_b_x_from_my, cost: 0.368}, {to: box.arm_b_x_from_mz, cost: 0.165}, {to: box.arm_b_x_from_py, cost: 0.368}, {to: box.arm_b_y_from_mx, cost: 0.317}, {to: box.arm_b_y_from_mz, cost: 0.082}, {to: box.arm_b_y_from_px, cost: 0.317}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
  - id: box.main_table_face_mx
    object: box
    end_effector: main_table
    name: box.main_table_face_mx
    transitions: [{to: box.arm_a_y_from_px, cost: 0.372}, {to: box.arm_b_y_from_px, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.02], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
  - id: box.main_table_face_px
    object: box
    end_effector: main_table
    name: box.main_table_face_px
    transitions: [{to: box.arm_a_y_from_mx, cost: 0.372}, {to: box.arm_b_y_from_mx, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.02], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: box.main_table_face_my
    object: box
    end_effector: main_table
    name: box.main_table_face_my
    transitions: [{to: box.arm_a_x_from_py, cost: 0.365}, {to: box.arm_b_x_from_py, cost: 0.418}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
  - id: box.main_table_face_py
    object: box
    end_effector: main_table
    name: box.main_table_face_py
    transitions: [{to: box.arm_a_x_from_my, cost: 0.365}, {to: box.arm_b_x_from_my, cost: 0.418}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
  - id: box.side_table_face_mz
    object: box
    end_effector: side_table
    name: box.side_table_face_mz
    transitions: [{to: box.arm_b_x_from_my, cost: 0.368}, {to: box.arm_b_x_from_py, cost: 0.368}, {to: box.arm_b_x_from_pz, cost: 0.165}, {to: box.arm_b_y_from_mx, cost: 0.317}, {to: box.arm_b_y_from_px, cost: 0.317}, {to: box.arm_b_y_from_pz, cost: 0.082}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: box.side_table_face_pz
    object: box
    end_effector: side_table
    name: box.side_table_face_pz
    transitions: [{to: box.arm_b_x_from_my, cost: 0.368}, {to: box.arm_b_x_from_mz, cost: 0.165}, {to: box.arm_b_x_from_py, cost: 0.368}, {to: box.arm_b_y_from_mx, cost: 0.317}, {to: box.arm_b_y_from_mz, cost: 0.082}, {to: box.arm_b_y_from_px, cost: 0.317}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
  - id: box.side_table_face_mx
    object: box
    end_effector: side_table
    name: box.side_table_face_mx
    transitions: [{to: box.arm_b_y_from_px, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.02], quaternion_wxyz: [0.7071067811865475, 0.0, -0.7071067811865475, 0.0]}
  - id: box.side_table_face_px
    object: box
    end_effector: side_table
    name: box.side_table_face_px
    transitions: [{to: box.arm_b_y_from_mx, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.02], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: box.side_table_face_my
    object: box
    end_effector: side_table
    name: box.side_table_face_my
    transitions: [{to: box.arm_b_x_from_py, cost: 0.418}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, 0.7071067811865475, 0.0, 0.0]}
  - id: box.side_table_face_py
    object: box
    end_effector: side_table
    name: box.side_table_face_py
    transitions: [{to: box.arm_b_x_from_my, cost: 0.418}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, -0.7071067811865475, 0.0, 0.0]}
  - id: cylinder.main_table_upright
    object: cylinder
    end_effector: main_table
    name: cylinder.main_table_upright
    transitions: [{to: cylinder.arm_a_side_0, cost: 0.394}, {to: cylinder.arm_a_side_1, cost: 0.204}, {to: cylinder.arm_a_side_2, cost: 0.094}, {to: cylinder.arm_a_top, cost: 0.107}, {to: cylinder.arm_b_side_0, cost: 0.439}, {to: cylinder.arm_b_side_1, cost: 0.25}, {to: cylinder.arm_b_side_2, cost: 0.139}, {to: cylinder.arm_b_top, cost: 0.082}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: cylinder.main_table_lying
    object: cylinder
    end_effector: main_table
    name: cylinder.main_table_lying
    transitions: [{to: cylinder.arm_a_side_0, cost: 0.214}, {to: cylinder.arm_a_side_1, cost: 0.174}, {to: cylinder.arm_a_side_2, cost: 0.214}, {to: cylinder.arm_b_side_0, cost: 0.389}, {to: cylinder.arm_b_side_1, cost: 0.35}, {to: cylinder.arm_b_side_2, cost: 0.389}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
  - id: cylinder.side_table_upright
    object: cylinder
    end_effector: side_table
    name: cylinder.side_table_upright
    transitions: [{to: cylinder.arm_b_side_0, cost: 0.439}, {to: cylinder.arm_b_side_1, cost: 0.25}, {to: cylinder.arm_b_side_2, cost: 0.139}, {to: cylinder.arm_b_top, cost: 0.082}]
    object_in_end_effector: {position: [0.0, 0.0, 0.05], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: cylinder.side_table_lying
    object: cylinder
    end_effector: side_table
    name: cylinder.side_table_lying
    transitions: [{to: cylinder.arm_b_side_0, cost: 0.389}, {to: cylinder.arm_b_side_1, cost: 0.35}, {to: cylinder.arm_b_side_2, cost: 0.389}]
    object_in_end_effector: {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
derived:
  tool: "baton db derive"
  version: "0.1.0"
  scene: mixed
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
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_right, placement: box.main_table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: main_table_middle, placement: box.main_table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_py, workspace: side_table_middle, placement: box.side_table_face_my, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_right, placement: box.main_table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: main_table_middle, placement: box.main_table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_my, workspace: side_table_middle, placement: box.side_table_face_py, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: main_table_right, placement: box.main_table_face_my, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: main_table_middle, placement: box.main_table_face_my, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_pz, workspace: side_table_middle, placement: box.side_table_face_my, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: main_table_right, placement: box.main_table_face_py, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: main_table_middle, placement: box.main_table_face_py, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_x_from_mz, workspace: side_table_middle, placement: box.side_table_face_py, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 0.667, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_right, placement: box.main_table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: main_table_middle, placement: box.main_table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_px, workspace: side_table_middle, placement: box.side_table_face_mx, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.667, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_right, placement: box.main_table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_px, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_pz, workspace: main_table_right, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_pz, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_pz, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mz, workspace: main_table_right, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mz, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: box.arm_a_y_from_mz, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 0.5, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_middle, placement: box.main_table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: main_table_left, placement: box.main_table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 0.5, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_py, workspace: side_table_middle, placement: box.side_table_face_my, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.5, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_middle, placement: box.main_table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: main_table_left, placement: box.main_table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_my, workspace: side_table_middle, placement: box.side_table_face_py, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_pz, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_pz, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_pz, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_mz, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_mz, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_x_from_mz, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_middle, placement: box.main_table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: main_table_left, placement: box.main_table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_px, workspace: side_table_middle, placement: box.side_table_face_mx, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 0.833, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_middle, placement: box.main_table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: main_table_left, placement: box.main_table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mx, workspace: side_table_middle, placement: box.side_table_face_px, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_pz, workspace: main_table_middle, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_pz, workspace: main_table_left, placement: box.main_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_pz, workspace: side_table_middle, placement: box.side_table_face_mz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mz, workspace: main_table_middle, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mz, workspace: main_table_left, placement: box.main_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: box.arm_b_y_from_mz, workspace: side_table_middle, placement: box.side_table_face_pz, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_top, workspace: main_table_right, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_top, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_top, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: main_table_right, placement: cylinder.main_table_upright, fraction: 0.667, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: main_table_right, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_0, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: main_table_right, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: main_table_right, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_1, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: main_table_right, placement: cylinder.main_table_upright, fraction: 0.833, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: main_table_right, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 0.0, samples: 6}
    - {end_effector: arm_a, grasp: cylinder.arm_a_side_2, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 0.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_top, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_top, workspace: main_table_left, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_top, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 0.5, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: main_table_left, placement: cylinder.main_table_upright, fraction: 0.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: main_table_left, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 0.667, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_0, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: main_table_left, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: main_table_left, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_1, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: main_table_middle, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: main_table_left, placement: cylinder.main_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: main_table_middle, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: main_table_left, placement: cylinder.main_table_lying, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: side_table_middle, placement: cylinder.side_table_upright, fraction: 1.0, samples: 6}
    - {end_effector: arm_b, grasp: cylinder.arm_b_side_2, workspace: side_table_middle, placement: cylinder.side_table_lying, fraction: 1.0, samples: 6}
