# Composite skills of the library (the dissertation's table A.1). Children run together in a
# concurrency, ordered by priority (0 highest); the skill ends on its monitor's event.
name: move_into_contact
kind: concurrency
description: Move along an axis, holding the rest of the pose, until a contact force shows.
parameters:
  direction: {type: axis, visibility: required, description: "motion direction, e.g. -z"}
  speed: {type: number, unit: m/s, default: 0.02, minimum: 0.0, maximum: 0.2}
  contact_force: {type: number, unit: N, default: 3.0, minimum: 0.2, maximum: 100.0}
  frame: {type: frame, visibility: expert, default: world}
children:
  - {skill: move, priority: 0, values: {axis: $direction, speed: $speed, frame: $frame}}
  - {skill: hold_pose, priority: 1}
monitors:
  - {kind: force_threshold, event: contact, axis: $direction, frame: $frame, threshold: $contact_force}
ends_on: [contact]
---
name: slide_into_contact
kind: concurrency
description: >
  Slide along an axis while pressing along another, holding the rest of the pose, until a
  force in the motion direction shows (the part hits a stop or a hook catches).
parameters:
  direction: {type: axis, visibility: required, description: "sliding direction, e.g. x"}
  press_axis: {type: axis, visibility: required, description: "pressing direction, e.g. -z"}
  press_force: {type: number, unit: N, visibility: required, minimum: 0.0, maximum: 100.0}
  speed: {type: number, unit: m/s, default: 0.01, minimum: 0.0, maximum: 0.1}
  stop_force: {type: number, unit: N, default: 5.0, minimum: 0.2, maximum: 100.0}
  frame: {type: frame, visibility: expert, default: world}
children:
  - {skill: move, priority: 0, values: {axis: $direction, speed: $speed, frame: $frame}}
  - {skill: push, priority: 0, values: {axis: $press_axis, force: $press_force, frame: $frame}}
  - {skill: hold_pose, priority: 1}
monitors:
  - {kind: force_threshold, event: contact, axis: $direction, frame: $frame, threshold: $stop_force}
ends_on: [contact]
---
name: rotational_snap
kind: concurrency
description: Rotate about an axis while pressing, until a torque shows (the part snaps in).
parameters:
  axis: {type: rotation_axis, visibility: required, description: "rotation, e.g. ry"}
  press_axis: {type: axis, visibility: required}
  press_force: {type: number, unit: N, visibility: required, minimum: 0.0, maximum: 100.0}
  speed: {type: number, unit: rad/s, default: 0.05, minimum: 0.0, maximum: 0.5}
  snap_torque: {type: number, unit: N m, default: 0.5, minimum: 0.01, maximum: 20.0}
  frame: {type: frame, visibility: expert, default: world}
children:
  - {skill: move_rotational, priority: 0, values: {axis: $axis, speed: $speed, frame: $frame}}
  - {skill: push, priority: 0, values: {axis: $press_axis, force: $press_force, frame: $frame}}
  - {skill: hold_pose, priority: 1}
monitors:
  - {kind: torque_threshold, event: snapped, axis: $axis, frame: $frame, threshold: $snap_torque}
ends_on: [snapped]
---
name: pivot_into_contact
kind: concurrency
description: >
  Pivot about an axis while pressing along one axis and complying (zero force) along another,
  until a torque about the stop axis shows.
parameters:
  axis: {type: rotation_axis, visibility: required}
  press_axis: {type: axis, visibility: required}
  press_force: {type: number, unit: N, visibility: required, minimum: 0.0, maximum: 100.0}
  comply_axis: {type: axis, visibility: required, description: "axis kept free of force"}
  stop_axis: {type: rotation_axis, visibility: required}
  stop_torque: {type: number, unit: N m, default: 0.5, minimum: 0.01, maximum: 20.0}
  speed: {type: number, unit: rad/s, default: 0.05, minimum: 0.0, maximum: 0.5}
  frame: {type: frame, visibility: expert, default: world}
children:
  - {skill: move_rotational, priority: 0, values: {axis: $axis, speed: $speed, frame: $frame}}
  - {skill: push, priority: 0, values: {axis: $press_axis, force: $press_force, frame: $frame}}
  - {skill: push, priority: 0, values: {axis: $comply_axis, force: 0.0, frame: $frame}}
  - {skill: hold_pose, priority: 1}
monitors:
  - {kind: torque_threshold, event: stopped, axis: $stop_axis, frame: $frame, threshold: $stop_torque}
ends_on: [stopped]
---
name: tune_controller
prototype: synthesize
description: >
  Synthesize a position controller from an identified model and wait for it (up to a time
  limit); ends when the host reports it published, fails when the synthesis failed.
parameters:
  time_limit: {type: number, unit: s, visibility: expert, default: 30.0, minimum: 1.0, maximum: 600.0}
monitors:
  - {kind: external, event: synthesized}
  - {kind: external, event: synthesis_failed}
  - {kind: duration, event: synthesis_timeout, seconds: $time_limit}
ends_on: [synthesized]
fails_on: [synthesis_failed, synthesis_timeout]
