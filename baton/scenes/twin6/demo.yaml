# The Twin6 scene's demo experiments and their default database (format:
# contracts/demo-yaml.md; `baton demo --scene twin6`).
database: twin6_cylinder
experiments:
  - name: experiment-1
    description: "upright cylinder from where only the right hand reaches to where only the left hand reaches (one handoff)"
    object: cylinder
    start:  {position: [0.55, -0.55, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.50, 0.60, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
  - name: experiment-2
    description: "upright cylinder from where only the left hand reaches to lying where only the right hand reaches (one handoff)"
    object: cylinder
    start:  {position: [0.50, 0.60, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.55, -0.55, 0.735], quaternion_wxyz: [0.70710678, 0, 0.70710678, 0]}
