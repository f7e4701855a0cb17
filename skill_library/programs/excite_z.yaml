# Excitation for identification: random velocity steps up and down along z above the plate,
# holding the rest of the pose, for one minute.
kind: program
name: excite z
description: Random velocity steps along z (pairs there and back) for the identifying EKF.
skills:
  - name: excite_z
    kind: concurrency
    children:
      - {skill: excite, priority: 0, values: {axis: z, speed: 0.05, min_hold: 0.2, max_hold: 0.8}}
      - {skill: hold_pose, priority: 1}
    monitors:
      - {kind: duration, event: done_exciting, seconds: 60.0}
    ends_on: [done_exciting]
  - name: excite_above_plate
    kind: sequence
    children:
      - {skill: move_to, values: {position: [0.45, 0.0, 0.25]}}
      - {skill: excite_z}
root: {skill: excite_above_plate}
timeout: 120
