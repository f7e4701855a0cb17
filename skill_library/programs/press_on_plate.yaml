# Lower the tool onto the plate until contact, then press with 10 N for two seconds.
kind: program
name: press on plate
description: Move into contact with the plate, then hold a 10 N push while keeping the pose.
skills:
  - name: press_and_hold
    kind: concurrency
    description: Push along -z with a force, hold the rest of the pose, for a while.
    parameters:
      force: {type: number, unit: N, visibility: required, minimum: 0.0, maximum: 100.0}
      seconds: {type: number, unit: s, default: 2.0, minimum: 0.0, maximum: 60.0}
    children:
      - {skill: push, priority: 0, values: {axis: -z, force: $force}}
      - {skill: hold_pose, priority: 1}
    monitors:
      - {kind: duration, event: held, seconds: $seconds}
      - {kind: fault, event: overload, threshold: 60.0}
    ends_on: [held]
    fails_on: [overload]
  - name: press_on_plate
    kind: sequence
    children:
      - {skill: move_to, values: {position: [0.45, 0.0, 0.13]}}
      - {skill: move_into_contact, values: {direction: -z, speed: 0.02, contact_force: 2.0}}
      - {skill: press_and_hold, values: {force: 10.0}}
root: {skill: press_on_plate}
timeout: 60
