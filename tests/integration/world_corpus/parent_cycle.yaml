robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
  a: { id: 1, type: A, parent: b }
  b: { id: 2, type: B, parent: a }
