# Mount a clip on a DIN rail: lower onto the rail until contact, slide along x pressing down
# until the clip's front hits the rail's end stop under its lip, then rotate about y pressing
# into the stop until the clip snaps (a torque about y shows).
kind: program
name: din rail clip
description: Lower, slide into the end stop, rotate until the clip snaps (events from contact).
skills:
  - name: din_rail_clip
    kind: sequence
    children:
      - {skill: move_to, values: {position: [-0.02, 0.0, 0.02], frame: din_rail}}
      - {skill: move_into_contact, values: {direction: -z, speed: 0.005, contact_force: 2.0}}
      - skill: slide_into_contact
        values: {direction: x, press_axis: -z, press_force: 4.0, speed: 0.01, stop_force: 4.0}
      - skill: rotational_snap
        values: {axis: -ry, press_axis: x, press_force: 2.0, speed: 0.05, snap_torque: 0.3}
root: {skill: din_rail_clip}
timeout: 60
