# Move the tool tip to 5 cm above the centre of the plate, pointing straight down.
kind: move_to
name: approach plate
target:
  position: [0.45, 0.0, 0.15]
  rpy: [3.14159265, 0.0, 0.0]
max_speed: 0.25
tolerance: {position: 0.001, orientation: 0.01}
timeout: 20.0
