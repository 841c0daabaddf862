# The paper's two experiments (Sec. VI-B) on databases/vito_cylinder.yaml: `baton demo` runs
# them. Table top at z = 0.70; an upright cylinder's centre rests 0.10 above it, a lying
# one's 0.035 (its axis along world x).
database: vito_cylinder
experiments:
  - name: experiment-1
    description: "upright cylinder right -> upright left (aerial handoff)"
    object: cylinder
    start: {position: [0.52, -0.27, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    target: {position: [0.52, 0.27, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - name: experiment-2
    description: "lying cylinder right -> lying left (table as temporary support)"
    object: cylinder
    start: {position: [0.52, -0.27, 0.735], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    target: {position: [0.52, 0.27, 0.735], quaternion_wxyz: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
