robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper }
  target: { id: 1, type: Cylinder }
  block: { id: 2, type: Block, size: [0.2, 0.2, 0.1], body: { kind: fixed, shape: bore, radius: 10 mm, height: 40 mm, segments: 3 } }
