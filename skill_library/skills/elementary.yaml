# The elementary skills (VDI 2860 inspired). Each is one constraint on the tool centre point;
# composites combine them. Units: m, rad, s, N, N m.
name: move
kind: move
description: Move the tool at constant speed along an axis of a frame.
parameters:
  axis: {type: axis, visibility: required, description: "direction of motion, e.g. -z"}
  speed: {type: number, unit: m/s, default: 0.02, minimum: 0.0, maximum: 0.5}
  frame: {type: frame, visibility: expert, default: world}
---
name: move_rotational
kind: move_rotational
description: Rotate the tool at constant angular speed about an axis of a frame.
parameters:
  axis: {type: rotation_axis, visibility: required, description: "rotation axis, e.g. ry"}
  speed: {type: number, unit: rad/s, default: 0.1, minimum: 0.0, maximum: 1.0}
  frame: {type: frame, visibility: expert, default: world}
---
name: move_to
kind: move_to
description: Move the tool centre point to a position, keeping its orientation; ends when it is reached.
parameters:
  position: {type: vector3, unit: m, visibility: required}
  frame: {type: frame, visibility: expert, default: world}
  max_speed: {type: number, unit: m/s, default: 0.25, minimum: 0.0, maximum: 2.0}
  gain: {type: number, unit: 1/s, visibility: expert, default: 3.0, minimum: 0.0, maximum: 50.0}
  tolerance: {type: number, unit: m, visibility: expert, default: 0.001, minimum: 0.0, maximum: 0.1}
  controller:
    type: text
    visibility: expert
    default: proportional
    choices: [proportional, trapezoid, arf]
    description: "position controller: proportional (gain), trapezoid (the robot's native
      profile: max_speed, acceleration) or arf (the synthesized controller named in arf)"
  arf: {type: text, visibility: expert, default: position,
        description: "name of the synthesized controller (proportional until there is one)"}
  acceleration: {type: number, unit: m/s^2, visibility: expert, default: 1.0, minimum: 0.01,
                 maximum: 20.0, description: "trapezoid: acceleration and deceleration"}
---
name: move_to_rotational
kind: move_to_rotational
description: Turn the tool to an orientation (roll, pitch, yaw); ends when it is reached.
parameters:
  rpy: {type: rpy, unit: rad, visibility: required}
  frame: {type: frame, visibility: expert, default: world}
  max_speed: {type: number, unit: rad/s, default: 1.0, minimum: 0.0, maximum: 6.0}
  gain: {type: number, unit: 1/s, visibility: expert, default: 3.0, minimum: 0.0, maximum: 50.0}
  tolerance: {type: number, unit: rad, visibility: expert, default: 0.01, minimum: 0.0, maximum: 0.5}
---
name: push
kind: push
description: Press along an axis of a frame with a force (the tool moves until the contact pushes back).
parameters:
  axis: {type: axis, visibility: required, description: "direction of the force, e.g. -z"}
  force: {type: number, unit: N, visibility: required, minimum: 0.0, maximum: 150.0}
  gain: {type: number, unit: m/s/N, visibility: expert, default: 0.0005, minimum: 0.0, maximum: 0.01}
  max_speed: {type: number, unit: m/s, visibility: expert, default: 0.05, minimum: 0.0, maximum: 0.5}
  frame: {type: frame, visibility: expert, default: world}
  controller:
    type: text
    visibility: expert
    default: ppc
    choices: [proportional, ppc, impedance]
    description: "force controller: proportional (gain), ppc (band), impedance (compliance)"
  band: {type: number, unit: N, visibility: expert, default: 3.0, minimum: 0.1, maximum: 50.0,
         description: "PPC steady tolerance D around the force"}
  band_decay: {type: number, unit: 1/s, visibility: expert, default: 3.0, minimum: 0.1, maximum: 50.0}
  compliance: {type: number, unit: m/N, visibility: expert, default: 0.0005, minimum: 0.000001, maximum: 0.01}
---
name: push_rotational
kind: push_rotational
description: Apply a torque about an axis of a frame.
parameters:
  axis: {type: rotation_axis, visibility: required}
  torque: {type: number, unit: N m, visibility: required, minimum: 0.0, maximum: 20.0}
  gain: {type: number, unit: rad/s/N m, visibility: expert, default: 0.01, minimum: 0.0, maximum: 1.0}
  max_speed: {type: number, unit: rad/s, visibility: expert, default: 0.3, minimum: 0.0, maximum: 2.0}
  frame: {type: frame, visibility: expert, default: world}
---
name: hold_pose
kind: hold_pose
description: Keep the pose the tool had when the skill was entered.
parameters:
  gain: {type: number, unit: 1/s, visibility: expert, default: 2.0, minimum: 0.0, maximum: 50.0}
---
name: excite
kind: excite
description: >
  Move back and forth along an axis with random velocity steps (pairs of equal steps there and
  back), to identify the robot's response on that axis.
parameters:
  axis: {type: axis, visibility: required}
  speed: {type: number, unit: m/s, default: 0.05, minimum: 0.0, maximum: 0.5}
  min_hold: {type: number, unit: s, default: 0.2, minimum: 0.01, maximum: 10.0}
  max_hold: {type: number, unit: s, default: 0.8, minimum: 0.01, maximum: 10.0}
  seed: {type: number, unit: "-", visibility: expert, default: 0, minimum: 0, maximum: 1000000,
         description: "random generator seed (dimensionless): the same seed, the same steps"}
  frame: {type: frame, visibility: expert, default: world}
---
name: synthesize
kind: synthesize
description: >
  Hold still while a position controller is synthesized from an identified model; the result
  is published under a name that move-to skills can use (controller arf). The host raises
  'synthesized' when it is ready, 'synthesis_failed' when it is not.
parameters:
  model: {type: text, visibility: required, description: "name of the identified model"}
  controller: {type: text, visibility: required, description: "name to publish the controller under"}
  u_max: {type: number, unit: m/s, default: 0.2, minimum: 0.001, maximum: 2.0,
          description: "speed limit the controller may use (it saturates there)"}
  x0_position: {type: number, unit: m, visibility: expert, default: 0.3, minimum: 0.001, maximum: 5.0,
                description: "largest position error of a move the certificate covers"}
  x0_velocity: {type: number, unit: m/s, visibility: expert, default: 0.2, minimum: 0.001, maximum: 10.0}
  x0_acceleration: {type: number, unit: m/s^2, visibility: expert, default: 10.0, minimum: 0.001, maximum: 1000.0}
  x0_jerk: {type: number, unit: m/s^3, visibility: expert, default: 100.0, minimum: 0.001, maximum: 100000.0}
  rho: {type: number, unit: 1/s, visibility: expert, default: 150.0, minimum: 1.0, maximum: 1000.0,
        description: "closed-loop poles have real parts of at least -rho/2"}
  theta_max: {type: number, unit: 1/s, visibility: expert, default: 300.0, minimum: 0.0, maximum: 2000.0,
              description: "pole cone: |Im| <= |Re| theta_max / rho; it must hold the servo's own
                mode (about 60 degrees off the real axis on the profiles here: theta_max >= 2 rho)"}
  gain: {type: number, unit: 1/s, visibility: expert, default: 2.0, minimum: 0.0, maximum: 50.0,
         description: "holding the pose meanwhile"}
