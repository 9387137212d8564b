robot: { ee: gripper }
values: { offset: 2 N }
objects:
  gripper: { id: 0, type: Gripper, position: [offset, 0, 0] }
  target: { id: 1, type: Cylinder }
