robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, colour: red }
