<!-- LOLA (TUM), 24 actuated DoF, 1.80 m, 60 kg: a model for the wpg testbed.
     Lengths of the sagittal leg chain, foot geometry and masses agree with
     models/lola/robot.yaml (tested): toe tip -> toe joint (l1 = 0.02, l2 = 0.08),
     toe joint -> ankle (l3 = 0.126, l4 = 0.08), shank l5 = 0.44, thigh l6 = 0.44,
     hip -> RMT l7 = 0.2 (site "rmt"). Masses: feet 3 kg each (heel body 2.2 + ankle link
     0.2 + toe 0.6), everything else 54 kg, most of it in pelvis and upper body (estimates). -->
<mujoco model="lola">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicit" cone="elliptic" impratio="10">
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
      <joint damping="0" armature="0.2"/>
      <position kp="10000" kv="100" forcerange="-400 400"/>
    </default>
    <default class="elastic_leg">
      <joint damping="0" armature="0.2"/>
      <position kp="30000" kv="100" forcerange="-400 400"/>
    </default>
    <default class="spring">
      <joint damping="40" armature="0.002" limited="false"/>
    </default>
    <default class="pad">
      <joint type="slide" axis="0 0 1" damping="0" armature="0" limited="false"/>
      <equality solref="0.002 1" solimp="0.99 0.99 0.001"/>
    </default>
    <default class="arm">
      <joint damping="1" armature="0.02"/>
    </default>
    <default class="body">
      <geom contype="1" conaffinity="0" condim="3" rgba="0.7 0.7 0.75 1" group="1"/>
    </default>
    <default class="sole">
      <geom contype="1" conaffinity="0" condim="4" priority="1" friction="1.0 0.02 0.001" solref="0.012 1" solimp="0.95 0.99 0.001" rgba="0.2 0.2 0.25 1" group="1"/>
    </default>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 0.980">
      <freejoint name="root"/>
      <inertial pos="0 0 0.05" mass="12" diaginertia="0.12 0.08 0.12"/>
      <geom name="pelvis_geom" type="box" pos="0 0 0.05" size="0.10 0.16 0.07" class="body"/>
      <site name="rmt" pos="0 0 0.200" size="0.01"/>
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
        </body>
        <body name="left_upper_arm" pos="0 0.22 0.30">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-2.0 2.0" class="arm"/>
          <joint name="left_shoulder_roll" axis="1 0 0" range="-1.5 0.2" class="arm"/>
          <inertial pos="0 0 -0.13" mass="1.5" diaginertia="0.01 0.01 0.002"/>
          <geom name="left_upper_arm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.26" size="0.04" class="body"/>
          <body name="left_forearm" pos="0 0 -0.28">
            <joint name="left_elbow" axis="0 1 0" range="-2.2 0" class="arm"/>
            <inertial pos="0 0 -0.12" mass="1.0" diaginertia="0.006 0.006 0.001"/>
            <geom name="left_forearm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.24" size="0.035" class="body"/>
          </body>
        </body>
        <body name="right_upper_arm" pos="0 -0.22 0.30">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-2.0 2.0" class="arm"/>
          <joint name="right_shoulder_roll" axis="1 0 0" range="-0.2 1.5" class="arm"/>
          <inertial pos="0 0 -0.13" mass="1.5" diaginertia="0.01 0.01 0.002"/>
          <geom name="right_upper_arm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.26" size="0.04" class="body"/>
          <body name="right_forearm" pos="0 0 -0.28">
            <joint name="right_elbow" axis="0 1 0" range="-2.2 0" class="arm"/>
            <inertial pos="0 0 -0.12" mass="1.0" diaginertia="0.006 0.006 0.001"/>
            <geom name="right_forearm_geom" type="capsule" fromto="0 0 -0.02 0 0 -0.24" size="0.035" class="body"/>
          </body>
        </body>
      </body>
      <body name="left_hip_yaw_link" pos="0 0.100 0">
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.5 0.5" class="elastic_leg"/><joint name="left_hip_yaw_spring" axis="0 0 1" class="spring" stiffness="30000"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        <body name="left_hip_roll_link">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.4 0.4" class="elastic_leg"/><joint name="left_hip_roll_spring" axis="1 0 0" class="spring" stiffness="30000"/>
          <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
          <body name="left_thigh">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.50 0.50" class="elastic_leg"/><joint name="left_hip_pitch_spring" axis="0 1 0" class="spring" stiffness="30000"/>
            <inertial pos="0 0 -0.18" mass="2.5" diaginertia="0.045 0.045 0.006"/>
            <geom name="left_thigh_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.05" class="body" contype="3" conaffinity="4"/>
            <body name="left_shank" pos="0 0 -0.440">
              <joint name="left_knee" axis="0 1 0" range="0 2.2" class="elastic_leg"/><joint name="left_knee_spring" axis="0 1 0" class="spring" stiffness="30000"/>
              <inertial pos="0 0 -0.18" mass="2.0" diaginertia="0.035 0.035 0.004"/>
              <geom name="left_shank_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.04" class="body" contype="3" conaffinity="4"/>
              <body name="left_ankle_link" pos="0 0 -0.440">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-0.90 0.60" class="elastic_leg"/><joint name="left_ankle_pitch_spring" axis="0 1 0" class="spring" stiffness="20000"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <body name="left_foot">
                  <joint name="left_ankle_roll" axis="1 0 0" range="-0.35 0.35" class="elastic_leg"/><joint name="left_ankle_roll_spring" axis="1 0 0" class="spring" stiffness="20000"/>
                  <site name="left_ft_site" pos="0 0 0" size="0.01"/>
                  <inertial pos="0.02 0 -0.06" mass="2" diaginertia="0.006 0.012 0.015"/>
                  <site name="left_sole_site" pos="0.068 0 -0.100" size="0.005"/>
                  <body name="left_heel_pad" pos="0.023 0 -0.090">
                    <joint name="left_heel_pad" class="pad"/>
                    <inertial pos="0 0 0" mass="0.2" diaginertia="0.000433 0.000583 0.001"/>
                    <geom name="left_heel_geom" type="box" size="0.093 0.080 0.010" class="sole" contype="3" conaffinity="4"/>
                    <site name="left_switch_heel_left" pos="-0.093 0.080 -0.010" size="0.02" group="4"/>
                    <site name="left_switch_heel_right" pos="-0.093 -0.080 -0.010" size="0.02" group="4"/>
                  </body>
                  <body name="left_toe" pos="0.126 0 -0.080">
                    <joint name="left_toe" axis="0 1 0" range="-0.9 0.3" class="leg"/>
                    <inertial pos="0.04 0 -0.01" mass="0.5" diaginertia="0.0005 0.0005 0.0008"/>
                    <site name="left_toe_tip_site" pos="0.080 0 -0.020" size="0.005"/>
                    <body name="left_toe_pad" pos="0.040 0 -0.010">
                      <joint name="left_toe_pad" class="pad"/>
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.000217 5.67e-05 0.000267"/>
                      <geom name="left_toe_geom" type="box" size="0.040 0.080 0.010" class="sole" contype="3" conaffinity="4"/>
                      <site name="left_switch_toe_left" pos="0.040 0.080 -0.010" size="0.02" group="4"/>
                      <site name="left_switch_toe_right" pos="0.040 -0.080 -0.010" size="0.02" group="4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_yaw_link" pos="0 -0.100 0">
        <joint name="right_hip_yaw" axis="0 0 1" range="-0.5 0.5" class="elastic_leg"/><joint name="right_hip_yaw_spring" axis="0 0 1" class="spring" stiffness="30000"/>
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        <body name="right_hip_roll_link">
          <joint name="right_hip_roll" axis="1 0 0" range="-0.4 0.4" class="elastic_leg"/><joint name="right_hip_roll_spring" axis="1 0 0" class="spring" stiffness="30000"/>
          <inertial pos="0 0 0" mass="0.5" diaginertia="0.001 0.001 0.001"/>
          <body name="right_thigh">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.50 0.50" class="elastic_leg"/><joint name="right_hip_pitch_spring" axis="0 1 0" class="spring" stiffness="30000"/>
            <inertial pos="0 0 -0.18" mass="2.5" diaginertia="0.045 0.045 0.006"/>
            <geom name="right_thigh_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.05" class="body" contype="5" conaffinity="2"/>
            <body name="right_shank" pos="0 0 -0.440">
              <joint name="right_knee" axis="0 1 0" range="0 2.2" class="elastic_leg"/><joint name="right_knee_spring" axis="0 1 0" class="spring" stiffness="30000"/>
              <inertial pos="0 0 -0.18" mass="2.0" diaginertia="0.035 0.035 0.004"/>
              <geom name="right_shank_geom" type="capsule" fromto="0 0 -0.03 0 0 -0.41" size="0.04" class="body" contype="5" conaffinity="2"/>
              <body name="right_ankle_link" pos="0 0 -0.440">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-0.90 0.60" class="elastic_leg"/><joint name="right_ankle_pitch_spring" axis="0 1 0" class="spring" stiffness="20000"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                <body name="right_foot">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-0.35 0.35" class="elastic_leg"/><joint name="right_ankle_roll_spring" axis="1 0 0" class="spring" stiffness="20000"/>
                  <site name="right_ft_site" pos="0 0 0" size="0.01"/>
                  <inertial pos="0.02 0 -0.06" mass="2" diaginertia="0.006 0.012 0.015"/>
                  <site name="right_sole_site" pos="0.068 0 -0.100" size="0.005"/>
                  <body name="right_heel_pad" pos="0.023 0 -0.090">
                    <joint name="right_heel_pad" class="pad"/>
                    <inertial pos="0 0 0" mass="0.2" diaginertia="0.000433 0.000583 0.001"/>
                    <geom name="right_heel_geom" type="box" size="0.093 0.080 0.010" class="sole" contype="5" conaffinity="2"/>
                    <site name="right_switch_heel_left" pos="-0.093 0.080 -0.010" size="0.02" group="4"/>
                    <site name="right_switch_heel_right" pos="-0.093 -0.080 -0.010" size="0.02" group="4"/>
                  </body>
                  <body name="right_toe" pos="0.126 0 -0.080">
                    <joint name="right_toe" axis="0 1 0" range="-0.9 0.3" class="leg"/>
                    <inertial pos="0.04 0 -0.01" mass="0.5" diaginertia="0.0005 0.0005 0.0008"/>
                    <site name="right_toe_tip_site" pos="0.080 0 -0.020" size="0.005"/>
                    <body name="right_toe_pad" pos="0.040 0 -0.010">
                      <joint name="right_toe_pad" class="pad"/>
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.000217 5.67e-05 0.000267"/>
                      <geom name="right_toe_geom" type="box" size="0.040 0.080 0.010" class="sole" contype="5" conaffinity="2"/>
                      <site name="right_switch_toe_left" pos="0.040 0.080 -0.010" size="0.02" group="4"/>
                      <site name="right_switch_toe_right" pos="0.040 -0.080 -0.010" size="0.02" group="4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <keyframe>
    <!-- Standing, feet flat, knees bent by 0.5 rad: hip pitch -0.25, ankle pitch -0.25. -->
    <key name="home" qpos="0 0 0.952643 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.25 0 0.5 0 -0.25 0 0 0 0 0 0 0 0 0 0 -0.25 0 0.5 0 -0.25 0 0 0 0 0 0" ctrl="0 0 -0.25 0.5 -0.25 0 0 0 0 -0.25 0.5 -0.25 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
  <equality>
    <joint name="left_heel_pad" joint1="left_heel_pad" class="pad"/>
    <joint name="left_toe_pad" joint1="left_toe_pad" class="pad"/>
    <joint name="right_heel_pad" joint1="right_heel_pad" class="pad"/>
    <joint name="right_toe_pad" joint1="right_toe_pad" class="pad"/>
  </equality>
  <actuator>
    <position name="left_hip_yaw" joint="left_hip_yaw" class="elastic_leg"/>
    <position name="left_hip_roll" joint="left_hip_roll" class="elastic_leg"/>
    <position name="left_hip_pitch" joint="left_hip_pitch" class="elastic_leg"/>
    <position name="left_knee" joint="left_knee" class="elastic_leg"/>
    <position name="left_ankle_pitch" joint="left_ankle_pitch" class="elastic_leg"/>
    <position name="left_ankle_roll" joint="left_ankle_roll" class="elastic_leg"/>
    <position name="left_toe" joint="left_toe" class="leg"/>
    <position name="right_hip_yaw" joint="right_hip_yaw" class="elastic_leg"/>
    <position name="right_hip_roll" joint="right_hip_roll" class="elastic_leg"/>
    <position name="right_hip_pitch" joint="right_hip_pitch" class="elastic_leg"/>
    <position name="right_knee" joint="right_knee" class="elastic_leg"/>
    <position name="right_ankle_pitch" joint="right_ankle_pitch" class="elastic_leg"/>
    <position name="right_ankle_roll" joint="right_ankle_roll" class="elastic_leg"/>
    <position name="right_toe" joint="right_toe" class="leg"/>
    <position name="pelvis_yaw" joint="pelvis_yaw"/>
    <position name="pelvis_roll" joint="pelvis_roll"/>
    <position name="left_shoulder_pitch" joint="left_shoulder_pitch"/>
    <position name="left_shoulder_roll" joint="left_shoulder_roll"/>
    <position name="left_elbow" joint="left_elbow"/>
    <position name="right_shoulder_pitch" joint="right_shoulder_pitch"/>
    <position name="right_shoulder_roll" joint="right_shoulder_roll"/>
    <position name="right_elbow" joint="right_elbow"/>
    <position name="head_yaw" joint="head_yaw"/>
    <position name="head_pitch" joint="head_pitch"/>
  </actuator>
  <sensor>
    <force name="left_ankle_force" site="left_ft_site"/>
    <torque name="left_ankle_torque" site="left_ft_site"/>
    <force name="right_ankle_force" site="right_ft_site"/>
    <torque name="right_ankle_torque" site="right_ft_site"/>
    <framequat name="imu_orientation" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accelerometer" site="imu"/>
    <touch name="left_switch_heel_left" site="left_switch_heel_left"/>
    <touch name="left_switch_heel_right" site="left_switch_heel_right"/>
    <touch name="left_switch_toe_left" site="left_switch_toe_left"/>
    <touch name="left_switch_toe_right" site="left_switch_toe_right"/>
    <touch name="right_switch_heel_left" site="right_switch_heel_left"/>
    <touch name="right_switch_heel_right" site="right_switch_heel_right"/>
    <touch name="right_switch_toe_left" site="right_switch_toe_left"/>
    <touch name="right_switch_toe_right" site="right_switch_toe_right"/>
    <jointpos name="left_hip_yaw_pos" joint="left_hip_yaw"/>
    <jointpos name="left_hip_roll_pos" joint="left_hip_roll"/>
    <jointpos name="left_hip_pitch_pos" joint="left_hip_pitch"/>
    <jointpos name="left_knee_pos" joint="left_knee"/>
    <jointpos name="left_ankle_pitch_pos" joint="left_ankle_pitch"/>
    <jointpos name="left_ankle_roll_pos" joint="left_ankle_roll"/>
    <jointpos name="left_toe_pos" joint="left_toe"/>
    <jointpos name="right_hip_yaw_pos" joint="right_hip_yaw"/>
    <jointpos name="right_hip_roll_pos" joint="right_hip_roll"/>
    <jointpos name="right_hip_pitch_pos" joint="right_hip_pitch"/>
    <jointpos name="right_knee_pos" joint="right_knee"/>
    <jointpos name="right_ankle_pitch_pos" joint="right_ankle_pitch"/>
    <jointpos name="right_ankle_roll_pos" joint="right_ankle_roll"/>
    <jointpos name="right_toe_pos" joint="right_toe"/>
    <jointpos name="pelvis_yaw_pos" joint="pelvis_yaw"/>
    <jointpos name="pelvis_roll_pos" joint="pelvis_roll"/>
    <jointpos name="left_shoulder_pitch_pos" joint="left_shoulder_pitch"/>
    <jointpos name="left_shoulder_roll_pos" joint="left_shoulder_roll"/>
    <jointpos name="left_elbow_pos" joint="left_elbow"/>
    <jointpos name="right_shoulder_pitch_pos" joint="right_shoulder_pitch"/>
    <jointpos name="right_shoulder_roll_pos" joint="right_shoulder_roll"/>
    <jointpos name="right_elbow_pos" joint="right_elbow"/>
    <jointpos name="head_yaw_pos" joint="head_yaw"/>
    <jointpos name="head_pitch_pos" joint="head_pitch"/>
    <jointpos name="left_hip_yaw_spring_pos" joint="left_hip_yaw_spring"/>
    <jointpos name="left_hip_roll_spring_pos" joint="left_hip_roll_spring"/>
    <jointpos name="left_hip_pitch_spring_pos" joint="left_hip_pitch_spring"/>
    <jointpos name="left_knee_spring_pos" joint="left_knee_spring"/>
    <jointpos name="left_ankle_pitch_spring_pos" joint="left_ankle_pitch_spring"/>
    <jointpos name="left_ankle_roll_spring_pos" joint="left_ankle_roll_spring"/>
    <jointpos name="right_hip_yaw_spring_pos" joint="right_hip_yaw_spring"/>
    <jointpos name="right_hip_roll_spring_pos" joint="right_hip_roll_spring"/>
    <jointpos name="right_hip_pitch_spring_pos" joint="right_hip_pitch_spring"/>
    <jointpos name="right_knee_spring_pos" joint="right_knee_spring"/>
    <jointpos name="right_ankle_pitch_spring_pos" joint="right_ankle_pitch_spring"/>
    <jointpos name="right_ankle_roll_spring_pos" joint="right_ankle_roll_spring"/>
    <jointvel name="left_hip_yaw_vel" joint="left_hip_yaw"/>
    <jointvel name="left_hip_roll_vel" joint="left_hip_roll"/>
    <jointvel name="left_hip_pitch_vel" joint="left_hip_pitch"/>
    <jointvel name="left_knee_vel" joint="left_knee"/>
    <jointvel name="left_ankle_pitch_vel" joint="left_ankle_pitch"/>
    <jointvel name="left_ankle_roll_vel" joint="left_ankle_roll"/>
    <jointvel name="left_toe_vel" joint="left_toe"/>
    <jointvel name="right_hip_yaw_vel" joint="right_hip_yaw"/>
    <jointvel name="right_hip_roll_vel" joint="right_hip_roll"/>
    <jointvel name="right_hip_pitch_vel" joint="right_hip_pitch"/>
    <jointvel name="right_knee_vel" joint="right_knee"/>
    <jointvel name="right_ankle_pitch_vel" joint="right_ankle_pitch"/>
    <jointvel name="right_ankle_roll_vel" joint="right_ankle_roll"/>
    <jointvel name="right_toe_vel" joint="right_toe"/>
    <jointvel name="pelvis_yaw_vel" joint="pelvis_yaw"/>
    <jointvel name="pelvis_roll_vel" joint="pelvis_roll"/>
    <jointvel name="left_shoulder_pitch_vel" joint="left_shoulder_pitch"/>
    <jointvel name="left_shoulder_roll_vel" joint="left_shoulder_roll"/>
    <jointvel name="left_elbow_vel" joint="left_elbow"/>
    <jointvel name="right_shoulder_pitch_vel" joint="right_shoulder_pitch"/>
    <jointvel name="right_shoulder_roll_vel" joint="right_shoulder_roll"/>
    <jointvel name="right_elbow_vel" joint="right_elbow"/>
    <jointvel name="head_yaw_vel" joint="head_yaw"/>
    <jointvel name="head_pitch_vel" joint="head_pitch"/>
    <jointvel name="left_hip_yaw_spring_vel" joint="left_hip_yaw_spring"/>
    <jointvel name="left_hip_roll_spring_vel" joint="left_hip_roll_spring"/>
    <jointvel name="left_hip_pitch_spring_vel" joint="left_hip_pitch_spring"/>
    <jointvel name="left_knee_spring_vel" joint="left_knee_spring"/>
    <jointvel name="left_ankle_pitch_spring_vel" joint="left_ankle_pitch_spring"/>
    <jointvel name="left_ankle_roll_spring_vel" joint="left_ankle_roll_spring"/>
    <jointvel name="right_hip_yaw_spring_vel" joint="right_hip_yaw_spring"/>
    <jointvel name="right_hip_roll_spring_vel" joint="right_hip_roll_spring"/>
    <jointvel name="right_hip_pitch_spring_vel" joint="right_hip_pitch_spring"/>
    <jointvel name="right_knee_spring_vel" joint="right_knee_spring"/>
    <jointvel name="right_ankle_pitch_spring_vel" joint="right_ankle_pitch_spring"/>
    <jointvel name="right_ankle_roll_spring_vel" joint="right_ankle_roll_spring"/>
  </sensor>
</mujoco>
