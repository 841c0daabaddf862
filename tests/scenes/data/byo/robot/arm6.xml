<!-- A 6-joint arm with a two-finger gripper, written the way published models are: its own
     file and asset folder, unnamed actuators, no tool site, no keyframe. -->
<mujoco model="arm6">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>
  <asset>
    <mesh name="palm" file="palm.obj"/>
  </asset>
  <default>
    <default class="arm6">
      <joint damping="2" armature="0.05"/>
      <geom type="capsule" rgba="0.7 0.7 0.75 1" contype="1" conaffinity="1"/>
      <position kp="3000" dampratio="1" forcerange="-200 200"/>
      <default class="finger">
        <joint type="slide" damping="5" range="0 0.04"/>
        <geom type="box" size="0.01 0.008 0.03" rgba="0.2 0.2 0.2 1" friction="1.5 0.01 0.001"/>
        <position kp="300" dampratio="1" ctrlrange="0 0.04" forcerange="-30 30"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="arm6_base" pos="0 0 0.4" childclass="arm6">
      <geom type="cylinder" size="0.07 0.2" pos="0 0 -0.2"/>
      <body name="arm6_link1" pos="0 0 0.05">
        <joint name="shoulder_pan" axis="0 0 1" range="-3.1 3.1"/>
        <geom fromto="0 0 0 0 0 0.08" size="0.05"/>
        <body name="arm6_link2" pos="0 0 0.08">
          <joint name="shoulder_lift" axis="0 1 0" range="-2.2 2.2"/>
          <geom fromto="0 0 0 0 0 0.32" size="0.04"/>
          <body name="arm6_link3" pos="0 0 0.32">
            <joint name="elbow" axis="0 1 0" range="-2.6 2.6"/>
            <geom fromto="0 0 0 0 0 0.24" size="0.035"/>
            <body name="arm6_link4" pos="0 0 0.28">
              <joint name="wrist_roll" axis="0 0 1" range="-3.1 3.1"/>
              <geom fromto="0 0 0 0 0 0.05" size="0.03"/>
              <body name="arm6_link5" pos="0 0 0.05">
                <joint name="wrist_pitch" axis="0 1 0" range="-2.0 2.0"/>
                <geom fromto="0 0 0 0 0 0.04" size="0.03"/>
                <body name="arm6_hand" pos="0 0 0.04">
                  <joint name="wrist_twist" axis="0 0 1" range="-3.1 3.1"/>
                  <geom type="mesh" mesh="palm" rgba="0.3 0.3 0.35 1" contype="0" conaffinity="0" group="2"/>
                  <geom type="box" size="0.04 0.06 0.02" pos="0 0 0.02" group="3"/>
                  <body name="arm6_finger_left" pos="0 0.05 0.07">
                    <joint name="finger_left" class="finger" axis="0 -1 0"/>
                    <geom class="finger"/>
                  </body>
                  <body name="arm6_finger_right" pos="0 -0.05 0.07">
                    <joint name="finger_right" class="finger" axis="0 1 0"/>
                    <geom class="finger"/>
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
    <exclude body1="arm6_base" body2="arm6_link1"/>
  </contact>
  <actuator>
    <position class="arm6" joint="shoulder_pan" ctrlrange="-3.1 3.1"/>
    <position class="arm6" joint="shoulder_lift" ctrlrange="-2.2 2.2"/>
    <position class="arm6" joint="elbow" ctrlrange="-2.6 2.6"/>
    <position class="arm6" joint="wrist_roll" ctrlrange="-3.1 3.1"/>
    <position class="arm6" joint="wrist_pitch" ctrlrange="-2.0 2.0"/>
    <position class="arm6" joint="wrist_twist" ctrlrange="-3.1 3.1"/>
    <position class="finger" joint="finger_left"/>
    <position class="finger" joint="finger_right"/>
  </actuator>
</mujoco>
