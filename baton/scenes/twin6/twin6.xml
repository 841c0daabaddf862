<mujoco model="twin6">
  <!--
  Twin6: a dual-arm robot with two 6-joint UR-like arms (no redundancy) on one pedestal and a
  two-finger hinge gripper on each flange. Written the way MuJoCo Menagerie models are: this
  file is the robot alone (included by scene.xml), the actuators are unnamed, there is no
  tool site and no keyframe; the binding (binding.yaml) names the tool frame as a body plus
  an offset and the home configuration as joint values.

  World frame: z up, the robot faces +x, the left arm on +y. The pedestal top is at z = 0.70;
  the arm bases stand on it at (0, +-0.30, 0.72), pan axis vertical.

  Arms (angles in radians): shoulder_pan (z), shoulder_lift (y), elbow (y), wrist_1 (y),
  wrist_2 (z), wrist_3 (y), all links pointing up at zero. Lengths: base to shoulder
  0.15 m, upper arm 0.40 m, forearm 0.36 m, wrist_1 to wrist_2 0.10 m, wrist_2 to wrist_3
  0.095 m, wrist_3 to flange 0.075 m; the lateral offsets (0.13, -0.115, 0.10, 0.075) point
  to the robot's centre, so the left arm mirrors the right one. Limits: +-pi on every
  joint. Links carry gravity compensation; position actuators on every joint.

  Grippers: a palm box and two parallel-link fingers (like a Robotiq 2F): each finger is a
  link on a hinge at the palm's top (x = +-0.045, 40 mm long, leaning 0.35 rad outwards at
  joint zero = open) carrying a pad on a second hinge that an equality turns back by the
  same angle, so the pads stay parallel on their arc; an equality also couples the two
  fingers. One position actuator per finger hinge (ctrl 0 open, 0.9 closed; torque limited
  to 2 N m, about 50 N of grip per pad). The pads are 105 mm apart open, 36 mm closed, and
  grip a 70 mm cylinder at about 0.46 rad, where they have moved only 2 mm along the
  approach. The finger links are visual only; the pads collide. Tool frame (binding): body
  <side>_gripper, offset 0.125 m along its z: midway between the pads, 15 mm back from the
  fingertips when they grip; z along the approach (flange towards fingertips), x along
  the closing axis.
  -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10" noslip_iterations="10">
    <flag multiccd="enable"/>
  </option>
  <default>
    <default class="twin6">
      <joint type="hinge" range="-3.1416 3.1416" armature="0.1" damping="1"/>
      <position ctrlrange="-3.1416 3.1416" dampratio="0.7"/>
      <default class="size3">
        <joint armature="0.1" damping="1"/>
      </default>
      <default class="size1">
        <joint armature="0.05" damping="0.5"/>
      </default>
      <default class="link">
        <geom type="capsule" rgba="0.55 0.6 0.7 1" contype="1" conaffinity="1" condim="3"/>
      </default>
      <default class="visual">
        <geom type="capsule" contype="0" conaffinity="0" group="2" rgba="0.3 0.3 0.3 1"/>
      </default>
      <default class="pad">
        <joint type="hinge" range="-0.9 0" armature="0.001" damping="0.05"/>
        <geom type="box" size="0.006 0.02 0.025" rgba="0.15 0.15 0.15 1" friction="1.5 0.02 0.001" condim="4" solref="0.005 1"/>
      </default>
      <default class="finger">
        <joint type="hinge" range="0 0.9" armature="0.002" damping="0.05"/>
        <position kp="10" dampratio="1" ctrlrange="0 0.9" forcerange="-2 2"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="pedestal" pos="0 0 0.70">
      <geom name="pedestal" type="box" pos="-0.05 0 -0.35" size="0.12 0.42 0.35" rgba="0.3 0.3 0.35 1"/>

    <body name="left_base" pos="0 0.30 0.02" childclass="twin6">
      <geom name="left_base" class="link" type="cylinder" fromto="0 0 0 0 0 0.09" size="0.075"/>
      <body name="left_shoulder_link" pos="0 0 0.15" gravcomp="1">
        <inertial pos="0 0 0" mass="3.7" diaginertia="0.0103 0.0103 0.0067"/>
        <joint name="left_shoulder_pan" class="size3" axis="0 0 1"/>
        <geom name="left_shoulder" class="link" fromto="0 0 -0.05 0 0 0.05" size="0.06"/>
        <body name="left_upper_arm_link" pos="0 -0.130 0" gravcomp="1">
          <inertial pos="0 0 0.2" mass="8.4" diaginertia="0.134 0.134 0.0151"/>
          <joint name="left_shoulder_lift" class="size3" axis="0 1 0"/>
          <geom name="left_upper_arm" class="link" fromto="0 0 0 0 0 0.40" size="0.055"/>
          <body name="left_forearm_link" pos="0 0.115 0.40" gravcomp="1">
            <inertial pos="0 0 0.18" mass="2.3" diaginertia="0.031 0.031 0.004"/>
            <joint name="left_elbow" class="size3" axis="0 1 0"/>
            <geom name="left_forearm" class="link" fromto="0 0 0 0 0 0.36" size="0.045"/>
            <body name="left_wrist_1_link" pos="0 0 0.36" gravcomp="1">
              <inertial pos="0 -0.050 0" mass="1.2" diaginertia="0.0026 0.0026 0.0022"/>
              <joint name="left_wrist_1" class="size1" axis="0 1 0"/>
              <geom name="left_wrist_1" class="link" fromto="0 -0.035 0 0 -0.075 0" size="0.04"/>
              <body name="left_wrist_2_link" pos="0 -0.100 0" gravcomp="1">
                <inertial pos="0 0 0.05" mass="1.2" diaginertia="0.0026 0.0026 0.0022"/>
                <joint name="left_wrist_2" class="size1" axis="0 0 1"/>
                <geom name="left_wrist_2" class="link" fromto="0 0 0.03 0 0 0.07" size="0.04"/>
                <body name="left_wrist_3_link" pos="0 0 0.095" gravcomp="1">
                  <inertial pos="0 -0.040 0" mass="0.4" diaginertia="0.0004 0.0004 0.0004"/>
                  <joint name="left_wrist_3" class="size1" axis="0 1 0"/>
                  <geom name="left_wrist_3" class="link" type="cylinder" fromto="0 -0.030 0 0 -0.075 0" size="0.038"/>
                  <body name="left_gripper" pos="0 -0.075 0" zaxis="0 -1 0" gravcomp="1">
                    <inertial pos="0 0 0.025" mass="0.6" diaginertia="0.001 0.001 0.001"/>
                    <geom name="left_palm" class="link" type="box" pos="0 0 0.025" size="0.055 0.03 0.025"/>
                    <body name="left_finger_a_link" pos="0.045 0 0.05" euler="0 0.35 0" gravcomp="1">
                      <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                      <joint name="left_finger_a" class="finger" axis="0 -1 0"/>
                      <geom class="visual" fromto="0 0 0 0 0 0.04" size="0.008"/>
                      <body name="left_finger_a_pad" pos="0 0 0.04" euler="0 -0.35 0" gravcomp="1">
                        <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                        <joint name="left_finger_a_pad" class="pad" axis="0 -1 0"/>
                        <geom name="left_finger_a" class="pad" pos="0 0 0.025"/>
                      </body>
                    </body>
                    <body name="left_finger_b_link" pos="-0.045 0 0.05" euler="0 -0.35 0" gravcomp="1">
                      <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                      <joint name="left_finger_b" class="finger" axis="0 1 0"/>
                      <geom class="visual" fromto="0 0 0 0 0 0.04" size="0.008"/>
                      <body name="left_finger_b_pad" pos="0 0 0.04" euler="0 0.35 0" gravcomp="1">
                        <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                        <joint name="left_finger_b_pad" class="pad" axis="0 1 0"/>
                        <geom name="left_finger_b" class="pad" pos="0 0 0.025"/>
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

    <body name="right_base" pos="0 -0.30 0.02" childclass="twin6">
      <geom name="right_base" class="link" type="cylinder" fromto="0 0 0 0 0 0.09" size="0.075"/>
      <body name="right_shoulder_link" pos="0 0 0.15" gravcomp="1">
        <inertial pos="0 0 0" mass="3.7" diaginertia="0.0103 0.0103 0.0067"/>
        <joint name="right_shoulder_pan" class="size3" axis="0 0 1"/>
        <geom name="right_shoulder" class="link" fromto="0 0 -0.05 0 0 0.05" size="0.06"/>
        <body name="right_upper_arm_link" pos="0 0.130 0" gravcomp="1">
          <inertial pos="0 0 0.2" mass="8.4" diaginertia="0.134 0.134 0.0151"/>
          <joint name="right_shoulder_lift" class="size3" axis="0 1 0"/>
          <geom name="right_upper_arm" class="link" fromto="0 0 0 0 0 0.40" size="0.055"/>
          <body name="right_forearm_link" pos="0 -0.115 0.40" gravcomp="1">
            <inertial pos="0 0 0.18" mass="2.3" diaginertia="0.031 0.031 0.004"/>
            <joint name="right_elbow" class="size3" axis="0 1 0"/>
            <geom name="right_forearm" class="link" fromto="0 0 0 0 0 0.36" size="0.045"/>
            <body name="right_wrist_1_link" pos="0 0 0.36" gravcomp="1">
              <inertial pos="0 0.050 0" mass="1.2" diaginertia="0.0026 0.0026 0.0022"/>
              <joint name="right_wrist_1" class="size1" axis="0 1 0"/>
              <geom name="right_wrist_1" class="link" fromto="0 0.035 0 0 0.075 0" size="0.04"/>
              <body name="right_wrist_2_link" pos="0 0.100 0" gravcomp="1">
                <inertial pos="0 0 0.05" mass="1.2" diaginertia="0.0026 0.0026 0.0022"/>
                <joint name="right_wrist_2" class="size1" axis="0 0 1"/>
                <geom name="right_wrist_2" class="link" fromto="0 0 0.03 0 0 0.07" size="0.04"/>
                <body name="right_wrist_3_link" pos="0 0 0.095" gravcomp="1">
                  <inertial pos="0 0.040 0" mass="0.4" diaginertia="0.0004 0.0004 0.0004"/>
                  <joint name="right_wrist_3" class="size1" axis="0 1 0"/>
                  <geom name="right_wrist_3" class="link" type="cylinder" fromto="0 0.030 0 0 0.075 0" size="0.038"/>
                  <body name="right_gripper" pos="0 0.075 0" zaxis="0 1 0" gravcomp="1">
                    <inertial pos="0 0 0.025" mass="0.6" diaginertia="0.001 0.001 0.001"/>
                    <geom name="right_palm" class="link" type="box" pos="0 0 0.025" size="0.055 0.03 0.025"/>
                    <body name="right_finger_a_link" pos="0.045 0 0.05" euler="0 0.35 0" gravcomp="1">
                      <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                      <joint name="right_finger_a" class="finger" axis="0 -1 0"/>
                      <geom class="visual" fromto="0 0 0 0 0 0.04" size="0.008"/>
                      <body name="right_finger_a_pad" pos="0 0 0.04" euler="0 -0.35 0" gravcomp="1">
                        <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                        <joint name="right_finger_a_pad" class="pad" axis="0 -1 0"/>
                        <geom name="right_finger_a" class="pad" pos="0 0 0.025"/>
                      </body>
                    </body>
                    <body name="right_finger_b_link" pos="-0.045 0 0.05" euler="0 -0.35 0" gravcomp="1">
                      <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                      <joint name="right_finger_b" class="finger" axis="0 1 0"/>
                      <geom class="visual" fromto="0 0 0 0 0 0.04" size="0.008"/>
                      <body name="right_finger_b_pad" pos="0 0 0.04" euler="0 0.35 0" gravcomp="1">
                        <inertial pos="0 0 0.025" mass="0.03" diaginertia="1e-5 1e-5 3e-6"/>
                        <joint name="right_finger_b_pad" class="pad" axis="0 1 0"/>
                        <geom name="right_finger_b" class="pad" pos="0 0 0.025"/>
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
  </worldbody>
  <contact>
    <!-- the arm bases are welded to the world, so MuJoCo's parent-child filter does not apply -->
    <exclude body1="left_base" body2="left_shoulder_link"/>
    <exclude body1="right_base" body2="right_shoulder_link"/>
    <exclude body1="pedestal" body2="left_shoulder_link"/>
    <exclude body1="pedestal" body2="right_shoulder_link"/>
  </contact>
  <equality>
    <!-- the two fingers of a hand turn together (a linkage) -->
    <joint joint1="left_finger_b" joint2="left_finger_a" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint joint1="left_finger_a_pad" joint2="left_finger_a" polycoef="0 -1 0 0 0" solref="0.005 1"/>
    <joint joint1="left_finger_b_pad" joint2="left_finger_b" polycoef="0 -1 0 0 0" solref="0.005 1"/>
    <joint joint1="right_finger_b" joint2="right_finger_a" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint joint1="right_finger_a_pad" joint2="right_finger_a" polycoef="0 -1 0 0 0" solref="0.005 1"/>
    <joint joint1="right_finger_b_pad" joint2="right_finger_b" polycoef="0 -1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <position class="twin6" joint="left_shoulder_pan" kp="12000" forcerange="-150 150"/>
    <position class="twin6" joint="left_shoulder_lift" kp="12000" forcerange="-150 150"/>
    <position class="twin6" joint="left_elbow" kp="8000" forcerange="-150 150"/>
    <position class="twin6" joint="left_wrist_1" kp="3000" forcerange="-28 28"/>
    <position class="twin6" joint="left_wrist_2" kp="2000" forcerange="-28 28"/>
    <position class="twin6" joint="left_wrist_3" kp="1500" forcerange="-28 28"/>
    <position class="finger" joint="left_finger_a"/>
    <position class="finger" joint="left_finger_b"/>
    <position class="twin6" joint="right_shoulder_pan" kp="12000" forcerange="-150 150"/>
    <position class="twin6" joint="right_shoulder_lift" kp="12000" forcerange="-150 150"/>
    <position class="twin6" joint="right_elbow" kp="8000" forcerange="-150 150"/>
    <position class="twin6" joint="right_wrist_1" kp="3000" forcerange="-28 28"/>
    <position class="twin6" joint="right_wrist_2" kp="2000" forcerange="-28 28"/>
    <position class="twin6" joint="right_wrist_3" kp="1500" forcerange="-28 28"/>
    <position class="finger" joint="right_finger_a"/>
    <position class="finger" joint="right_finger_b"/>
  </actuator>
</mujoco>
