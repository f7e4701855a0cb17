# Universal Robots UR5 over RTDE: 125 Hz velocity interface, ~32 ms round-trip latency,
# a moderately damped servo that overshoots slightly.
name: ur5
display_name: UR5
urdf: robots/ur_description/urdf/ur5_robot.urdf
flange_frame: tool0
tool: {length: 0.12, radius: 0.015, tip: [0.015, 0.01, 0.006], mass: 0.4}
home: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
joint_velocity_limits: [3.0, 3.0, 3.0, 3.0, 3.0, 3.0]
control_rate_hz: 125
command_delay_cycles: 2
feedback_delay_cycles: 2
interface: velocity
servo:
  bandwidth_hz: 8.0
  damping: 0.6
  armature: [0.7, 0.7, 0.7, 0.13, 0.13, 0.13]
ft_sensor: {range_force: 120.0, range_torque: 10.0, noise_force: 0.03, noise_torque: 0.002,
            bias: [0.4, 0.2, -0.6, 0.01, 0.0, -0.005]}
max_tool_speed: 1.0
reach: 0.85
min_radius: 0.15
