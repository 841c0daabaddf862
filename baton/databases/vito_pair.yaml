format: baton-db/1
name: vito_pair
description: >
  Derived by baton db derive from scene 'vito_pair' (objects: cylinder): `baton db derive
  --scene vito_pair --objects cylinder --jobs 2 -o vito_pair.yaml`, unedited but for this
  text. The four-arm cell: two Vito-like robots side by side along one long table (robot A's
  torso at y = -0.6, robot B's at y = +0.6, both facing +x; table top at z = 0.70). Hands from
  -y to +y: a_right_hand (A's outer hand), a_left_hand, b_right_hand, b_left_hand (B's outer
  hand). Only a_right_hand reaches w7 (the -y end of the table) and only b_left_hand reaches
  w1 (the +y end): moving the cylinder from one end to the other takes three handoffs (or
  table regrasps) in one plan.
objects:
  - id: cylinder
    name: Cylinder
    shape: {type: cylinder, radius: 0.035, height: 0.2}
end_effectors:
  - id: a_left_hand
    name: "A Left Hand"
    movable: true
    workspaces: [w6, w4, w5]
  - id: a_right_hand
    name: "A Right Hand"
    movable: true
    workspaces: [w6, w7]
  - id: b_left_hand
    name: "B Left Hand"
    movable: true
    workspaces: [w2, w1]
  - id: b_right_hand
    name: "B Right Hand"
    movable: true
    workspaces: [w2, w4, w3]
  - id: table
    name: Table
    movable: false
    workspaces: [w6, w2, w4, w7, w5, w3, w1]
workspaces:
  - id: w6
    name: W6
    adjacent: [w7, w5]
    polygon: [[0.28, -0.76], [0.36, -0.76], [0.36, -0.84], [0.44, -0.84], [0.44, -0.76], [0.6, -0.76], [0.6, -0.68], [0.68, -0.68], [0.68, -0.52], [0.6, -0.52], [0.6, -0.44], [0.44, -0.44], [0.44, -0.36], [0.36, -0.36], [0.36, -0.28], [0.28, -0.28]]
    z: [0.7, 1.3]
  - id: w2
    name: W2
    adjacent: [w3, w1]
    polygon: [[0.28, 0.28], [0.36, 0.28], [0.36, 0.36], [0.44, 0.36], [0.44, 0.44], [0.6, 0.44], [0.6, 0.52], [0.68, 0.52], [0.68, 0.68], [0.6, 0.68], [0.6, 0.76], [0.44, 0.76], [0.44, 0.84], [0.36, 0.84], [0.36, 0.76], [0.28, 0.76]]
    z: [0.7, 1.3]
  - id: w4
    name: W4
    adjacent: [w5, w3]
    polygon: [[0.36, 0.04], [0.44, 0.04], [0.44, -0.2], [0.6, -0.2], [0.6, -0.28], [0.76, -0.28], [0.76, -0.12], [0.84, -0.12], [0.84, 0.04], [0.76, 0.04], [0.76, 0.28], [0.6, 0.28], [0.6, 0.2], [0.36, 0.2]]
    z: [0.7, 1.3]
  - id: w7
    name: W7
    adjacent: [w6]
    polygon: [[0.44, -1.24], [0.84, -1.24], [0.84, -0.84], [0.76, -0.84], [0.76, -0.68], [0.6, -0.68], [0.6, -0.76], [0.44, -0.76]]
    z: [0.7, 1.3]
  - id: w5
    name: W5
    adjacent: [w6, w4]
    polygon: [[0.44, -0.44], [0.6, -0.44], [0.6, -0.52], [0.76, -0.52], [0.76, -0.36], [0.84, -0.36], [0.84, -0.12], [0.76, -0.12], [0.76, -0.28], [0.6, -0.28], [0.6, -0.2], [0.44, -0.2]]
    z: [0.7, 1.3]
  - id: w3
    name: W3
    adjacent: [w2, w4]
    polygon: [[0.44, 0.2], [0.6, 0.2], [0.6, 0.28], [0.76, 0.28], [0.76, 0.04], [0.84, 0.04], [0.84, 0.36], [0.76, 0.36], [0.76, 0.52], [0.6, 0.52], [0.6, 0.44], [0.44, 0.44]]
    z: [0.7, 1.3]
  - id: w1
    name: W1
    adjacent: [w2]
    polygon: [[0.44, 0.76], [0.6, 0.76], [0.6, 0.68], [0.76, 0.68], [0.76, 0.84], [0.84, 0.84], [0.84, 1.24], [0.44, 1.24]]
    z: [0.7, 1.3]
grasps:
  - id: a_left_top
    object: cylinder
    end_effector: a_left_hand
    name: a_left_top
    transitions: [{to: a_right_side_0, cost: 0.186}, {to: a_right_side_1, cost: 0.406}, {to: b_right_side_0, cost: 0.195}, {to: b_right_side_1, cost: 0.406}, {to: table_upright, cost: 0.138}]
    quality: 0.525
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: a_left_side_0
    object: cylinder
    end_effector: a_left_hand
    name: a_left_side_0
    transitions: [{to: a_right_top, cost: 0.2}, {to: b_right_top, cost: 0.204}, {to: table_lying, cost: 0.367}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: a_left_side_1
    object: cylinder
    end_effector: a_left_hand
    name: a_left_side_1
    transitions: [{to: a_right_top, cost: 0.421}, {to: b_right_top, cost: 0.426}, {to: table_lying, cost: 0.326}, {to: table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: a_left_side_2
    object: cylinder
    end_effector: a_left_hand
    name: a_left_side_2
    transitions: [{to: table_lying, cost: 0.367}, {to: table_upright, cost: 0.067}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: a_right_top
    object: cylinder
    end_effector: a_right_hand
    name: a_right_top
    transitions: [{to: a_left_side_0, cost: 0.2}, {to: a_left_side_1, cost: 0.421}, {to: table_upright, cost: 0.153}]
    quality: 0.481
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: a_right_side_0
    object: cylinder
    end_effector: a_right_hand
    name: a_right_side_0
    transitions: [{to: a_left_top, cost: 0.186}, {to: table_lying, cost: 0.367}, {to: table_upright, cost: 0.117}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: a_right_side_1
    object: cylinder
    end_effector: a_right_hand
    name: a_right_side_1
    transitions: [{to: a_left_top, cost: 0.406}, {to: table_lying, cost: 0.326}, {to: table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: a_right_side_2
    object: cylinder
    end_effector: a_right_hand
    name: a_right_side_2
    transitions: [{to: table_lying, cost: 0.367}, {to: table_upright, cost: 0.067}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_left_top
    object: cylinder
    end_effector: b_left_hand
    name: b_left_top
    transitions: [{to: b_right_side_0, cost: 0.195}, {to: b_right_side_1, cost: 0.406}, {to: table_upright, cost: 0.138}]
    quality: 0.525
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: b_left_side_0
    object: cylinder
    end_effector: b_left_hand
    name: b_left_side_0
    transitions: [{to: b_right_top, cost: 0.204}, {to: table_lying, cost: 0.367}, {to: table_upright, cost: 0.117}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_left_side_1
    object: cylinder
    end_effector: b_left_hand
    name: b_left_side_1
    transitions: [{to: b_right_top, cost: 0.426}, {to: table_lying, cost: 0.326}, {to: table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_left_side_2
    object: cylinder
    end_effector: b_left_hand
    name: b_left_side_2
    transitions: [{to: table_lying, cost: 0.367}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_right_top
    object: cylinder
    end_effector: b_right_hand
    name: b_right_top
    transitions: [{to: a_left_side_0, cost: 0.204}, {to: b_left_side_0, cost: 0.204}, {to: b_left_side_1, cost: 0.426}, {to: table_upright, cost: 0.158}]
    quality: 0.467
    approach:
      - {position: [0.0, 0.0, 0.185], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    object_in_end_effector: {position: [0.0, 0.0, 0.065], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: b_right_side_0
    object: cylinder
    end_effector: b_right_hand
    name: b_right_side_0
    transitions: [{to: a_left_top, cost: 0.195}, {to: b_left_top, cost: 0.195}, {to: table_lying, cost: 0.379}, {to: table_upright, cost: 0.129}]
    quality: 0.708
    approach:
      - {position: [-0.12, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, -0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_right_side_1
    object: cylinder
    end_effector: b_right_hand
    name: b_right_side_1
    transitions: [{to: a_left_top, cost: 0.406}, {to: b_left_top, cost: 0.406}, {to: table_lying, cost: 0.326}, {to: table_upright, cost: 0.026}]
    quality: 0.9
    approach:
      - {position: [-0.12, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, 0.0, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: b_right_side_2
    object: cylinder
    end_effector: b_right_hand
    name: b_right_side_2
    transitions: [{to: table_lying, cost: 0.367}, {to: table_upright, cost: 0.067}]
    quality: 0.75
    approach:
      - {position: [-0.12, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
      - {position: [0.0, 0.0, 0.03], quaternion_wxyz: [0.5, 0.5, 0.5, 0.5]}
    object_in_end_effector: {position: [0.0, -0.03, 0.0], quaternion_wxyz: [0.5, -0.5, -0.5, -0.5]}
    hand: [0.0, 1.0]
  - id: table_upright
    object: cylinder
    end_effector: table
    name: table_upright
    transitions: [{to: a_left_side_1, cost: 0.026}, {to: a_left_side_2, cost: 0.067}, {to: a_left_top, cost: 0.138}, {to: a_right_side_0, cost: 0.117}, {to: a_right_side_1, cost: 0.026}, {to: a_right_side_2, cost: 0.067}, {to: a_right_top, cost: 0.153}, {to: b_left_side_0, cost: 0.117}, {to: b_left_side_1, cost: 0.026}, {to: b_left_top, cost: 0.138}, {to: b_right_side_0, cost: 0.129}, {to: b_right_side_1, cost: 0.026}, {to: b_right_side_2, cost: 0.067}, {to: b_right_top, cost: 0.158}]
    object_in_end_effector: {position: [0.0, 0.0, 0.1], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: table_lying
    object: cylinder
    end_effector: table
    name: table_lying
    transitions: [{to: a_left_side_0, cost: 0.367}, {to: a_left_side_1, cost: 0.326}, {to: a_left_side_2, cost: 0.367}, {to: a_right_side_0, cost: 0.367}, {to: a_right_side_1, cost: 0.326}, {to: a_right_side_2, cost: 0.367}, {to: b_left_side_0, cost: 0.367}, {to: b_left_side_1, cost: 0.326}, {to: b_left_side_2, cost: 0.367}, {to: b_right_side_0, cost: 0.379}, {to: b_right_side_1, cost: 0.326}, {to: b_right_side_2, cost: 0.367}]
    object_in_end_effector: {position: [0.0, 0.0, 0.035], quaternion_wxyz: [0.7071067811865475, 0.0, 0.7071067811865475, 0.0]}
derived:
  tool: "baton db derive"
  version: "0.1.0"
  scene: vito_pair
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
    - {end_effector: a_left_hand, grasp: a_left_top, workspace: w6, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_top, workspace: w4, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_top, workspace: w5, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w6, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w4, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w5, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w4, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_0, workspace: w5, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w6, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w4, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w5, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w4, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_1, workspace: w5, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w6, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w4, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w5, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w4, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_left_hand, grasp: a_left_side_2, workspace: w5, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_top, workspace: w6, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_top, workspace: w7, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_0, workspace: w6, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_0, workspace: w7, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_0, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_0, workspace: w7, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_1, workspace: w6, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_1, workspace: w7, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_1, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_1, workspace: w7, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_2, workspace: w6, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_2, workspace: w7, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_2, workspace: w6, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: a_right_hand, grasp: a_right_side_2, workspace: w7, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_top, workspace: w2, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_top, workspace: w1, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_0, workspace: w2, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_0, workspace: w1, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_0, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_0, workspace: w1, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_1, workspace: w2, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_1, workspace: w1, placement: table_upright, fraction: 0.333, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_1, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_1, workspace: w1, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_2, workspace: w2, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_2, workspace: w1, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_2, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_left_hand, grasp: b_left_side_2, workspace: w1, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_top, workspace: w2, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_top, workspace: w4, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_top, workspace: w3, placement: table_upright, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w2, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w4, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w3, placement: table_upright, fraction: 0.667, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w4, placement: table_lying, fraction: 0.833, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_0, workspace: w3, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w2, placement: table_upright, fraction: 0.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w4, placement: table_upright, fraction: 0.5, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w3, placement: table_upright, fraction: 0.833, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w4, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_1, workspace: w3, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w2, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w4, placement: table_upright, fraction: 0.167, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w3, placement: table_upright, fraction: 0.667, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w2, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w4, placement: table_lying, fraction: 1.0, samples: 6}
    - {end_effector: b_right_hand, grasp: b_right_side_2, workspace: w3, placement: table_lying, fraction: 1.0, samples: 6}
