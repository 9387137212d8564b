robot: { ee: gripper }
objects:
  gripper: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01], body: { kind: dynamic, shape: sphere, radius: 0.01 } }
  target: { id: 1, type: Cylinder }
  rod: { id: 2, type: Rod, parent: gripper, size: [0.01, 0.01, 0.1], body: { kind: dynamic } }
joints:
  - { kind: revolute, parent: gripper, child: rod, swing: 200 deg }
