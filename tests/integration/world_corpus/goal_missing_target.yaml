robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper }
  target: { id: 1, type: Cylinder }
goal: { target: hoel, depth: 1 mm }
