# The paper's use case: a piston held in the gripper, its rod swinging on the
# wrist pin, inserted into a tight cylinder bore of a motor block.
# docs/reproduction.md justifies every dimension, mass and stiffness;
# docs/operating-point.md gives every parameter's source (the paper, the
# iiwa's limits, or an assumption) and the Fig. 8 timeline that fixed it.
#
# Frames: the world origin is on the table top, z up; poses relative to the
# parent. The deck (the block's top face) is at z = 0.36 m. The robot believes
# the block is where `block.position` says; it truly is `misalignment` away in
# the x-y direction `misalignment_direction`. Only the physics reads that.

robot:
  ee: gripper
  mass: 2 kg                 # apparent mass m
  inertia: 0.5               # kg m^2
  v_max: 0.05 m/s            # b = m a_max / (2 v_max) = 2000 N s/m: Push's 80 N descends at 40 mm/s (Fig. 8c's second push)
  a_max: 100 m/s^2           # F_max = m a_max / 2 = 100 N, above Push's 80 N plus Shake's 10 N
  omega_max: 1.5
  alpha_max: 1000            # b_rot = I alpha_max / (2 omega_max) = 166.7 N m s/rad
  stiffness: [lateral_stiffness, lateral_stiffness, 1000]   # N/m; b / k_lat = 2 s paces the alignment
  angular_stiffness: [300, 300, 300]   # N m/rad: the iiwa's largest Cartesian rotational stiffness
  tick_rate: 20 Hz
  controller_rate: 1000 Hz
  settle_speed: 2 mm/s
  max_time: 60 s             # the success criterion's time limit (Fig. 8c alone takes 22.5 s)
  tolerance: 0.5 mm
  substeps: 4

values:
  start_offset: 5 cm         # the gripper starts this far off the believed axis (Fig. 8a: aligning first)
  swing: 0 rad               # an initial swing of the rod; at rest by default: the arm's motion swings it
  lateral_stiffness: 1000 N/m   # the gripper's x-y impedance (a KUKA iiwa allows 0-5000 N/m)

random:                      # drawn from the run's --seed, or each trial's seed
  misalignment: { uniform: [0 mm, 2 mm] }       # --set or --vary fix it
  misalignment_direction: { uniform: [0 deg, 360 deg] }
  start_direction: { uniform: [0 deg, 360 deg] }  # where the gripper starts, seen from the axis
  swing_phase: { uniform: [0 deg, 360 deg] }

objects:
  table:
    id: 0
    type: Table
    position: [0, 0, -0.025]
    size: [1.2, 1.2, 0.05]
    body: { kind: fixed, shape: box }

  block:                     # the motor block: 240 x 240 x 120 mm, one through bore
    id: 1
    type: MotorBlock
    position: [0.5, 0, 0.30]             # on its crankcase, deck at z = 0.36
    size: [0.24, 0.24, 0.12]
    body: { kind: fixed, shape: bore, radius: 40.1 mm, height: 120 mm, chamfer: 0.55 mm, friction: 0.3, surface: round }
    error: { distance: misalignment, direction: misalignment_direction }

  crankcase:                 # the walls the block stands on; the rod swings between them
    id: 2
    type: Crankcase
    position: [0.5, 0, 0.12]
    size: [0.24, 0.24, 0.24]
    body: { kind: fixed, shape: bore, radius: 100 mm, height: 240 mm, friction: 0.3 }

  hole:                      # the target: the piston's underside 2 mm into the bore, 2 mm below
    id: 3                    # where it stands on the deck (Fig. 8b's stall "at around 2 mm")
    type: Cylinder
    parent: block
    position: [0, 0, 0.118]              # deck + 58 mm: the crown 60 mm above the underside
    size: [0.016, 0.016, 0.01]           # Push's x-y window: +-2.5 mm for the 1 cm tool point

  seat:                      # Done: the tool point from 19.5 mm below the target to 1 mm above
    id: -1                   # it (a 1 cm tool point inside by the 0.5 mm tolerance), as the goal's
    type: Region             # depth; the stall, 2 mm above, is refused
    parent: hole
    position: [0, 0, -0.00925]
    size: [0.03, 0.03, 0.0315]

  approach_zone:             # Shake: the tool point less than 4 cm above the target (and 5 mm below)
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.0175]
    size: [0.2, 0.2, 0.056]

  far_zone:                  # CheckCollision: the tool point more than 8 cm above the target
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.4745]
    size: [0.6, 0.6, 0.8]

  clear_zone:                # Withdrawal (skills/withdrawal.skill): 9 to 13 cm above the target
    id: -1
    type: Region
    parent: hole
    position: [0, 0, 0.11]
    size: [0.2, 0.2, 0.04]

  robot:
    id: 4
    type: Robot
    size: [0.1, 0.1, 0.1]

  gripper:                   # the tool point: the centre of the piston's crown
    id: 5
    type: Gripper
    parent: robot
    relation: hasA
    position: [0.5, 0, 0.58]             # above the believed axis, 22 cm above the deck ...
    offset: { distance: start_offset, direction: start_direction }   # ... and start_offset off it
    size: [0.01, 0.01, 0.01]

  piston:                    # 80 mm piston, 0.1 mm radial clearance, 0.3 mm rounded edge
    id: 6
    type: Piston
    parent: gripper
    position: [0, 0, -0.03]
    size: [0.08, 0.08, 0.06]
    body: { kind: dynamic, shape: cylinder, mass: 0.45 kg, radius: 40 mm, height: 60 mm, edge_radius: 0.3 mm, friction: 0.05 }

  rod:                       # the shank: 120 mm between the wrist pin and the big end's centre
    id: 7
    type: Rod
    parent: piston
    position: [0, 0, -0.05]              # a 100 mm shank hanging from the pin, 30 mm below the crown
    size: [0.02, 0.014, 0.1]
    body: { kind: dynamic, shape: box, mass: 0.15 kg, friction: 0.3 }

  big_end:                   # a flat-bottomed big end, 56 mm across the swing, rigid on the shank
    id: 8
    type: BigEnd
    parent: rod
    position: [0, 0, -0.07]              # its centre 120 mm below the pin
    size: [0.056, 0.024, 0.036]
    body: { kind: dynamic, shape: box, mass: 0.3 kg, friction: 0.3 }

joints:
  - { kind: revolute, parent: piston, child: rod, anchor: [0, 0, 0], axis: [0, 1, 0], friction: 0.0065, swing: swing, phase: swing_phase }

goal: { target: hole, depth: 1 mm, radial: 0.5 mm }

contacts:
  rod_strike: [big_end, block]
