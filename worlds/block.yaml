# A block with a hole and a peg in the gripper: the design card's example.
#
# Frames: the world origin is on the table top, z up. Poses are relative to the
# parent. Lengths in metres unless a unit is given; angles roll, pitch, yaw.
# The hole's target frame is where the gripper's tool point is when the peg is
# seated: the peg (60 mm) hangs below the tool point, the hole is 40 mm deep.

# The referee: the peg seated in the true hole, its tool point within 1 mm of the
# seat depth and 0.5 mm of the axis (docs/world.md). Plots measure the error to it.
goal: { target: hole, depth: 1 mm, radial: 0.5 mm }

robot:
  ee: gripper            # the object the motion generator drives
  mass: 2 kg             # apparent end-effector mass m
  inertia: 0.5           # kg m^2, apparent rotational inertia
  v_max: 0.1 m/s         # b = m a_max / (2 v_max) = 1000 N s/m: Push's 80 N descends at 8 cm/s
  a_max: 100 m/s^2       # F_max = m a_max / 2 = 100 N, above Push's 80 N
  omega_max: 1.5         # rad/s
  alpha_max: 1000        # rad/s^2: b_rot = I alpha_max / (2 omega_max) = 166.7 N m s/rad
  stiffness: [1000, 1000, 1000]        # N/m; under-damping bound b^2/4m = 125000 N/m
  angular_stiffness: [2000, 2000, 2000]   # N m/rad: a stiff wrist; bound b_rot^2/4I = 13889 N m/rad
  tick_rate: 20 Hz       # the paper's eBT rate
  controller_rate: 1000 Hz
  settle_speed: 0.5 mm/s   # k/b = 1 s: settled within 0.5 mm of where the MG holds it
  max_time: 60 s
  tolerance: 1 mm        # Allen endpoints closer than this are equal

values:
  misalignment: 0 mm                    # believed vs true block: `--set misalignment=2mm`
random:
  misalignment_direction: { uniform: [0 deg, 360 deg] }   # drawn from --seed

objects:
  table:
    id: 0
    type: Table
    position: [0, 0, -0.025]
    size: [1.0, 1.0, 0.05]
    body: { kind: fixed, shape: box }

  block:
    id: 1
    type: Block
    parent: table
    position: [0.5, 0, 0.075]          # 10 cm high block on the table top
    size: [0.2, 0.2, 0.1]
    body: { kind: fixed, shape: bore, radius: 10.2 mm, height: 40 mm, chamfer: 3 mm }
    properties: { Material: steel }
    error: { distance: misalignment, direction: misalignment_direction }   # only the physics sees it

  hole:                                 # the target: the tool point's pose when seated
    id: 2
    type: Cylinder
    parent: block
    position: [0, 0, 0.07]              # seat 40 mm below the top, plus the peg's 60 mm
    size: [0.04, 0.04, 0.01]            # Push's x-y window: +-15 mm for the 1 cm tool point

  seat:                                 # Done: the tool point within +-5 mm of the target
    id: -1
    type: Region
    parent: hole
    size: [0.02, 0.02, 0.02]

  approach_zone:                        # Shake: the tool point from 1 cm below the rim contact to 4 cm above it
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.055]
    size: [0.2, 0.2, 0.05]

  far_zone:                             # CheckCollision: more than 8 cm above the rim
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.52]
    size: [0.6, 0.6, 0.8]

  clear_zone:                           # Withdrawal: 9 to 13 cm above the target
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.11]
    size: [0.2, 0.2, 0.04]

  robot:
    id: 3
    type: Robot
    position: [0, 0, 0]
    size: [0.1, 0.1, 0.1]

  gripper:
    id: 4
    type: Gripper
    parent: robot
    relation: hasA
    position: [0.512, -0.008, 0.5]      # starts 12 mm and 8 mm off the hole axis, 50 cm up
    size: [0.01, 0.01, 0.01]            # the tool point

  peg:
    id: 5
    type: Peg
    parent: gripper
    position: [0, 0, -0.03]
    size: [0.02, 0.02, 0.06]
    # A broken edge (0.5 mm) and a lubricated fit (0.1): Push's 80 N then holds the peg
    # with 8 N of friction, under Shake's 10 N, so Shake can move it.
    body: { kind: dynamic, shape: cylinder, mass: 0.2 kg, radius: 10 mm, height: 60 mm, edge_radius: 0.5 mm, friction: 0.1 }
