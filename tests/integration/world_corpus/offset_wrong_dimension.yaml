# A start offset whose direction is a length: the polar offset's angle must be an angle.
robot: { ee: gripper }
values: { start_offset: 5 cm, start_direction: 3 cm }
objects:
  gripper:
    id: 0
    type: Gripper
    position: [0.5, 0, 0.5]
    offset: { distance: start_offset, direction: start_direction }
  target: { id: 1, type: Cylinder }
