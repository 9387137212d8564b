robot: { ee: gripper, constants: summed }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
