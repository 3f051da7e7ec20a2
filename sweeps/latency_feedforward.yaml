# Latency against the servos' velocity feedforward (issue 29): sweeps/latency.yaml's sensor delay for
# three shares of the targets' rate in the servos' speed reference (drives.velocity_feedforward: 1 is
# LOLA's file, 0 makes the velocity loop damp the motion). docs/results.md, "Latency".
format: wpg-sweep 1
name: latency_feedforward
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the delay and the feedforward set by the axes
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: velocity_feedforward, file: sensors, path: "drives.velocity_feedforward", values: [0.0, 0.5, 1.0]}
  - {name: sensor_ticks, file: sensors, path: "delay.sensor_ticks", values: [0, 1, 2, 3, 4, 6, 8, 12]}
