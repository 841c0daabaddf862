<mujoco model="tri_ur_cell">
  <!--
  An outside tester's cell (robot trial): three UR-like 6-joint arms on pedestals (a and b
  facing each other across the table, c at its far end), parallel grippers whose right
  finger follows the left one through a joint equality constraint (one position actuator
  per hand), a 4 x 4 x 12 cm box, a table and a higher shelf at the edge of arms a and b's
  reach, which they can pick from only from the side.
  -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="10" integrator="implicitfast"/>
  <default>
    <geom friction="1 0.01 0.001"/>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba=".9 .9 .9 1"/>
    <body name="table" pos="0.025 0 0.375">
      <geom name="table" type="box" size="0.325 0.3 0.375" rgba=".6 .45 .3 1"/>
    </body>
    <body name="shelf" pos="-0.45 0 0.43">
      <geom name="shelf" type="box" size="0.11 0.22 0.43" rgba=".4 .6 .4 1"/>
    </body>

    <body name="a_pedestal" pos="0.0 -0.55 0.375">
      <geom name="a_pedestal" type="box" size="0.08 0.08 0.374" rgba=".3 .3 .35 1"/>
    </body>
    <body name="a_base" pos="0.0 -0.55 0.75" quat="0.707107 0 0 0.707107">
      <geom name="a_base" type="cylinder" size="0.06 0.04" pos="0 0 0.04" rgba=".2 .2 .2 1"/>
      <body name="a_shoulder" pos="0 0 0.09" gravcomp="1">
        <joint name="a_j1" axis="0 0 1" range="-3.1 3.1" damping="30" armature="0.1"/>
        <geom name="a_shoulder" type="cylinder" size="0.05 0.04" pos="0 0 0.045" rgba=".8 .8 .85 1" mass="2"/>
        <body name="a_upper" pos="0 0 0.06" gravcomp="1">
          <joint name="a_j2" axis="0 1 0" range="-2.0 2.0" damping="30" armature="0.1"/>
          <geom name="a_upper" type="capsule" fromto="0 0 0.05 0 0 0.29" size="0.04" rgba=".8 .8 .85 1" mass="2"/>
          <body name="a_fore" pos="0 0 0.34" gravcomp="1">
            <joint name="a_j3" axis="0 1 0" range="-2.7 2.7" damping="20" armature="0.05"/>
            <geom name="a_fore" type="capsule" fromto="0 0 0.05 0 0 0.27" size="0.033" rgba=".8 .8 .85 1" mass="1.2"/>
            <body name="a_wrist1" pos="0 0 0.32" gravcomp="1">
              <joint name="a_j4" axis="0 1 0" range="-3.1 3.1" damping="8" armature="0.02"/>
              <geom name="a_wrist1" type="capsule" fromto="0 0 0.02 0 0 0.06" size="0.028" rgba=".3 .5 .8 1" mass="0.5"/>
              <body name="a_wrist2" pos="0 0 0.08" gravcomp="1">
                <joint name="a_j5" axis="1 0 0" range="-3.1 3.1" damping="8" armature="0.02"/>
                <geom name="a_wrist2" type="capsule" fromto="0 0 0.015 0 0 0.05" size="0.026" rgba=".3 .5 .8 1" mass="0.4"/>
                <body name="a_wrist3" pos="0 0 0.07" gravcomp="1">
                  <joint name="a_j6" axis="0 0 1" range="-3.1 3.1" damping="5" armature="0.01"/>
                  <geom name="a_flange" type="cylinder" size="0.03 0.01" pos="0 0 0.01" rgba=".2 .2 .2 1" mass="0.2"/>
                  <body name="a_hand" pos="0 0 0.02" gravcomp="1">
                    <geom name="a_palm" type="box" size="0.075 0.022 0.015" pos="0 0 0.015" rgba=".15 .15 .15 1" mass="0.3"/>
                    <site name="a_tcp" pos="0 0 0.075" size="0.005" rgba="1 0 0 1"/>
                    <body name="a_finger_l" pos="0.05 0 0.03" gravcomp="1">
                      <joint name="a_finger_l" type="slide" axis="-1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="a_pad_l" type="box" size="0.006 0.012 0.035" pos="0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                    <body name="a_finger_r" pos="-0.05 0 0.03" gravcomp="1">
                      <joint name="a_finger_r" type="slide" axis="1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="a_pad_r" type="box" size="0.006 0.012 0.035" pos="-0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="b_pedestal" pos="0.0 0.55 0.375">
      <geom name="b_pedestal" type="box" size="0.08 0.08 0.374" rgba=".3 .3 .35 1"/>
    </body>
    <body name="b_base" pos="0.0 0.55 0.75" quat="0.707107 0 0 -0.707107">
      <geom name="b_base" type="cylinder" size="0.06 0.04" pos="0 0 0.04" rgba=".2 .2 .2 1"/>
      <body name="b_shoulder" pos="0 0 0.09" gravcomp="1">
        <joint name="b_j1" axis="0 0 1" range="-3.1 3.1" damping="30" armature="0.1"/>
        <geom name="b_shoulder" type="cylinder" size="0.05 0.04" pos="0 0 0.045" rgba=".8 .8 .85 1" mass="2"/>
        <body name="b_upper" pos="0 0 0.06" gravcomp="1">
          <joint name="b_j2" axis="0 1 0" range="-2.0 2.0" damping="30" armature="0.1"/>
          <geom name="b_upper" type="capsule" fromto="0 0 0.05 0 0 0.29" size="0.04" rgba=".8 .8 .85 1" mass="2"/>
          <body name="b_fore" pos="0 0 0.34" gravcomp="1">
            <joint name="b_j3" axis="0 1 0" range="-2.7 2.7" damping="20" armature="0.05"/>
            <geom name="b_fore" type="capsule" fromto="0 0 0.05 0 0 0.27" size="0.033" rgba=".8 .8 .85 1" mass="1.2"/>
            <body name="b_wrist1" pos="0 0 0.32" gravcomp="1">
              <joint name="b_j4" axis="0 1 0" range="-3.1 3.1" damping="8" armature="0.02"/>
              <geom name="b_wrist1" type="capsule" fromto="0 0 0.02 0 0 0.06" size="0.028" rgba=".3 .5 .8 1" mass="0.5"/>
              <body name="b_wrist2" pos="0 0 0.08" gravcomp="1">
                <joint name="b_j5" axis="1 0 0" range="-3.1 3.1" damping="8" armature="0.02"/>
                <geom name="b_wrist2" type="capsule" fromto="0 0 0.015 0 0 0.05" size="0.026" rgba=".3 .5 .8 1" mass="0.4"/>
                <body name="b_wrist3" pos="0 0 0.07" gravcomp="1">
                  <joint name="b_j6" axis="0 0 1" range="-3.1 3.1" damping="5" armature="0.01"/>
                  <geom name="b_flange" type="cylinder" size="0.03 0.01" pos="0 0 0.01" rgba=".2 .2 .2 1" mass="0.2"/>
                  <body name="b_hand" pos="0 0 0.02" gravcomp="1">
                    <geom name="b_palm" type="box" size="0.075 0.022 0.015" pos="0 0 0.015" rgba=".15 .15 .15 1" mass="0.3"/>
                    <site name="b_tcp" pos="0 0 0.075" size="0.005" rgba="1 0 0 1"/>
                    <body name="b_finger_l" pos="0.05 0 0.03" gravcomp="1">
                      <joint name="b_finger_l" type="slide" axis="-1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="b_pad_l" type="box" size="0.006 0.012 0.035" pos="0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                    <body name="b_finger_r" pos="-0.05 0 0.03" gravcomp="1">
                      <joint name="b_finger_r" type="slide" axis="1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="b_pad_r" type="box" size="0.006 0.012 0.035" pos="-0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="c_pedestal" pos="0.62 0.0 0.375">
      <geom name="c_pedestal" type="box" size="0.08 0.08 0.374" rgba=".3 .3 .35 1"/>
    </body>
    <body name="c_base" pos="0.62 0.0 0.75" quat="0.000000 0 0 1.000000">
      <geom name="c_base" type="cylinder" size="0.06 0.04" pos="0 0 0.04" rgba=".2 .2 .2 1"/>
      <body name="c_shoulder" pos="0 0 0.09" gravcomp="1">
        <joint name="c_j1" axis="0 0 1" range="-3.1 3.1" damping="30" armature="0.1"/>
        <geom name="c_shoulder" type="cylinder" size="0.05 0.04" pos="0 0 0.045" rgba=".8 .8 .85 1" mass="2"/>
        <body name="c_upper" pos="0 0 0.06" gravcomp="1">
          <joint name="c_j2" axis="0 1 0" range="-2.0 2.0" damping="30" armature="0.1"/>
          <geom name="c_upper" type="capsule" fromto="0 0 0.05 0 0 0.29" size="0.04" rgba=".8 .8 .85 1" mass="2"/>
          <body name="c_fore" pos="0 0 0.34" gravcomp="1">
            <joint name="c_j3" axis="0 1 0" range="-2.7 2.7" damping="20" armature="0.05"/>
            <geom name="c_fore" type="capsule" fromto="0 0 0.05 0 0 0.27" size="0.033" rgba=".8 .8 .85 1" mass="1.2"/>
            <body name="c_wrist1" pos="0 0 0.32" gravcomp="1">
              <joint name="c_j4" axis="0 1 0" range="-3.1 3.1" damping="8" armature="0.02"/>
              <geom name="c_wrist1" type="capsule" fromto="0 0 0.02 0 0 0.06" size="0.028" rgba=".3 .5 .8 1" mass="0.5"/>
              <body name="c_wrist2" pos="0 0 0.08" gravcomp="1">
                <joint name="c_j5" axis="1 0 0" range="-3.1 3.1" damping="8" armature="0.02"/>
                <geom name="c_wrist2" type="capsule" fromto="0 0 0.015 0 0 0.05" size="0.026" rgba=".3 .5 .8 1" mass="0.4"/>
                <body name="c_wrist3" pos="0 0 0.07" gravcomp="1">
                  <joint name="c_j6" axis="0 0 1" range="-3.1 3.1" damping="5" armature="0.01"/>
                  <geom name="c_flange" type="cylinder" size="0.03 0.01" pos="0 0 0.01" rgba=".2 .2 .2 1" mass="0.2"/>
                  <body name="c_hand" pos="0 0 0.02" gravcomp="1">
                    <geom name="c_palm" type="box" size="0.075 0.022 0.015" pos="0 0 0.015" rgba=".15 .15 .15 1" mass="0.3"/>
                    <site name="c_tcp" pos="0 0 0.075" size="0.005" rgba="1 0 0 1"/>
                    <body name="c_finger_l" pos="0.05 0 0.03" gravcomp="1">
                      <joint name="c_finger_l" type="slide" axis="-1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="c_pad_l" type="box" size="0.006 0.012 0.035" pos="0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                    <body name="c_finger_r" pos="-0.05 0 0.03" gravcomp="1">
                      <joint name="c_finger_r" type="slide" axis="1 0 0" range="0 0.045" damping="5" armature="0.01"/>
                      <geom name="c_pad_r" type="box" size="0.006 0.012 0.035" pos="-0.006 0 0.035" friction="1.5 0.02 0.002" condim="4" rgba=".9 .4 .1 1" mass="0.05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="box" pos="-0.15 0.0 0.81">
      <freejoint name="box_free"/>
      <geom name="box" type="box" size="0.02 0.02 0.06" mass="0.15" condim="4" friction="1 0.02 0.002" rgba=".1 .6 .9 1"/>
    </body>
  </worldbody>
  <equality>
    <joint name="a_mimic" joint1="a_finger_r" joint2="a_finger_l" polycoef="0 1 0 0 0"/>
    <joint name="b_mimic" joint1="b_finger_r" joint2="b_finger_l" polycoef="0 1 0 0 0"/>
    <joint name="c_mimic" joint1="c_finger_r" joint2="c_finger_l" polycoef="0 1 0 0 0"/>
  </equality>
  <actuator>
    <position name="a_act1" joint="a_j1" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_act2" joint="a_j2" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_act3" joint="a_j3" kp="1000" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_act4" joint="a_j4" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_act5" joint="a_j5" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_act6" joint="a_j6" kp="200" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="a_grip" joint="a_finger_l" kp="400" ctrlrange="0 0.045" forcerange="-15 15"/>
    <position name="b_act1" joint="b_j1" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_act2" joint="b_j2" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_act3" joint="b_j3" kp="1000" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_act4" joint="b_j4" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_act5" joint="b_j5" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_act6" joint="b_j6" kp="200" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="b_grip" joint="b_finger_l" kp="400" ctrlrange="0 0.045" forcerange="-15 15"/>
    <position name="c_act1" joint="c_j1" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_act2" joint="c_j2" kp="1500" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_act3" joint="c_j3" kp="1000" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_act4" joint="c_j4" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_act5" joint="c_j5" kp="300" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_act6" joint="c_j6" kp="200" ctrlrange="-3.1 3.1" forcerange="-150 150"/>
    <position name="c_grip" joint="c_finger_l" kp="400" ctrlrange="0 0.045" forcerange="-15 15"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0.3 1.6 1.24 0 0 0 0 0 0.3 1.6 1.24 0 0 0 0 0 0.3 1.6 1.24 0 0 0 0 -0.15 0 0.81 1 0 0 0" ctrl="0 0.3 1.6 1.24 0 0 0 0 0.3 1.6 1.24 0 0 0 0 0.3 1.6 1.24 0 0 0"/>
  </keyframe>
</mujoco>
