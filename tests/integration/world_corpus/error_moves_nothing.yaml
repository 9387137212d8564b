# The hole is a frame inside the block: an error on it moves no body.
robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01], position: [0, 0, 0.3] }
  block:
    id: 1
    type: Block
    size: [0.1, 0.1, 0.04]
    body: { kind: fixed, shape: box }
  hole:
    id: 2
    type: Hole
    parent: block
    error: { position: [1 mm, 0, 0] }
