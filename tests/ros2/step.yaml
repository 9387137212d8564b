# The end effector alone at 50 cm, a goal frame 0.5 mm along x: the closed-form step.
robot:
  ee: gripper
  mass: 2 kg             # the peer's m
  inertia: 0.5
  v_max: 0.1 m/s         # b = m a_max / (2 v_max) = 1000 N s/m: the peer's b
  a_max: 100 m/s^2
  omega_max: 1.5
  alpha_max: 1000
  stiffness: [1000, 1000, 1000]
  angular_stiffness: [300, 300, 300]
  tick_rate: 20 Hz
  controller_rate: 1000 Hz
  max_time: 3 s

objects:
  gripper:
    id: 1
    type: Gripper
    position: [0.5, 0, 0.5]
    size: [0.01, 0.01, 0.01]
  goal:
    id: 2
    type: Frame
    position: [0.5005, 0, 0.5]
    size: [0.01, 0.01, 0.01]
