robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, positon: [0, 0, 0.1] }
