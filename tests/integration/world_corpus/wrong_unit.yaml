robot: { ee: gripper, v_max: 0.6 N }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
