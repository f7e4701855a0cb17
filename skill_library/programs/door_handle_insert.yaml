# Insert a handle into a door lock slot: lower into the slot, slide along y pressing down until
# the handle hits the slot's end, then pivot about x into the lock until a torque about x shows.
kind: program
name: door handle insert
description: Slide into contact, then pivot into contact (events from contact forces).
skills:
  - name: door_handle_insert
    kind: sequence
    children:
      - {skill: move_to, values: {position: [-0.02, 0.0, 0.02], frame: door_lock}}
      - {skill: move_into_contact, values: {direction: -z, speed: 0.005, contact_force: 2.0}}
      - skill: slide_into_contact
        values: {direction: y, press_axis: -z, press_force: 4.0, speed: 0.01, stop_force: 4.0}
      - skill: pivot_into_contact
        values: {axis: rx, press_axis: y, press_force: 2.0, comply_axis: x, stop_axis: rx,
                 stop_torque: 0.3}
root: {skill: door_handle_insert}
timeout: 60
