# Kept from the random-walk property (tests/property, seed 81): the feet end up 0.92 m apart, which
# the legs cannot reach; refused by the planner with the step named (it planned nonsense before).
format: wpg-scenario 1
name: random_walk_81
step_height: 0.07902166056
final_double_support: 0.951469502
torso: {pitch: 0, roll: 0}
start:
  left: {x: 0, y: 0.1382026313, z: 0, yaw: 0}
  right: {x: 0, y: -0.1382026313, z: 0, yaw: 0}
steps:
  - {side: left, x: -0.2131640711, y: 0.07201468433, z: 0, yaw: -0.02851177972, duration: 0.6505240484}
  - {side: right, x: 0.7100270042, y: -0.2545976939, z: 0, yaw: -0.2738129254, duration: 1.042043138}
