# A world without the Cylinder the insertion needs.
robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }
