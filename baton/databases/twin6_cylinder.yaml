format: baton-db/1
name: twin6_cylinder
description: "Derived by baton db derive from scene 'twin6' (objects: cylinder)."
objects:
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.035, height: 0.2}
end_effectors:
  - id: left_hand
    name: "Left Hand"
    movable: true
    workspaces: [middle, left]
  - id: right_hand
    name: "Right Hand"
    movable: true
    workspaces: [right, middle]
  - id: table
    name: Table
    movable: false
    workspaces: [right, middle, left]
workspaces:
  - id: right
    name: Right
    adjacent: [middle, left]
    polygon: [[0.28, -0.8], [0.68, -0.8], [0.68, -0.64], [0.76, -0.64], [0.76, 0.0], [0.68, 0.0], [0.68, -0.16], [0.6, -0.16], [0.6, -0.24], [0.52, -0.24], [0.52, -0.32], [0.28, -0.32]]
    z: [0.7, 1.3]
  - id: middle
    name: Middle
    adjacent: [right, left]
    polygon: [[0.28, -0.32], [0.52, -0.32], [0.52, -0.24], [0.6, -0.24], [0.6, -0.16], [0.68, -0.16], [0.68, 0.16], [0.6, 0.16], [0.6, 0.24], [0.52, 0.24], [0.52, 0.32], [0.44, 0.32], [0.44, 0.4], [0.28, 0.4]]
    z: [0.7, 1.3]
  - id: left
    name: Left
    adjacent: [right, middle]
    polygon: [[0.28, 0.4], [0.44, 0.4], [0.44, 0.32], [0.52, 0.32], [0.52, 0.24], [0.6, 0.24], [0.6, 0.16], [0.68, 0.16], [0.68, 0.0], [0.76, 0.0], [0.76, 0.64], [0.68, 0.64], [0.68, 0.8], [0.28, 0.8]]
    z: [0.7, 1.3]
grasps:
  - id: left_top
    object: cylinder
    end_effector: left_hand
    name: left_top
    transitions: [{to: right_side_0, cost: 0.149}, {to: right_side_1, cost: 0.302}, {to: right_side_2, cost: 0.561}, {to: table_upright, cost: 0.117}]
    quality: 0.588
    approach:
      - {position: [0.0, 0.0, 0.192575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.072575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.072575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: left_side_0
    object: cylinder
    end_effector: left_hand
    name: left_side_0
    transitions: [{to: right_top, cost: 0.149}, {to: table_lying, cost: 0.318}]
    quality: 0.838
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: left_side_1
    object: cylinder
    end_effector: left_hand
    name: left_side_1
    transitions: [{to: right_top, cost: 0.302}, {to: table_lying, cost: 0.279}]
    quality: 0.988
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: left_side_2
    object: cylinder
    end_effector: left_hand
    name: left_side_2
    transitions: [{to: table_lying, cost: 0.318}, {to: table_upright, cost: 0.042}]
    quality: 0.838
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: right_top
    object: cylinder
    end_effector: right_hand
    name: right_top
    transitions: [{to: left_side_0, cost: 0.149}, {to: left_side_1, cost: 0.302}, {to: left_side_2, cost: 0.546}, {to: table_upright, cost: 0.117}]
    quality: 0.588
    approach:
      - {position: [0.0, 0.0, 0.192575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.072575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.072575], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: right_side_0
    object: cylinder
    end_effector: right_hand
    name: right_side_0
    transitions: [{to: left_top, cost: 0.149}, {to: table_lying, cost: 0.318}, {to: table_upright, cost: 0.142}]
    quality: 0.838
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: right_side_1
    object: cylinder
    end_effector: right_hand
    name: right_side_1
    transitions: [{to: left_top, cost: 0.302}, {to: table_lying, cost: 0.279}, {to: table_upright, cost: 0.003}]
    quality: 0.988
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: right_side_2
    object: cylinder
    end_effector: right_hand
    name: right_side_2
    transitions: [{to: left_top, cost: 0.561}, {to: table_lying, cost: 0.338}, {to: table_upright, cost: 0.062}]
    quality: 0.768
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: table_upright
    object: cylinder
    end_effector: table
    name: table_upright
    transitions: [{to: left_side_2, cost: 0.042}, {to: left_top, cost: 0.117}, {to: right_side_0, cost: 0.142}, {to: right_side_1, cost: 0.003}, {to: right_side_2, cost: 0.062}, {to: right_top, cost: 0.117}]
    object_in_end_effector: {position: [0.0, 0.0, 0.1], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: table_lying
    object: cylinder
    end_effector: table
    name: table_lying
    transitions: [{to: left_side_0, cost: 0.318}, {to: left_side_1, cost: 0.279}, {to: left_side_2, cost: 0.318}, {to: right_side_0, cost: 0.318}, {to: right_side_1, cost: 0.279}, {to: right_side_2, cost: 0.338}]
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
derived:
  tool: "baton db derive"
  version: "0.1.0"
  scene: twin6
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
    - {end_effector: left_hand, grasp: left_top, workspace: middle, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_top, workspace: left, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_0, workspace: middle, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: left_side_0, workspace: left, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_0, workspace: middle, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_0, workspace: left, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_1, workspace: middle, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: left_side_1, workspace: left, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_1, workspace: middle, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_1, workspace: left, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_2, workspace: middle, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: left_hand, grasp: left_side_2, workspace: left, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: left_hand, grasp: left_side_2, workspace: middle, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: left_hand, grasp: left_side_2, workspace: left, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_top, workspace: right, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_top, workspace: middle, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_0, workspace: right, placement: table_upright, fraction: 0.667, samples: 6}
    - {end_effector: right_hand, grasp: right_side_0, workspace: middle, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: right_hand, grasp: right_side_0, workspace: right, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_0, workspace: middle, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_1, workspace: right, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: right_side_1, workspace: middle, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: right_hand, grasp: right_side_1, workspace: right, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_1, workspace: middle, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_2, workspace: right, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: right_hand, grasp: right_side_2, workspace: middle, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: right_hand, grasp: right_side_2, workspace: right, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: right_hand, grasp: right_side_2, workspace: middle, placement: table_lying, fraction: 0.833, samples: 6}
