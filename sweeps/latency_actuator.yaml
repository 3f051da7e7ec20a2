# Latency (issue 29): as sweeps/latency.yaml, the actuator delay: targets reach the servos this many
# control ticks (1 ms) late.
format: wpg-sweep 1
name: latency_actuator
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the delay set by the axis
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: actuator_ticks, file: sensors, path: "delay.actuator_ticks", values: [0, 1, 2, 3, 4, 6, 8, 12]}
