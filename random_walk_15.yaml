format: wpg-scenario 1
name: random_walk_15
step_height: 0.05491153637
final_double_support: 1.250122295
torso: {pitch: 0, roll: 0}
start:
  left: {x: 0, y: 0.1369628646, z: 0, yaw: 0}
  right: {x: 0, y: -0.1369628646, z: 0, yaw: 0}
steps:
  - {side: left, x: 0.2927775241, y: 0.2245160998, z: 0, yaw: 0.000203407841, duration: 1.096896543}
  - {side: right, x: 0.2832161954, y: -0.03722722366, z: 0, yaw: -0.08207946888, duration: 1.01132689}
  - {side: left, x: 0.5410300169, y: 0.272362136, z: 0, yaw: 0.1621088967, duration: 0.9610614294}
  - {side: right, x: 0.5598528469, y: -0.0796888484, z: 0, yaw: -0.08064386425, duration: 1.009758793}
  - {side: left, x: 1.003175265, y: 0.1523499195, z: 0.1020345004, yaw: 0.1679166276, duration: 0.7006405959}
terrain:
  - {name: stone_6, center: [1.003175265, 0.1523499195, 0.05101725018], size: [0.3588586699, 0.2638771212, 0.1020345004]}
