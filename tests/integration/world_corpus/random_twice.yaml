robot: { ee: gripper }
values: { swing: 0.1 }
random:
  swing: { uniform: [0, 0.2] }
objects:
  gripper: { id: 0, type: Gripper }
  target: { id: 1, type: Cylinder }
