# The soak test's walk (issue 28): 30 simulated minutes of velocity commands, footsteps generated
# online 4 steps ahead. Every minute the same lap: straight on (20 s), a left and a right curve
# (10 s each), sideways (8 s), stepping in place (12 s); after the 30th the robot stops.
# Written by a loop (60 s per lap, the same five commands); tests/soak/soak_test.cpp walks it.
format: wpg-scenario 1
name: soak_30_minutes
description: 30 minutes of laps (straight, curves, sideways, in place), footsteps from velocity commands
step_height: 0.03
final_double_support: 1.0
horizon: 4
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
command:
  step_duration: 0.8
  width: 0.2
  max_turn: 0.2
  max_acceleration: 0.1
  max_angular_acceleration: 0.1
  velocities:
    - {t: 0, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 20, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 30, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 40, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 48, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 60, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 80, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 90, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 100, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 108, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 120, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 140, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 150, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 160, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 168, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 180, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 200, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 210, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 220, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 228, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 240, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 260, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 270, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 280, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 288, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 300, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 320, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 330, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 340, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 348, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 360, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 380, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 390, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 400, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 408, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 420, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 440, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 450, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 460, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 468, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 480, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 500, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 510, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 520, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 528, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 540, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 560, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 570, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 580, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 588, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 600, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 620, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 630, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 640, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 648, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 660, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 680, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 690, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 700, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 708, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 720, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 740, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 750, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 760, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 768, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 780, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 800, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 810, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 820, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 828, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 840, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 860, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 870, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 880, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 888, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 900, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 920, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 930, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 940, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 948, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 960, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 980, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 990, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1000, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1008, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1020, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1040, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1050, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1060, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1068, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1080, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1100, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1110, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1120, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1128, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1140, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1160, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1170, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1180, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1188, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1200, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1220, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1230, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1240, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1248, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1260, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1280, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1290, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1300, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1308, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1320, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1340, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1350, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1360, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1368, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1380, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1400, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1410, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1420, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1428, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1440, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1460, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1470, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1480, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1488, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1500, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1520, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1530, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1540, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1548, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1560, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1580, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1590, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1600, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1608, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1620, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1640, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1650, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1660, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1668, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1680, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1700, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1710, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1720, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1728, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1740, vx: 0.25, vy: 0.0, omega: 0.0}
    - {t: 1760, vx: 0.2, vy: 0.0, omega: 0.15}
    - {t: 1770, vx: 0.2, vy: 0.0, omega: -0.15}
    - {t: 1780, vx: 0.0, vy: 0.05, omega: 0.0}
    - {t: 1788, vx: 0.0, vy: 0.0, omega: 0.0}
    - {t: 1800, vx: 0.0, vy: 0.0, omega: 0.0}
