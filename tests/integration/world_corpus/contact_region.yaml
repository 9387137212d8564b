robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, body: { kind: dynamic, shape: sphere, radius: 0.01 } }
  target: { id: 1, type: Cylinder }
contacts:
  touch: [gripper, target]
