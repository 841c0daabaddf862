<mujoco model="trial_mixed cell">
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10" noslip_iterations="10"/>
  <compiler angle="radian" autolimits="true"/>
  <statistic center="0.5 0.2 0.8" extent="1.5"/>
  <worldbody>
    <light pos="0.5 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.05" rgba="0.8 0.8 0.8 1"/>
    <body name="main_table" pos="0.65 -0.02 0" quat="0.96592583 0 0 0.25881905">
      <geom name="main_table_top" type="box" pos="0 0 0.68" size="0.2 0.45 0.02" rgba="0.6 0.45 0.3 1" friction="0.8 0.01 0.001"/>
      <geom name="main_table_leg" type="box" pos="0 0 0.33" size="0.05 0.05 0.33" rgba="0.5 0.4 0.3 1"/>
    </body>
    <body name="side_table" pos="0.25 0.95 0" quat="0.98480775 0 0 -0.17364818">
      <geom name="side_table_top" type="box" pos="0 0 0.78" size="0.15 0.12 0.02" rgba="0.55 0.5 0.3 1" friction="0.8 0.01 0.001"/>
      <geom name="side_table_leg" type="box" pos="0 0 0.38" size="0.04 0.04 0.38" rgba="0.5 0.4 0.3 1"/>
    </body>
    
    <body name="ur_stand" pos="0 -0.4 0">
      <geom name="ur_stand_geom" type="cylinder" pos="0 0 0.3" size="0.08 0.3" rgba="0.4 0.4 0.45 1"/>
    </body>
    <body name="ur_base" pos="0 -0.4 0.6" quat="0 0 0 -1">
      <geom name="ur_base_geom" type="cylinder" pos="0 0 0.03" size="0.065 0.03" rgba="0.6 0.6 0.7 1"/>
      <body name="ur_shoulder_link" pos="0 0 0.163" gravcomp="1">
        <inertial pos="0 0 0" mass="3.7" diaginertia="0.0102 0.0102 0.00666"/>
        <joint name="ur_shoulder_pan" axis="0 0 1" range="-6.2832 6.2832" armature="0.1" damping="2"/>
        <geom name="ur_shoulder_geom" type="cylinder" fromto="0 -0.07 0 0 0.07 0" size="0.06" rgba="0.5 0.6 0.8 1"/>
        <body name="ur_upper_arm" pos="0 0.138 0" quat="1 0 1 0" gravcomp="1">
          <inertial pos="0 0 0.2125" mass="8.393" diaginertia="0.133 0.133 0.0151"/>
          <joint name="ur_shoulder_lift" axis="0 1 0" range="-6.2832 6.2832" armature="0.1" damping="2"/>
          <geom name="ur_upper_arm_geom" type="capsule" fromto="0 0 0.07 0 0 0.36" size="0.05" rgba="0.5 0.6 0.8 1"/>
          <body name="ur_forearm" pos="0 -0.131 0.425" gravcomp="1">
            <inertial pos="0 0 0.196" mass="2.275" diaginertia="0.0312 0.0312 0.004095"/>
            <joint name="ur_elbow" axis="0 1 0" range="-3.1415 3.1415" armature="0.1" damping="2"/>
            <geom name="ur_elbow_geom" type="cylinder" fromto="0 -0.05 0 0 0.05 0" size="0.045" rgba="0.5 0.6 0.8 1"/>
            <geom name="ur_forearm_geom" type="capsule" fromto="0 0 0.06 0 0 0.34" size="0.038" rgba="0.5 0.6 0.8 1"/>
            <body name="ur_wrist_1" pos="0 0 0.392" quat="1 0 1 0" gravcomp="1">
              <inertial pos="0 0.127 0" mass="1.219" diaginertia="0.0025599 0.0025599 0.0021942"/>
              <joint name="ur_wrist_1" axis="0 1 0" range="-6.2832 6.2832" armature="0.05" damping="1"/>
              <geom name="ur_wrist_1_geom" type="cylinder" fromto="0 0.02 0 0 0.09 0" size="0.035" rgba="0.5 0.6 0.8 1"/>
              <body name="ur_wrist_2" pos="0 0.127 0" gravcomp="1">
                <inertial pos="0 0 0.1" mass="1.219" diaginertia="0.0025599 0.0025599 0.0021942"/>
                <joint name="ur_wrist_2" axis="0 0 1" range="-6.2832 6.2832" armature="0.05" damping="1"/>
                <geom name="ur_wrist_2_geom" type="cylinder" fromto="0 0 0.02 0 0 0.07" size="0.035" rgba="0.5 0.6 0.8 1"/>
                <body name="ur_wrist_3" pos="0 0 0.1" gravcomp="1">
                  <inertial pos="0 0.0771 0" quat="1 0 0 1" mass="0.1889" diaginertia="0.000132134 9.90863e-05 9.90863e-05"/>
                  <joint name="ur_wrist_3" axis="0 1 0" range="-6.2832 6.2832" armature="0.05" damping="1"/>
                  <geom name="ur_wrist_3_geom" type="cylinder" fromto="0 0.03 0 0 0.09 0" size="0.035" rgba="0.3 0.3 0.3 1"/>
                  <body name="gripper_base" pos="0 0.1 0" quat="-1 1 0 0" gravcomp="1">
                    <geom name="gripper_base_geom" type="box" pos="0 0 0.03" size="0.02 0.035 0.03" rgba="0.15 0.15 0.15 1" mass="0.3"/>
                    
          <body name="right_driver" pos="0 0.02 0.05">
            <joint name="right_driver_joint" axis="1 0 0" range="0 0.8" armature="0.005" damping="0.1"/>
            <geom name="right_driver_link" type="capsule" fromto="0 0 0 0 0.032 0.024" size="0.005" rgba="0.2 0.2 0.2 1" mass="0.02"/>
          </body>
          <body name="right_spring_link" pos="0 0.02 0.075">
            <joint name="right_spring_joint" axis="1 0 0" range="-0.5 1.2" armature="0.001" damping="0.02"/>
            <geom name="right_spring_geom" type="capsule" fromto="0 0 0 0 0.032 0.024" size="0.005" rgba="0.3 0.3 0.3 1" mass="0.02"/>
            <body name="right_follower" pos="0 0.032 0.024">
              <joint name="right_follower_joint" axis="1 0 0" range="-1.2 0.5" armature="0.001" damping="0.02"/>
              <geom name="right_follower_geom" type="capsule" fromto="0 0 -0.025 0 0 0.02" size="0.005" rgba="0.3 0.3 0.3 1" mass="0.02"/>
              <geom name="right_pad" type="box" pos="0 -0.006 0.03" size="0.01 0.003 0.012" rgba="0.9 0.5 0.1 1" mass="0.01" friction="1.5 0.02 0.002" condim="4"/>
            </body>
          </body>
                    
          <body name="left_driver" pos="0 -0.02 0.05">
            <joint name="left_driver_joint" axis="-1 0 0" range="0 0.8" armature="0.005" damping="0.1"/>
            <geom name="left_driver_link" type="capsule" fromto="0 0 0 0 -0.032 0.024" size="0.005" rgba="0.2 0.2 0.2 1" mass="0.02"/>
          </body>
          <body name="left_spring_link" pos="0 -0.02 0.075">
            <joint name="left_spring_joint" axis="-1 0 0" range="-0.5 1.2" armature="0.001" damping="0.02"/>
            <geom name="left_spring_geom" type="capsule" fromto="0 0 0 0 -0.032 0.024" size="0.005" rgba="0.3 0.3 0.3 1" mass="0.02"/>
            <body name="left_follower" pos="0 -0.032 0.024">
              <joint name="left_follower_joint" axis="-1 0 0" range="-1.2 0.5" armature="0.001" damping="0.02"/>
              <geom name="left_follower_geom" type="capsule" fromto="0 0 -0.025 0 0 0.02" size="0.005" rgba="0.3 0.3 0.3 1" mass="0.02"/>
              <geom name="left_pad" type="box" pos="0 0.006 0.03" size="0.01 0.003 0.012" rgba="0.9 0.5 0.1 1" mass="0.01" friction="1.5 0.02 0.002" condim="4"/>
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
    
    <body name="pb_stand" pos="0.1 0.4 0">
      <geom name="pb_stand_geom" type="cylinder" pos="0 0 0.3" size="0.08 0.3" rgba="0.4 0.4 0.45 1"/>
      <geom name="pb_pedestal" type="box" pos="0 0 0.7" size="0.09 0.09 0.1" rgba="0.35 0.35 0.4 1"/>
    </body>
    <body name="pb_link0" pos="0.1 0.4 0.8">
      <geom name="pb_link0_geom" type="cylinder" pos="0 0 0.05" size="0.06 0.05" rgba="1 1 1 1"/>
      <body name="pb_link1" pos="0 0 0.333" gravcomp="1">
        <inertial mass="4.97" pos="0.003875 0.002081 -0.04762" diaginertia="0.7 0.7 0.009"/>
        <joint name="pb_j1" axis="0 0 1" range="-2.8973 2.8973" armature="0.1" damping="2"/>
        <geom name="pb_link1_geom" type="capsule" fromto="0 0 -0.15 0 0 -0.06" size="0.06" rgba="1 1 1 1"/>
        <body name="pb_link2" quat="1 -1 0 0" gravcomp="1">
          <inertial mass="0.646" pos="-0.003141 -0.02872 0.003495" diaginertia="0.0079 0.028 0.025"/>
          <joint name="pb_j2" axis="0 0 1" range="-1.7628 1.7628" armature="0.1" damping="2"/>
          <geom name="pb_link2_geom" type="capsule" fromto="0 -0.06 0 0 -0.22 0" size="0.055" rgba="1 1 1 1"/>
          <body name="pb_link3" pos="0 -0.316 0" quat="1 1 0 0" gravcomp="1">
            <inertial mass="3.2286" pos="0.027518 0.039252 -0.066502" diaginertia="0.037 0.036 0.010"/>
            <joint name="pb_j3" axis="0 0 1" range="-2.8973 2.8973" armature="0.1" damping="2"/>
            <geom name="pb_link3_geom" type="capsule" fromto="0 0 -0.1 0 0 -0.03" size="0.055" rgba="1 1 1 1"/>
            <body name="pb_link4" pos="0.0825 0 0" quat="1 1 0 0" gravcomp="1">
              <inertial mass="3.5879" pos="-0.05317 0.104419 0.027454" diaginertia="0.026 0.019 0.028"/>
              <joint name="pb_j4" axis="0 0 1" range="-3.0718 -0.0698" armature="0.1" damping="2"/>
              <geom name="pb_link4_geom" type="capsule" fromto="0 0 -0.03 0 0 0.03" size="0.055" rgba="1 1 1 1"/>
              <body name="pb_link5" pos="-0.0825 0.384 0" quat="1 -1 0 0" gravcomp="1">
                <inertial mass="1.2259" pos="-0.011953 0.041065 -0.038437" diaginertia="0.036 0.032 0.0061"/>
                <joint name="pb_j5" axis="0 0 1" range="-2.8973 2.8973" armature="0.05" damping="1"/>
                <geom name="pb_link5_geom" type="capsule" fromto="0 0 -0.25 0 0 -0.08" size="0.045" rgba="1 1 1 1"/>
                <body name="pb_link6" quat="1 1 0 0" gravcomp="1">
                  <inertial mass="1.6666" pos="0.060149 -0.014117 -0.010517" diaginertia="0.0019 0.0043 0.0054"/>
                  <joint name="pb_j6" axis="0 0 1" range="-0.0175 3.7525" armature="0.05" damping="1"/>
                  <geom name="pb_link6_geom" type="capsule" fromto="0 0 -0.04 0 0 0.02" size="0.045" rgba="1 1 1 1"/>
                  <body name="pb_link7" pos="0.088 0 0" quat="1 1 0 0" gravcomp="1">
                    <inertial mass="0.7355" pos="0.010517 -0.004252 0.061597" diaginertia="0.012 0.010 0.0045"/>
                    <joint name="pb_j7" axis="0 0 1" range="-2.8973 2.8973" armature="0.05" damping="1"/>
                    <geom name="pb_link7_geom" type="cylinder" fromto="0 0 0.0 0 0 0.08" size="0.04" rgba="0.3 0.3 0.3 1"/>
                    <body name="pb_hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834" gravcomp="1">
                      <inertial mass="0.73" pos="0 0 0.02" diaginertia="0.001 0.0025 0.0017"/>
                      <geom name="pb_hand_geom" type="box" pos="0 0 0.025" size="0.025 0.08 0.025" rgba="0.9 0.9 0.9 1"/>
                      
            <body name="pb_left_finger" pos="0 0.05 0.05" gravcomp="1">
              <joint name="pb_left_finger" type="slide" axis="0 -1 0" range="0 0.04" armature="0.01" damping="5"/>
              <geom name="pb_left_pad" type="box" pos="0 0.006 0.03" size="0.01 0.006 0.025" rgba="0.9 0.5 0.1 1" mass="0.02" friction="1.5 0.02 0.002" condim="4"/>
            </body>
                      
            <body name="pb_right_finger" pos="0 -0.05 0.05" gravcomp="1">
              <joint name="pb_right_finger" type="slide" axis="0 1 0" range="0 0.04" armature="0.01" damping="5"/>
              <geom name="pb_right_pad" type="box" pos="0 -0.006 0.03" size="0.01 0.006 0.025" rgba="0.9 0.5 0.1 1" mass="0.02" friction="1.5 0.02 0.002" condim="4"/>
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
    <body name="box" pos="0.725 -0.15 0.75" quat="0.96592583 0 0 0.25881905">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.02 0.03 0.05" mass="0.15" rgba="0.9 0.2 0.2 1" friction="1 0.01 0.001" condim="4"/>
    </body>
    <body name="cylinder" pos="0.575 0.11 0.75">
      <freejoint name="cylinder"/>
      <geom name="cylinder" type="cylinder" size="0.03 0.05" mass="0.15" rgba="0.1 0.4 0.9 1" friction="1 0.01 0.001" condim="6"/>
    </body>
  </worldbody>
  <contact>
    <exclude body1="gripper_base" body2="right_driver"/>
    <exclude body1="gripper_base" body2="left_driver"/>
    <exclude body1="right_driver" body2="right_follower"/>
    <exclude body1="left_driver" body2="left_follower"/>
    <exclude body1="right_driver" body2="right_spring_link"/>
    <exclude body1="left_driver" body2="left_spring_link"/>
  </contact>
  <equality>
    <connect name="right_loop" body1="right_follower" body2="right_driver" anchor="0 0 -0.025" solref="0.005 1" solimp="0.95 0.99 0.001"/>
    <connect name="left_loop" body1="left_follower" body2="left_driver" anchor="0 0 -0.025" solref="0.005 1" solimp="0.95 0.99 0.001"/>
    <joint name="driver_mirror" joint1="left_driver_joint" joint2="right_driver_joint" polycoef="0 1 0 0 0" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </equality>
  <actuator>
    <general name="ur_shoulder_pan" biastype="affine" joint="ur_shoulder_pan" gainprm="2000" biasprm="0 -2000 -400" ctrlrange="-6.2832 6.2832" forcerange="-150 150"/>
    <general name="ur_shoulder_lift" biastype="affine" joint="ur_shoulder_lift" gainprm="2000" biasprm="0 -2000 -400" ctrlrange="-6.2832 6.2832" forcerange="-150 150"/>
    <general name="ur_elbow" biastype="affine" joint="ur_elbow" gainprm="2000" biasprm="0 -2000 -400" ctrlrange="-3.1415 3.1415" forcerange="-150 150"/>
    <general name="ur_wrist_1" biastype="affine" joint="ur_wrist_1" gainprm="500" biasprm="0 -500 -100" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <general name="ur_wrist_2" biastype="affine" joint="ur_wrist_2" gainprm="500" biasprm="0 -500 -100" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <general name="ur_wrist_3" biastype="affine" joint="ur_wrist_3" gainprm="500" biasprm="0 -500 -100" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <general name="fingers_actuator" biastype="affine" joint="right_driver_joint" ctrlrange="0 255" gainprm="0.3137255 0 0" biasprm="0 -100 -10" forcerange="-1 1"/>
    <position name="pb_a1" joint="pb_j1" kp="4500" kv="450" ctrlrange="-2.8973 2.8973"/>
    <position name="pb_a2" joint="pb_j2" kp="4500" kv="450" ctrlrange="-1.7628 1.7628"/>
    <position name="pb_a3" joint="pb_j3" kp="3500" kv="350" ctrlrange="-2.8973 2.8973"/>
    <position name="pb_a4" joint="pb_j4" kp="3500" kv="350" ctrlrange="-3.0718 -0.0698"/>
    <position name="pb_a5" joint="pb_j5" kp="2000" kv="200" ctrlrange="-2.8973 2.8973"/>
    <position name="pb_a6" joint="pb_j6" kp="2000" kv="200" ctrlrange="-0.0175 3.7525"/>
    <position name="pb_a7" joint="pb_j7" kp="2000" kv="200" ctrlrange="-2.8973 2.8973"/>
    <position name="pb_left_finger" joint="pb_left_finger" kp="400" kv="20" ctrlrange="0 0.04" forcerange="-20 20"/>
    <position name="pb_right_finger" joint="pb_right_finger" kp="400" kv="20" ctrlrange="0 0.04" forcerange="-20 20"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="-1.5708 -2 1.2 -0.8 -1.5708 0 0 0 0 0 0 0 0.6 -0.6 0 -2.4 0 1.8 0.785 0 0 0.725 -0.15 0.75 0.965926 0 0 0.258819 0.575 0.11 0.75 1 0 0 0" ctrl="-1.5708 -2 1.2 -0.8 -1.5708 0 0 0.6 -0.6 0 -2.4 0 1.8 0.785 0 0"/>
  </keyframe>
</mujoco>
