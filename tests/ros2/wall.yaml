# The scene the ROS 2 peer plays: a gripper 50 cm above the table, a target below
# it. The peer's wall (a floor at z = 0.47 m) is the robot's environment: ebt
# knows nothing of it except through the wrench. No goal: the tree's own
# outcome is the run's.
robot:
  ee: gripper
  mass: 2 kg             # the peer's m
  inertia: 0.5
  v_max: 0.1 m/s         # b = m a_max / (2 v_max) = 1000 N s/m: the peer's b
  a_max: 100 m/s^2       # F_max = 100 N
  omega_max: 1.5
  alpha_max: 1000
  stiffness: [1000, 1000, 1000]
  angular_stiffness: [300, 300, 300]
  tick_rate: 20 Hz
  controller_rate: 1000 Hz   # the simulators'; on the robot --rate sets it
  settle_speed: 0.5 mm/s
  max_time: 20 s
  tolerance: 1 mm

objects:
  robot:
    id: 1
    type: Robot
    size: [0.1, 0.1, 0.1]
  gripper:
    id: 2
    type: Gripper
    parent: robot
    relation: hasA
    position: [0.5, 0, 0.5]
    size: [0.01, 0.01, 0.01]
  target:
    id: 3
    type: Cylinder
    position: [0.5, 0, 0.1]
    size: [0.02, 0.02, 0.01]
