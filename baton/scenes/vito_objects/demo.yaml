# Demo experiments of the vito_objects scene (three objects on one table) and its default
# database, the derived vito_objects (baton db derive --scene vito_objects). Table top at
# z = 0.70: the 5 x 5 x 15 cm box stands at z 0.775 and lies at 0.725, the cylinder
# (r 3.5 cm, 20 cm) stands at 0.80 and lies at 0.735. Every start is where the object rests
# at the scene's home or on the free table, every target clear of the other objects' home
# places (the planner keeps clear of them where the executor sees them; a target on one is
# refused).
# tests/derive/test_vito_objects_demo.py plans and executes each of them in MuJoCo.
database: vito_objects
experiments:
  - name: box-turn-over
    description: "standing box turned upside down where it stands (left): a table regrasp, which the cylinder database cannot do"
    object: box
    start:  {position: [0.55, 0.25, 0.775], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.55, 0.30, 0.775], quaternion_wxyz: [0, 1, 0, 0]}
  - name: box-across
    description: "standing box from the left to the right of the table (a handoff), clear of the cylinder"
    object: box
    start:  {position: [0.55, 0.25, 0.775], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.70, -0.35, 0.775], quaternion_wxyz: [1, 0, 0, 0]}
  - name: box-lay-down
    description: "standing box laid on its side on the left"
    object: box
    start:  {position: [0.55, 0.25, 0.775], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.55, 0.40, 0.725], quaternion_wxyz: [0.70710678, 0, -0.70710678, 0]}
  - name: box-stand-up-across
    description: "box lying on the right, stood up on the left"
    object: box
    start:  {position: [0.52, -0.42, 0.725], quaternion_wxyz: [0.70710678, 0, -0.70710678, 0]}
    target: {position: [0.62, 0.42, 0.775], quaternion_wxyz: [1, 0, 0, 0]}
  - name: cylinder-across
    description: "upright cylinder from the right to the left (a handoff), clear of the box"
    object: cylinder
    start:  {position: [0.55, -0.25, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.62, 0.42, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
  - name: cylinder-lay-down
    description: "upright cylinder laid on its side on the right, by one hand"
    object: cylinder
    start:  {position: [0.55, -0.25, 0.80], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.60, -0.45, 0.735], quaternion_wxyz: [0.70710678, 0, 0.70710678, 0]}
  - name: sphere-to-the-middle
    description: "sphere from the left of the table to its middle"
    object: sphere
    start:  {position: [0.62, 0.45, 0.74], quaternion_wxyz: [1, 0, 0, 0]}
    target: {position: [0.45, 0.0, 0.74], quaternion_wxyz: [1, 0, 0, 0]}
