# Latency (issue 29): the platform walk with extra transport delays on top of the loop's own tick,
# sensor delay and actuator delay each alone, both modes. The margin printed per axis is the delay
# each mode survives (docs/results.md, "Latency").
format: wpg-sweep 1
name: latency
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the delay set by the axis
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: sensor_ticks, file: sensors, path: "delay.sensor_ticks", values: [0, 1, 2, 3, 4, 6, 8, 12]}
