database: mixed.yaml
experiments:
  - name: cyl-right-to-side
    description: "cylinder from where only arm A reaches to the side table (handoff A -> B)"
    object: cylinder
    start:  {position: [0.70, -0.30, 0.75]}
    target: {position: [0.25, 0.95, 0.85]}
  - name: box-right-to-side-lying
    description: "box standing where only arm A reaches, laid on its side on the side table"
    object: box
    start:  {position: [0.725, -0.15, 0.75], quaternion_wxyz: [0.9659258, 0, 0, 0.258819]}
    target: {position: [0.25, 0.95, 0.82], quaternion_wxyz: [0.7071068, 0, 0.7071068, 0]}
  - name: box-side-to-right
    description: "box lying on the side table back to standing where only arm A reaches"
    object: box
    start:  {position: [0.25, 0.95, 0.82], quaternion_wxyz: [0.7071068, 0, 0.7071068, 0]}
    target: {position: [0.70, -0.30, 0.75]}
