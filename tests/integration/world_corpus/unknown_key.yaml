robot: { ee: gripper, massa: 2 }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
