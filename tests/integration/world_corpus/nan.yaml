robot: { ee: gripper, mass: .nan }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
