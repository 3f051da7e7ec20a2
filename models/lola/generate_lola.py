#!/usr/bin/env python3
# Writes models/lola/lola.xml (the nominal, rigid robot: what the planner and the controller
# believe) and models/lola/lola_elastic.xml (the simulated compliant robot: series-elastic leg
# joints) from the numbers below (keep them equal to robot.yaml; the tests in tests/sim compare
# the two). Run: python3 models/lola/generate_lola.py
import math
L = dict(l1=0.02, l2=0.08, l3=0.126, l4=0.08, l5=0.44, l6=0.44, l7=0.20)
foot_len, foot_w, heel_len = 0.276, 0.16, 0.196
ankle_fwd = heel_len - L['l3']       # 0.07 from the heel end
hip_y = 0.10
sole = 0.01                          # half thickness of the sole boxes
ankle_h = L['l1'] + L['l4']          # 0.10 above the sole
# Contact switches (LOLA has four binary ones per foot): touch sensors on spheres at the sole's
# corners, heel corners on the heel segment, toe corners on the toe. The sim thresholds them.
switch_r = 0.02
# The heel segment's box ends this far before the toe joint [m]. Its front edge lies l1 = 2 cm below
# the joint's axis: a box reaching the axis drags that edge forward along the ground as the toe-off
# begins, while the trailing foot carries most of the weight, against the toe box's rear edge, both
# at the friction limit, and the foot slides (the straight walk's drift, issue 28; the numbers:
# docs/results.md, "Long runs"). A real two-segment foot has this clearance so that its toe can
# flex; with it the edge lifts off as the joint bends.
joint_gap = 0.01
# Friction 10x as stiff as the normal contact (MuJoCo's impratio for elliptic cones): at 1, a loaded
# sole creeps at a tenth of its friction limit, which a rubber pad does not.
impratio = 10

# Series-elastic leg joints (lola_elastic.xml): per joint, two hinges on the same axis in the same
# body. The first, "<name>", is the motor side: the position servo drives it, it carries the
# rotor inertia reflected through the gear (armature) and the servo's velocity feedback (damping).
# The second, "<name>_spring", is the elastic deflection between motor and link: stiffness K and
# damping D (MuJoCo's joint damping, integrated implicitly by its Euler integrator). The link
# angle is their sum; the joint encoders read it (see sim/sensor_model.h).
#   K [N m/rad]: the gear's catalogue stiffness (harmonic drive, K2 = 1.1e5 N m/rad in the
#     29-108 N m band) in series with bearings, structure and, for knee and ankle, LOLA's roller
#     screw and slider crank: 3e4 at the hips and knee, 2e4 at the ankle (estimates, within the
#     1e4-1e5 N m/rad of whole joints).
#   D [N m s/rad]: 40, damping ratio 0.4 (hip pitch) to 1.3 (ankle roll) of the modes of the
#     link against its spring (96-211 Hz). A gear alone is damped less (0.05-0.1); this stands for
#     gear, bearings and structure together, and it keeps the fast modes, 5-10 samples per
#     period at 1 ms, decaying (tests/sim/elastic_joints_test.cpp).
#   armature of the spring hinge: the gear's output side (flexspline, bearing), 0.002 kg m^2.
# The toe stays rigid (a small, lightly loaded joint).
SPRING = {"hip_yaw": 3e4, "hip_roll": 3e4, "hip_pitch": 3e4, "knee": 3e4, "ankle_pitch": 2e4, "ankle_roll": 2e4}
SPRING_DAMPING = 40.0
# The motor-side position servo of an elastic joint: LOLA's cascaded servos (current, speed and
# position loops above 2 kHz) hold the motor side stiffly; kp 3e4 N m/rad against the reflected
# rotor inertia 0.2 kg m^2 is a 62 Hz servo, damping ratio 0.65 with the velocity feedback kv
# 100 N m s/rad (estimates), inside the actuator and so within its force range. (As joint damping
# it sat outside: the actuator fought it, 350 N m against a swing knee at 3.5 rad/s, at its limit
# while the link carried 5 N m.) sim::Simulation::setTargets can feed a share of the targets' rate
# to the velocity loop (sensors.yaml, drives: velocity_feedforward; 0 for LOLA). The motor hinge
# has no damping of its own: the gear's friction comes from the drive model (sensors.yaml,
# drives:). The rigid model's kp 1e4 and damping 100 stand for servo and gear together.
SERVO_KP = 3e4
SERVO_KV = 100.0

