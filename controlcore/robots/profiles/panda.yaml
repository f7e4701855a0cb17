# Franka Emika Panda over FCI: 1 kHz velocity interface, 3 ms latency, a soft and slow servo.
name: panda
display_name: Franka Panda
urdf: robots/panda_description/urdf/panda.urdf
drop_links: [panda_hand]
flange_frame: panda_link8
tool: {length: 0.12, radius: 0.015, tip: [0.015, 0.01, 0.006], mass: 0.4}
home: [0.0, -0.7854, 0.0, -2.3562, 0.0, 1.5708, 0.7854]
joint_velocity_limits: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
control_rate_hz: 1000
command_delay_cycles: 2
feedback_delay_cycles: 1
interface: velocity
servo:
  bandwidth_hz: 4.0
  damping: 0.9
  armature: [0.5, 0.5, 0.5, 0.5, 0.1, 0.1, 0.1]
ft_sensor: {range_force: 120.0, range_torque: 10.0, noise_force: 0.1, noise_torque: 0.005}
max_tool_speed: 1.7
reach: 0.855
min_radius: 0.15
