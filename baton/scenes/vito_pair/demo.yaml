# The four-arm cell's experiment on databases/vito_pair.yaml: `baton demo --scene vito_pair`.
# Only robot A's right (outer) hand reaches the start (workspace w7, the -y end of the
# table) and only robot B's left (outer) hand the target (w1, the +y end), so the one plan
# hands the cylinder from hand to hand across both robots.
database: vito_pair
experiments:
  - name: experiment-1
    description: "upright cylinder from A's outer hand to B's outer hand (three handoffs, four arms)"
    object: cylinder
    start: {position: [0.60, -1.00, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    target: {position: [0.60, 1.00, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