# Sole contact (both models), in series with the elastomer pads of the compliant robot (PAD_PLATE
# below; alone with sole_pads.modulus 0). The sole geoms have priority 1 over the floor and the
# terrain (priority 0, sim/src/simulation.cpp), so MuJoCo uses the sole's condim, friction, solref
# and solimp alone (before: sole 4 ms mixed half and half with the floor's default 20 ms, 12 ms in
# effect). Friction patches have priority 2: their friction wins over the sole's.
#   time constant 12 ms, damping ratio 1 (a lossy elastomer pad, critically damped): how fast
#     the contact answers an impact or a load change, about 13 Hz with the robot on it; the value
#     in effect before, kept because stiffer pads (5 ms) made the F/T force control ring (flat
#     ZMP RMS 27.5 -> 38.6 mm, measured). Standing, the robot sinks 0.1 mm into its pads (solimp
#     0.95-0.99 within 1 mm sets that depth).
#   condim 4: torsional friction, torque <= 0.02 m x normal force per contact point, for turning
#     on one foot (the corner contacts' sliding friction carries most of a foot's yaw torque), in
#     elliptic friction cones (MuJoCo's pyramids approximate the torsional part poorly: with them
#     the stairs fell).
SOLE_TIMECONST = 0.012
SOLE_TORSION = 0.02
SPRING_ARMATURE = 0.002
# Elastomer pads (lola_elastic.xml): each sole segment's box sits on a plate body that slides
# vertically under its segment on a joint "<side>_<segment>_pad", held by a joint equality. Locked
# here (a hard equality, 2 ms): the MJCF's contact above is the lumped pad. sim::Simulation::
# setSolePads turns the equality into the pad's spring E A / h and damper eta k / omega from
# sensors.yaml (sole_pads:), in series with the sole's contact (above). The plate is the part of the
# segment below the pad (unsprung mass, kg): 0.2 of the heel's 2.2, 0.1 of the toe's 0.6. Tilt
# within a segment is not the pad's (the plate does not tilt; docs/results.md, "Sole pads").
PAD_PLATE = {"heel": 0.2, "toe": 0.1}
ELASTIC = False   # set by write()
PADS = []         # the pad joints written so far (write())

def sole_segment(side, segment, pos, size, c, switches, indent):
    # The sole box of a segment, its contact switches (sites, relative to the box's centre), on a
    # pad plate in the compliant robot. pos: the box's centre in the segment's body; size: half sizes.
    geom = f'<geom name="{side}_{segment}_geom" type="box" size="{size[0]:.3f} {size[1]:.3f} {size[2]:.3f}" class="sole" {c}/>'
    sites = "".join(f'<site name="{side}_switch_{segment}_{n}" pos="{x:.3f} {y:.3f} {-size[2]:.3f}" size="{switch_r}" group="4"/>'
                    for n, x, y in switches)
    at = f'pos="{pos[0]:.3f} 0 {pos[2]:.3f}"'
    if not ELASTIC:
        shifted = geom.replace('type="box"', f'type="box" {at}')
        return shifted + "".join(f'\n{indent}<site name="{side}_switch_{segment}_{n}" pos="{pos[0] + x:.3f} {y:.3f} {pos[2] - size[2]:.3f}" size="{switch_r}" group="4"/>'
                                 for n, x, y in switches)
    m = PAD_PLATE[segment]
    lx, wy, t = 2 * size[0], 2 * size[1], 2 * size[2]
    PADS.append(f"{side}_{segment}_pad")
    return (f'<body name="{side}_{segment}_pad" {at}>\n{indent}  <joint name="{side}_{segment}_pad" class="pad"/>\n{indent}  '
            f'<inertial pos="0 0 0" mass="{m:g}" diaginertia="{m*(wy**2+t**2)/12:.3g} {m*(lx**2+t**2)/12:.3g} {m*(lx**2+wy**2)/12:.3g}"/>'
            f'\n{indent}  {geom}\n{indent}  ' + sites.replace("><", f">\n{indent}  <") + f'\n{indent}</body>')

def leg_joint(side, j, axis, rng):
    if not ELASTIC:
        return f'<joint name="{side}_{j}" axis="{axis}" range="{rng}" class="leg"/>'
    motor = f'<joint name="{side}_{j}" axis="{axis}" range="{rng}" class="elastic_leg"/>'
    return motor + f'<joint name="{side}_{j}_spring" axis="{axis}" class="spring" stiffness="{SPRING[j]:g}"/>'

