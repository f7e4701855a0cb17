# Does the press on the plate behave the same on every robot and plate? The program of
# skill_library/programs/press_on_plate.yaml (move into contact, push 10 N), held for 12 s
# (the slowest cell settles after about 8 s, so every settle time is followed by at least 4 s
# inside the band), with PPC and with the impedance baseline tuned once (UR5, 18,200 N/m), on
# the three robots and the five plates of the dissertation's reference experiment.
kind: sweep
name: push transfer
program:
  name: press_on_plate
  overrides:
    press_and_hold: {seconds: 12.0}
grid:
  robots: [ur5, panda, xarm7]
  stiffness: [260, 10800, 18200, 25584, 54600]  # plate spring [N/m]
  variants:
    ppc: {push: {controller: ppc}}
    impedance: {push: {controller: impedance, compliance: 2.0e-5}}
repetitions: 1
seed: 0
max_time: 30.0  # simulated seconds per cell
