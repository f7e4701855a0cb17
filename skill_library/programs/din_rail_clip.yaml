# Mount a clip on a DIN rail: lower onto the rail until contact, slide along x pressing down
# until the clip's front hits the rail's end stop, then rotate about y pressing into the stop
# and down until the clip seats (a torque about y shows).
kind: program
name: din rail clip
description: Lower, slide into the end stop, rotate until the clip snaps (events from contact).
skills:
  - name: snap_on_rail
    kind: concurrency
    description: Rotate about an axis pressing along two axes, until a torque shows.
    parameters:
      axis: {type: rotation_axis, visibility: required}
      speed: {type: number, unit: rad/s, default: 0.05, minimum: 0.0, maximum: 0.5}
      press_x: {type: number, unit: N, default: 2.0, minimum: 0.0, maximum: 50.0}
      press_z: {type: number, unit: N, default: 5.0, minimum: 0.0, maximum: 50.0}
      snap_torque: {type: number, unit: N m, default: 0.3, minimum: 0.01, maximum: 5.0}
    children:
      - {skill: move_rotational, priority: 0, values: {axis: $axis, speed: $speed}}
      - {skill: push, priority: 0, values: {axis: x, force: $press_x}}
      - {skill: push, priority: 0, values: {axis: -z, force: $press_z}}
      - {skill: hold_pose, priority: 1}
    monitors:
      - {kind: torque_threshold, event: snapped, axis: $axis, threshold: $snap_torque}
      - {kind: duration, event: no_snap, seconds: 10.0}
      - {kind: fault, event: overload, threshold: 60.0}
    ends_on: [snapped]
    fails_on: [no_snap, overload]
  - name: din_rail_clip
    kind: sequence
    children:
      - {skill: move_to, values: {position: [-0.02, 0.0, 0.02], frame: din_rail}}
      - {skill: move_into_contact, values: {direction: -z, speed: 0.005, contact_force: 2.0}}
      - skill: slide_into_contact
        values: {direction: x, press_axis: -z, press_force: 4.0, speed: 0.01, stop_force: 4.0}
      - {skill: snap_on_rail, values: {axis: -ry}}
root: {skill: din_rail_clip}
timeout: 60