def leg(side, s):
    # s = +1 left, -1 right; frames: hip centre at (0, s*hip_y, 0) below the pelvis origin
    toe_x = heel_len - ankle_fwd     # toe joint ahead of the ankle (0.126)
    heel_x = (heel_len - joint_gap) / 2 - ankle_fwd   # the heel box's centre ahead of the ankle
    toe_len = foot_len - heel_len
    # Self-collision: the legs' and feet's geoms collide with the ground (bit 1) and with the other
    # leg's (left: contype bit 2, conaffinity bit 4; right the other way round), not with their own
    # leg's; such a contact changes the dynamics, and sim::LimitMonitor reports it as a violation.
    c = 'contype="3" conaffinity="4"' if s > 0 else 'contype="5" conaffinity="2"'
    return f'''
      <body name="{side}_hip_yaw_link" pos="0 {s*hip_y:.3f} 0">
        {leg_joint(side, "hip_yaw", "0 0 1", "-0.5 0.5")}
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        <body name="{side}_hip_roll_link">
          {leg_joint(side, "hip_roll", "1 0 0", "-0.4 0.4")}
          <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
          <body name="{side}_thigh">
            {leg_joint(side, "hip_pitch", "0 1 0", "-1.50 0.50")}
            <inertial pos="0 0 -0.18" mass="2.5" diaginertia="0.045 0.045 0.006"/>
            <geom name="{side}_thigh_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.05" class="body" {c}/>
            <body name="{side}_shank" pos="0 0 -{L['l6']:.3f}">
              {leg_joint(side, "knee", "0 1 0", "0 2.2")}
              <inertial pos="0 0 -0.18" mass="2.0" diaginertia="0.035 0.035 0.004"/>
              <geom name="{side}_shank_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.04" class="body" {c}/>
              <body name="{side}_ankle_link" pos="0 0 -{L['l5']:.3f}">
                {leg_joint(side, "ankle_pitch", "0 1 0", "-0.90 0.60")}
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <body name="{side}_foot">
                  {leg_joint(side, "ankle_roll", "1 0 0", "-0.35 0.35")}
                  <site name="{side}_ft_site" pos="0 0 0" size="0.01"/>
                  <inertial pos="0.02 0 -0.06" mass="{2.2 - (PAD_PLATE["heel"] if ELASTIC else 0):g}" diaginertia="0.006 0.012 0.015"/>
                  <site name="{side}_sole_site" pos="{(foot_len/2 - ankle_fwd):.3f} 0 {-ankle_h:.3f}" size="0.005"/>
                  {sole_segment(side, "heel", (heel_x, 0, -ankle_h + sole), ((heel_len - joint_gap)/2, foot_w/2, sole), c, [("left", -ankle_fwd - heel_x, foot_w/2), ("right", -ankle_fwd - heel_x, -foot_w/2)], " " * 18)}
                  <body name="{side}_toe" pos="{toe_x:.3f} 0 {-L['l4']:.3f}">
                    <joint name="{side}_toe" axis="0 1 0" range="-0.9 0.3" class="leg"/>
                    <inertial pos="0.04 0 -0.01" mass="{0.6 - (PAD_PLATE["toe"] if ELASTIC else 0):g}" diaginertia="0.0005 0.0005 0.0008"/>
                    <site name="{side}_toe_tip_site" pos="{foot_len-heel_len:.3f} 0 {-L['l1']:.3f}" size="0.005"/>
                    {sole_segment(side, "toe", (toe_len/2, 0, -L['l1'] + sole), (toe_len/2, foot_w/2, sole), c, [("left", toe_len/2, foot_w/2), ("right", toe_len/2, -foot_w/2)], " " * 20)}
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>'''

def arm(side, s):
    return f'''
        <body name="{side}_upper_arm" pos="0 {s*0.22:.2f} 0.30">
          <joint name="{side}_shoulder_pitch" axis="0 1 0" range="-2.0 2.0" class="arm"/>
          <joint name="{side}_shoulder_roll" axis="1 0 0" range="{-1.5 if s>0 else -0.2} {0.2 if s>0 else 1.5}" class="arm"/>
          <inertial pos="0 0 -0.13" mass="1.5" diaginertia="0.01 0.01 0.002"/>
          <geom name="{side}_upper_arm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.26" size="0.04" class="body"/>
          <body name="{side}_forearm" pos="0 0 -0.28">
            <joint name="{side}_elbow" axis="0 1 0" range="-2.2 0" class="arm"/>
            <inertial pos="0 0 -0.12" mass="1.0" diaginertia="0.006 0.006 0.001"/>
            <geom name="{side}_forearm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.24" size="0.035" class="body"/>
          </body>
        </body>'''

