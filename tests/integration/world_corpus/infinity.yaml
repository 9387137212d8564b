robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, position: [0, .inf, 0] }
