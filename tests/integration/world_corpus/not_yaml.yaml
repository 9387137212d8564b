robot: [ee: gripper
objects: {