names = []
for side in ("left", "right"):
    names += [f"{side}_{j}" for j in ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll", "toe")]
names += ["pelvis_yaw", "pelvis_roll"]
for side in ("left", "right"):
    names += [f"{side}_{j}" for j in ("shoulder_pitch", "shoulder_roll", "elbow")]
names += ["head_yaw", "head_pitch"]
assert len(names) == 24

def actuator_class(n):
    if ELASTIC and any(n.endswith("_" + j) for j in SPRING):
        return ' class="elastic_leg"'
    return ' class="leg"' if any(k in n for k in ("hip", "knee", "ankle", "toe")) else ''

def write(elastic, filename):
    global ELASTIC
    ELASTIC = elastic
    PADS.clear()
    springs = [f"{side}_{j}_spring" for side in ("left", "right") for j in SPRING] if elastic else []
    # The compliant robot is integrated implicitly in velocity, Coriolis and centripetal terms
    # included: with Euler (and implicitfast, which gives the same here) the largest torso error
    # of the platform moves by 0.10 deg from 1 to 0.5 ms, with implicit by 0.01 deg (README). The
    # rigid robot gives the same with both, so it keeps the cheaper Euler.
    integrator = "implicit" if elastic else "Euler"
    sensed = names + springs
    elastic_defaults = f'''    <default class="elastic_leg">
      <joint damping="0" armature="0.2"/>
      <position kp="{SERVO_KP:g}" kv="{SERVO_KV:g}" forcerange="-400 400"/>
    </default>
    <default class="spring">
      <joint damping="{SPRING_DAMPING:g}" armature="{SPRING_ARMATURE:g}" limited="false"/>
    </default>
    <default class="pad">
      <joint type="slide" axis="0 0 1" damping="0" armature="0" limited="false"/>
      <equality solref="0.002 1" solimp="0.99 0.99 0.001"/>
    </default>
''' if elastic else ""
    # The rigid leg joints: in lola.xml servo and gear in one (damping 100 on the joint); in the
    # compliant robot only the toes, whose servos follow the target's rate like the others'.
    leg_servo = ('<joint damping="0" armature="0.2"/>\n      <position kp="10000" kv="100" forcerange="-400 400"/>'
                 if elastic else '<joint damping="100" armature="0.2"/>\n      <position kp="10000" forcerange="-400 400"/>')
    hip_z = ankle_h + L['l5'] + L['l6']   # 0.98 with straight legs
    bend = 0.25
    pose = {n: 0.0 for n in names}
    for side in ("left", "right"):
        pose[f"{side}_hip_pitch"] = -bend
        pose[f"{side}_knee"] = 2 * bend
        pose[f"{side}_ankle_pitch"] = -bend
    tree_order = ["pelvis_yaw", "pelvis_roll", "head_yaw", "head_pitch"] + \
        [f"{s}_{j}" for s in ("left", "right") for j in ("shoulder_pitch", "shoulder_roll", "elbow")] + \
        [f"{s}_{j}" for s in ("left", "right") for j in ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll", "toe")]
    pelvis_z = ankle_h + (L['l5'] + L['l6']) * math.cos(bend)
    home_qpos = f"0 0 {pelvis_z:.6f} 1 0 0 0 " + " ".join(
        f"{pose[n]:g}" + (" 0" if f"{n}_spring" in springs else "") +
        (" 0" if elastic and n.endswith(("_ankle_roll", "_toe")) else "") for n in tree_order)  # + a pad
    home_ctrl = " ".join(f"{pose[n]:g}" for n in names)

    xml = f'''<!-- LOLA (TUM), 24 actuated DoF, 1.80 m, 60 kg: a model for the wpg testbed.
     Lengths of the sagittal leg chain, foot geometry and masses agree with
     models/lola/robot.yaml (tested): toe tip -> toe joint (l1 = {L['l1']}, l2 = {L['l2']}),
     toe joint -> ankle (l3 = {L['l3']}, l4 = {L['l4']}), shank l5 = {L['l5']}, thigh l6 = {L['l6']},
     hip -> RMT l7 = {L['l7']} (site "rmt"). Masses: feet 3 kg each (heel body 2.2 + ankle link
     0.2 + toe 0.6), everything else 54 kg, most of it in pelvis and upper body (estimates). -->
<mujoco model="lola">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="{integrator}" cone="elliptic" impratio="{impratio}">
    <!-- One robot is one constraint island: finding islands (MuJoCo 3.3.6+) costs 3-4 % a step and
         changes nothing here (bit-identical runs). -->
    <flag island="disable"/>
  </option>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>
  <default>
    <joint damping="2" armature="0.05" limited="true"/>
    <position kp="3000" forcelimited="true" forcerange="-300 300"/>
    <default class="leg">
      {leg_servo}
    </default>
{elastic_defaults}    <default class="arm">
      <joint damping="1" armature="0.02"/>
    </default>
    <default class="body">
      <geom contype="1" conaffinity="0" condim="3" rgba="0.7 0.7 0.75 1" group="1"/>
    </default>
    <default class="sole">
      <geom contype="1" conaffinity="0" condim="4" priority="1" friction="1.0 {SOLE_TORSION:g} 0.001" solref="{SOLE_TIMECONST:g} 1" solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.25 1" group="1"/>
    </default>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 {hip_z:.3f}">
      <freejoint name="root"/>
      <inertial pos="0 0 0.05" mass="12" diaginertia="0.12 0.08 0.12"/>
      <geom name="pelvis_geom" type="box" pos="0 0 0.05" size="0.10 0.16 0.07" class="body"/>
      <site name="rmt" pos="0 0 {L['l7']:.3f}" size="0.01"/>
      <body name="torso" pos="0 0 0.12">
        <joint name="pelvis_yaw" axis="0 0 1" range="-0.6 0.6"/>
        <joint name="pelvis_roll" axis="1 0 0" range="-0.3 0.3"/>
        <inertial pos="0 0 0.35" mass="24" diaginertia="0.9 0.75 0.35"/>
        <geom name="torso_geom" type="box" pos="0 0 0.18" size="0.11 0.17 0.16" class="body"/>
        <site name="imu" pos="0 0 0.10" size="0.01"/>
        <body name="head" pos="0 0 0.42">
          <joint name="head_yaw" axis="0 0 1" range="-1.2 1.2"/>
          <joint name="head_pitch" axis="0 1 0" range="-0.5 0.5"/>
          <inertial pos="0 0 0.12" mass="2" diaginertia="0.012 0.012 0.008"/>
          <geom name="head_geom" type="box" pos="0 0 0.14" size="0.08 0.09 0.14" class="body"/>
        </body>{arm("left", 1)}{arm("right", -1)}
      </body>{leg("left", 1)}{leg("right", -1)}
    </body>
  </worldbody>
  <keyframe>
    <!-- Standing, feet flat, knees bent by 0.5 rad: hip pitch -0.25, ankle pitch -0.25. -->
    <key name="home" qpos="''' + home_qpos + '''" ctrl="''' + home_ctrl + '''"/>
  </keyframe>
''' + ("  <equality>\n" + "\n".join(f'    <joint name="{n}" joint1="{n}" class="pad"/>' for n in PADS) + "\n  </equality>\n" if PADS else "") + '''  <actuator>
''' + "\n".join(f'    <position name="{n}" joint="{n}"{actuator_class(n)}/>' for n in names) + '''
  </actuator>
  <sensor>
    <force name="left_ankle_force" site="left_ft_site"/>
    <torque name="left_ankle_torque" site="left_ft_site"/>
    <force name="right_ankle_force" site="right_ft_site"/>
    <torque name="right_ankle_torque" site="right_ft_site"/>
    <framequat name="imu_orientation" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accelerometer" site="imu"/>
    <touch name="left_switch_heel_left" site="left_switch_heel_left"/>\n    <touch name="left_switch_heel_right" site="left_switch_heel_right"/>\n    <touch name="left_switch_toe_left" site="left_switch_toe_left"/>\n    <touch name="left_switch_toe_right" site="left_switch_toe_right"/>\n    <touch name="right_switch_heel_left" site="right_switch_heel_left"/>\n    <touch name="right_switch_heel_right" site="right_switch_heel_right"/>\n    <touch name="right_switch_toe_left" site="right_switch_toe_left"/>\n    <touch name="right_switch_toe_right" site="right_switch_toe_right"/>
''' + "\n".join(f'    <jointpos name="{n}_pos" joint="{n}"/>' for n in sensed) + "\n" + "\n".join(f'    <jointvel name="{n}_vel" joint="{n}"/>' for n in sensed) + '''
  </sensor>
</mujoco>
'''
    open(os.path.join(os.path.dirname(os.path.abspath(__file__)), filename), "w").write(xml)

import os
write(False, "lola.xml")
write(True, "lola_elastic.xml")
