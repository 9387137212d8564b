# worlds/free_space.yaml with a goal 5 cm beside the start: a root that succeeds
# where it starts is refereed a failure (tests/integration/explain.rs).

goal: { target: goal, depth: 1 mm, radial: 0.5 mm }

robot:
  ee: gripper
  mass: 2 kg                 # apparent mass m
  inertia: 0.5               # kg m^2
  v_max: 0.1 m/s             # b = m a_max / (2 v_max) = 1000 N s/m: b dt / m = 0.5 at 1 kHz
  a_max: 100 m/s^2           # F_max = m a_max / 2 = 100 N
  omega_max: 1.5             # rad/s
  alpha_max: 1000            # rad/s^2
  stiffness: [1000, 1000, 1000]           # N/m
  angular_stiffness: [2000, 2000, 2000]   # N m/rad
  tick_rate: 20 Hz
  controller_rate: 1000 Hz
  max_time: 5 s

objects:
  robot:
    id: 0
    type: Robot
    size: [0.1, 0.1, 0.1]

  gripper:
    id: 1
    type: Gripper
    parent: robot
    relation: hasA
    position: [0, 0, 0.5]
    size: [0.01, 0.01, 0.01]

  goal:                      # a target frame 5 cm beside the start: the step response's goal
    id: 2
    type: Frame
    position: [0.05, 0, 0.5]
    size: [0.01, 0.01, 0.01]
