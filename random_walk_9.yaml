format: wpg-scenario 1
name: random_walk_9
step_height: 0.07372351649
final_double_support: 1.327877962
torso: {pitch: -0.2893499401, roll: 0.1601043989}
start:
  left: {x: 0, y: 0.1211111461, z: 0, yaw: 0}
  right: {x: 0, y: -0.1211111461, z: 0, yaw: 0}
steps:
  - {side: left, x: -0.03631839072, y: 0.1018281708, z: 0, yaw: 0.01552164458, duration: 0.7812007616}
  - {side: right, x: -0.1971148545, y: -0.1082668968, z: 0, yaw: 0.03059402842, duration: 0.9357443361}
  - {side: left, x: -0.06605993593, y: 0.1817996379, z: 0, yaw: -0.05656093401, duration: 0.6973848046}
  - {side: right, x: -0.352676275, y: -0.0576113345, z: 0, yaw: -0.009975887208, duration: 1.068051037}
  - {side: left, x: -0.03510655899, y: 0.3274579832, z: 0, yaw: -0.005926090601, duration: 0.6617620792}
