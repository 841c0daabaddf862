# The Vito scene with three objects, on databases/vito_objects.yaml: `baton demo --scene
# vito_objects`. Each experiment moves one object (the others stand where the home keyframe
# puts them: the box at (0.55, 0.25), the sphere at (0.80, 0), the cylinder at (0.55, -0.25));
# the targets keep clear of them, since the planner checks collisions with the moved object
# only.
database: vito_objects
experiments:
  - name: experiment-1
    description: "box left -> right (aerial handoff)"
    object: box
    start: {position: [0.55, 0.25, 0.775], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    target: {position: [0.62, -0.50, 0.775], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - name: experiment-2
    description: "upright cylinder right -> upright left (aerial handoff)"
    object: cylinder
    start: {position: [0.55, -0.25, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
    target: {position: [0.62, 0.50, 0.80], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
