robot: { ee: gripper, tick_rate: 30 Hz, controller_rate: 1000 Hz }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
