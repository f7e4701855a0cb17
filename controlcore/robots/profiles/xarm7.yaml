# UFACTORY xArm7 in the stiff, fast role: 250 Hz position-increment interface, 16 ms latency,
# a stiff servo and a noisy F/T sensor.
name: xarm7
display_name: xArm7
urdf: robots/xarm_description/urdf/xarm7.urdf
flange_frame: link_eef
tool: {length: 0.12, radius: 0.015, tip: [0.015, 0.01, 0.006], mass: 0.4}
home: [0.0, 0.0, 0.0, 1.5708, 0.0, 1.5708, 0.0]
joint_velocity_limits: [3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0]
control_rate_hz: 250
command_delay_cycles: 2
feedback_delay_cycles: 2
interface: position
servo:
  bandwidth_hz: 15.0
  damping: 0.8
  armature: [0.4, 0.4, 0.4, 0.4, 0.1, 0.1, 0.1]
ft_sensor: {range_force: 200.0, range_torque: 15.0, noise_force: 1.5, noise_torque: 0.05,
            bias: [2.5, -1.8, 4.0, 0.05, -0.03, 0.02]}
max_tool_speed: 1.0
reach: 0.7
min_radius: 0.15
