robot: { ee: gripper }
random:
  misalignment: { uniform: [2 mm, 1 mm] }
objects:
  gripper: { id: 0, type: Gripper }
  target: { id: 1, type: Cylinder }
