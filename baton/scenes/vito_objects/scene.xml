<mujoco model="vito_objects">
  <!--
  A Vito-like dual-arm robot (Centro E. Piaggio's Vito: two KUKA LWR 4+ arms on a torso),
  a table and three objects (a 5 x 5 x 15 cm box, a sphere of 4 cm radius, a cylinder:
  the Vito scene, baton/scenes/vito, with two more objects). Primitives only, so the collision model (python-fcl) and the IK
  model (mink) are built from exactly these geoms.

  World frame: z up, the robot faces +x, the left arm is on +y. Floor at z = 0; table top at
  z = 0.70 (site table_surface: origin at the centre of the top, z along its normal).

  Arms: 7 revolute joints (z y z y z y z in the link frames) with LWR 4+ lengths: base to J2
  0.31 m, J2 to J4 0.40 m, J4 to J6 0.39 m, J6 to flange 0.078 m, and LWR limits
  (+-170 deg for J1 J3 J5 J7, +-120 deg for J2 J4 J6). The arm bases sit on the torso's
  shoulders at (-0.05, +-0.17, 1.15) with their J1 axis tilted forward and down,
  (0.4, +-0.9, -0.15), so both arms reach the middle of the table. The left arm mirrors the
  right one: q_left = (-q1, q2, -q3, q4, -q5, q6, -q7) mirrors q_right.
  Links carry gravity compensation (gravcomp), position actuators on every arm joint.

  Hands: a parallel gripper on each flange (palm box and two slide-joint finger pads, one
  position actuator per finger; ctrl 0 = open, 55 mm inner gap each side of the centre; ctrl
  0.05 = closed; a 70 mm cylinder stops the fingers at about 0.02).
  End-effector frame: site <side>_ee, origin midway between the finger pads, 15 mm back from
  the fingertips (85 mm from the flange); z along the approach direction (flange towards
  fingertips); x along the finger closing axis; y = z cross x.
  -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10" noslip_iterations="10">
    <flag multiccd="enable"/>
  </option>
  <default>
    <default class="arm">
      <joint type="hinge" armature="0.1" damping="1"/>
    </default>
    <default class="wrist">
      <joint type="hinge" armature="0.05" damping="0.5"/>
    </default>
    <default class="link">
      <geom type="capsule" rgba="0.9 0.5 0.1 1" contype="1" conaffinity="1" condim="3"/>
    </default>
    <default class="pad">
      <geom type="box" rgba="0.2 0.2 0.2 1" friction="1.5 0.02 0.001" condim="4" solref="0.005 1"/>
    </default>
    <default class="finger">
      <joint type="slide" range="0 0.05" armature="0.01" damping="2"/>
      <position kp="1000" dampratio="1" ctrlrange="0 0.05" forcerange="-40 40"/>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" rgba="0.8 0.8 0.8 1"/>
    <body name="torso">
      <geom name="pedestal" type="box" pos="-0.15 0 0.45" size="0.12 0.12 0.45" rgba="0.3 0.3 0.35 1"/>
      <geom name="chest" type="box" pos="-0.10 0 1.10" size="0.10 0.15 0.22" rgba="0.3 0.3 0.35 1"/>
      <geom name="head" type="sphere" pos="-0.10 0 1.45" size="0.09" rgba="0.3 0.3 0.35 1"/>

    <body name="left_base" pos="-0.0500 0.1700 1.1500" zaxis="0.4000 0.9000 -0.1500">
      <geom name="left_base" class="link" type="cylinder" fromto="0 0 0 0 0 0.11" size="0.07"/>
      <body name="left_link1" pos="0 0 0.11" gravcomp="1">
        <inertial pos="0 0 0.1" mass="2.7" diaginertia="0.02 0.02 0.005"/>
        <joint name="left_j1" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
        <geom name="left_link1" class="link" fromto="0 0 0 0 0 0.20" size="0.065"/>
        <body name="left_link2" pos="0 0 0.20" gravcomp="1">
          <inertial pos="0 0 0.1" mass="2.7" diaginertia="0.02 0.02 0.005"/>
          <joint name="left_j2" class="arm" axis="0 1 0" range="-2.0944 2.0944"/>
          <geom name="left_link2" class="link" fromto="0 0 0 0 0 0.20" size="0.065"/>
          <body name="left_link3" pos="0 0 0.20" gravcomp="1">
            <inertial pos="0 0 0.1" mass="2.5" diaginertia="0.02 0.02 0.005"/>
            <joint name="left_j3" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
            <geom name="left_link3" class="link" fromto="0 0 0 0 0 0.20" size="0.06"/>
            <body name="left_link4" pos="0 0 0.20" gravcomp="1">
              <inertial pos="0 0 0.1" mass="2.5" diaginertia="0.02 0.02 0.005"/>
              <joint name="left_j4" class="arm" axis="0 1 0" range="-2.0944 2.0944"/>
              <geom name="left_link4" class="link" fromto="0 0 0 0 0 0.20" size="0.06"/>
              <body name="left_link5" pos="0 0 0.20" gravcomp="1">
                <inertial pos="0 0 0.08" mass="1.7" diaginertia="0.01 0.01 0.003"/>
                <joint name="left_j5" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
                <geom name="left_link5" class="link" fromto="0 0 0 0 0 0.13" size="0.055"/>
                <body name="left_link6" pos="0 0 0.19" gravcomp="1">
                  <inertial pos="0 0 0" mass="1.6" diaginertia="0.005 0.005 0.004"/>
                  <joint name="left_j6" class="wrist" axis="0 1 0" range="-2.0944 2.0944"/>
                  <geom name="left_link6" class="link" type="sphere" size="0.05"/>
                  <body name="left_link7" pos="0 0 0.05" gravcomp="1">
                    <inertial pos="0 0 0.01" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
                    <joint name="left_j7" class="wrist" axis="0 0 1" range="-2.9671 2.9671"/>
                    <geom name="left_link7" class="link" type="cylinder" fromto="0 0 0 0 0 0.028" size="0.04"/>
                    <body name="left_hand" pos="0 0 0.028" gravcomp="1">
                      <inertial pos="0 0 0.02" mass="0.5" diaginertia="0.001 0.001 0.001"/>
                      <geom name="left_palm" class="link" type="box" pos="0 0 0.02" size="0.07 0.025 0.02"/>
                      <site name="left_ee" pos="0 0 0.085" size="0.008" rgba="1 0.2 0.2 1"/>
                      <body name="left_finger_a" pos="0.061 0 0.07" gravcomp="1">
                        <inertial pos="0 0 0" mass="0.05" diaginertia="2e-5 2e-5 2e-5"/>
                        <joint name="left_finger_a" class="finger" axis="-1 0 0"/>
                        <geom name="left_finger_a" class="pad" size="0.006 0.012 0.03"/>
                      </body>
                      <body name="left_finger_b" pos="-0.061 0 0.07" gravcomp="1">
                        <inertial pos="0 0 0" mass="0.05" diaginertia="2e-5 2e-5 2e-5"/>
                        <joint name="left_finger_b" class="finger" axis="1 0 0"/>
                        <geom name="left_finger_b" class="pad" size="0.006 0.012 0.03"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <body name="right_base" pos="-0.0500 -0.1700 1.1500" zaxis="0.4000 -0.9000 -0.1500">
      <geom name="right_base" class="link" type="cylinder" fromto="0 0 0 0 0 0.11" size="0.07"/>
      <body name="right_link1" pos="0 0 0.11" gravcomp="1">
        <inertial pos="0 0 0.1" mass="2.7" diaginertia="0.02 0.02 0.005"/>
        <joint name="right_j1" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
        <geom name="right_link1" class="link" fromto="0 0 0 0 0 0.20" size="0.065"/>
        <body name="right_link2" pos="0 0 0.20" gravcomp="1">
          <inertial pos="0 0 0.1" mass="2.7" diaginertia="0.02 0.02 0.005"/>
          <joint name="right_j2" class="arm" axis="0 1 0" range="-2.0944 2.0944"/>
          <geom name="right_link2" class="link" fromto="0 0 0 0 0 0.20" size="0.065"/>
          <body name="right_link3" pos="0 0 0.20" gravcomp="1">
            <inertial pos="0 0 0.1" mass="2.5" diaginertia="0.02 0.02 0.005"/>
            <joint name="right_j3" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
            <geom name="right_link3" class="link" fromto="0 0 0 0 0 0.20" size="0.06"/>
            <body name="right_link4" pos="0 0 0.20" gravcomp="1">
              <inertial pos="0 0 0.1" mass="2.5" diaginertia="0.02 0.02 0.005"/>
              <joint name="right_j4" class="arm" axis="0 1 0" range="-2.0944 2.0944"/>
              <geom name="right_link4" class="link" fromto="0 0 0 0 0 0.20" size="0.06"/>
              <body name="right_link5" pos="0 0 0.20" gravcomp="1">
                <inertial pos="0 0 0.08" mass="1.7" diaginertia="0.01 0.01 0.003"/>
                <joint name="right_j5" class="arm" axis="0 0 1" range="-2.9671 2.9671"/>
                <geom name="right_link5" class="link" fromto="0 0 0 0 0 0.13" size="0.055"/>
                <body name="right_link6" pos="0 0 0.19" gravcomp="1">
                  <inertial pos="0 0 0" mass="1.6" diaginertia="0.005 0.005 0.004"/>
                  <joint name="right_j6" class="wrist" axis="0 1 0" range="-2.0944 2.0944"/>
                  <geom name="right_link6" class="link" type="sphere" size="0.05"/>
                  <body name="right_link7" pos="0 0 0.05" gravcomp="1">
                    <inertial pos="0 0 0.01" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
                    <joint name="right_j7" class="wrist" axis="0 0 1" range="-2.9671 2.9671"/>
                    <geom name="right_link7" class="link" type="cylinder" fromto="0 0 0 0 0 0.028" size="0.04"/>
                    <body name="right_hand" pos="0 0 0.028" gravcomp="1">
                      <inertial pos="0 0 0.02" mass="0.5" diaginertia="0.001 0.001 0.001"/>
                      <geom name="right_palm" class="link" type="box" pos="0 0 0.02" size="0.07 0.025 0.02"/>
                      <site name="right_ee" pos="0 0 0.085" size="0.008" rgba="1 0.2 0.2 1"/>
                      <body name="right_finger_a" pos="0.061 0 0.07" gravcomp="1">
                        <inertial pos="0 0 0" mass="0.05" diaginertia="2e-5 2e-5 2e-5"/>
                        <joint name="right_finger_a" class="finger" axis="-1 0 0"/>
                        <geom name="right_finger_a" class="pad" size="0.006 0.012 0.03"/>
                      </body>
                      <body name="right_finger_b" pos="-0.061 0 0.07" gravcomp="1">
                        <inertial pos="0 0 0" mass="0.05" diaginertia="2e-5 2e-5 2e-5"/>
                        <joint name="right_finger_b" class="finger" axis="1 0 0"/>
                        <geom name="right_finger_b" class="pad" size="0.006 0.012 0.03"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    </body>
    <body name="table" pos="0.60 0 0">
      <geom name="table_top" type="box" pos="0 0 0.68" size="0.35 0.65 0.02" rgba="0.6 0.45 0.3 1" friction="0.8 0.01 0.001"/>
      <geom name="table_leg_1" type="box" pos="0.3 0.6 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_2" type="box" pos="0.3 -0.6 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_3" type="box" pos="-0.3 0.6 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_4" type="box" pos="-0.3 -0.6 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <site name="table_surface" pos="0 0 0.70" size="0.01"/>
    </body>
    <body name="box" pos="0.55 0.25 0.775">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.025 0.025 0.075" mass="0.3" rgba="0.9 0.5 0.1 1" friction="1 0.01 0.001" condim="6" solref="0.005 1"/>
    </body>
    <body name="sphere" pos="0.72 -0.05 0.74">
      <freejoint name="sphere"/>
      <geom name="sphere" type="sphere" size="0.04" mass="0.2" rgba="0.2 0.7 0.3 1" friction="1 0.01 0.001" condim="6" solref="0.005 1"/>
    </body>
    <body name="cylinder" pos="0.55 -0.25 0.80">
      <freejoint name="cylinder"/>
      <geom name="cylinder" type="cylinder" size="0.035 0.10" mass="0.3" rgba="0.1 0.4 0.9 1" friction="1 0.01 0.001" condim="6" solref="0.005 1"/>
    </body>
  </worldbody>
  <contact>
    <!-- the arm bases are welded to the world, so MuJoCo's parent-child filter does not apply -->
    <exclude body1="left_base" body2="left_link1"/>
    <exclude body1="right_base" body2="right_link1"/>
  </contact>
  <equality>
    <!-- parallel grippers: the two fingers of a hand move together (rack and pinion) -->
    <joint name="left_fingers" joint1="left_finger_b" joint2="left_finger_a" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="right_fingers" joint1="right_finger_b" joint2="right_finger_a" polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <position name="left_j1" joint="left_j1" kp="15000" dampratio="0.7" forcerange="-176 176" ctrlrange="-2.9671 2.9671"/>
    <position name="left_j2" joint="left_j2" kp="15000" dampratio="0.7" forcerange="-176 176" ctrlrange="-2.0944 2.0944"/>
    <position name="left_j3" joint="left_j3" kp="7500" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.9671 2.9671"/>
    <position name="left_j4" joint="left_j4" kp="7500" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.0944 2.0944"/>
    <position name="left_j5" joint="left_j5" kp="4000" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.9671 2.9671"/>
    <position name="left_j6" joint="left_j6" kp="2500" dampratio="0.7" forcerange="-38 38" ctrlrange="-2.0944 2.0944"/>
    <position name="left_j7" joint="left_j7" kp="1500" dampratio="0.7" forcerange="-38 38" ctrlrange="-2.9671 2.9671"/>
    <position name="left_finger_a" joint="left_finger_a" class="finger"/>
    <position name="left_finger_b" joint="left_finger_b" class="finger"/>
    <position name="right_j1" joint="right_j1" kp="15000" dampratio="0.7" forcerange="-176 176" ctrlrange="-2.9671 2.9671"/>
    <position name="right_j2" joint="right_j2" kp="15000" dampratio="0.7" forcerange="-176 176" ctrlrange="-2.0944 2.0944"/>
    <position name="right_j3" joint="right_j3" kp="7500" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.9671 2.9671"/>
    <position name="right_j4" joint="right_j4" kp="7500" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.0944 2.0944"/>
    <position name="right_j5" joint="right_j5" kp="4000" dampratio="0.7" forcerange="-100 100" ctrlrange="-2.9671 2.9671"/>
    <position name="right_j6" joint="right_j6" kp="2500" dampratio="0.7" forcerange="-38 38" ctrlrange="-2.0944 2.0944"/>
    <position name="right_j7" joint="right_j7" kp="1500" dampratio="0.7" forcerange="-38 38" ctrlrange="-2.9671 2.9671"/>
    <position name="right_finger_a" joint="right_finger_a" class="finger"/>
    <position name="right_finger_b" joint="right_finger_b" class="finger"/>
  </actuator>
  <keyframe>
    <!-- arms raised beside the table (hands 40 cm above it, outside the workspaces), hands
         open, cylinder standing upright on the right part of the table -->
    <key name="home" qpos="1.26 -0.92 -1.62 1.92 -2.29 -1.26 -0.73 0 0  -1.26 -0.92 1.62 1.92 2.29 -1.26 0.73 0 0  0.55 0.25 0.775 1 0 0 0  0.72 -0.05 0.74 1 0 0 0  0.55 -0.25 0.80 1 0 0 0"
         ctrl="1.26 -0.92 -1.62 1.92 -2.29 -1.26 -0.73 0 0  -1.26 -0.92 1.62 1.92 2.29 -1.26 0.73 0 0"/>
  </keyframe>
</mujoco>
