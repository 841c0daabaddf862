<mujoco model="trial4_beam_cell">
  <!--
  An outside tester's cell (robot trial): two 7-joint arms hanging from an overhead beam,
  grippers of two independently driven slide fingers, a mesh table top (meshes/, its origin
  on the top face), a lower tray only the right arm reaches, a cylinder and a sphere. The
  binding gives the tool frames as body + offset and the home as joint values.
  -->
  <compiler angle="radian" meshdir="meshes"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="5"/>
  <asset>
    <mesh name="table_top_mesh" file="table_top.obj"/>
  </asset>
  <worldbody>
    <light pos="0.6 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba=".5 .5 .5 1"/>
    <!-- overhead beam -->
    <geom name="beam" type="box" size="0.08 0.8 0.04" pos="0.35 0 1.64" rgba=".4 .4 .4 1"/>
    <geom name="beam_post_l" type="box" size="0.04 0.04 0.82" pos="0.35 0.85 0.82" rgba=".4 .4 .4 1"/>
    <geom name="beam_post_r" type="box" size="0.04 0.04 0.82" pos="0.35 -0.85 0.82" rgba=".4 .4 .4 1"/>
    <!-- table: mesh top, box legs -->
    <body name="table" pos="0.65 0 0.75">
      <geom name="table_top" type="mesh" mesh="table_top_mesh" rgba=".6 .45 .3 1" friction="1 0.01 0.001"/>
      <geom type="box" size="0.02 0.02 0.355" pos=" 0.26  0.46 -0.395"/>
      <geom type="box" size="0.02 0.02 0.355" pos="-0.26  0.46 -0.395"/>
      <geom type="box" size="0.02 0.02 0.355" pos=" 0.26 -0.46 -0.395"/>
      <geom type="box" size="0.02 0.02 0.355" pos="-0.26 -0.46 -0.395"/>
    </body>
    <!-- lower cart tray, beside the table on the right arm's side -->
    <body name="cart" pos="0.50 -0.74 0.0">
      <geom name="tray" type="box" size="0.14 0.14 0.01" pos="0 0 0.59" rgba=".2 .4 .2 1" friction="1 0.01 0.001"/>
      <geom name="tray_lip_out" type="box" size="0.14 0.005 0.02" pos="0 -0.135 0.62" rgba=".2 .4 .2 1"/>
      <geom name="cart_post" type="box" size="0.02 0.02 0.29" pos="0 0 0.29"/>
    </body>

    <body name="l_base" pos="0.35 0.3 1.60" quat="0 1 0 0">
      <geom name="l_base_g" type="cylinder" size="0.06 0.03" pos="0 0 0.03" rgba=".3 .3 .35 1" mass="2"/>
      <body name="l_link1" pos="0 0 0.06" gravcomp="1">
        <joint name="l_j1" axis="0 0 1" range="-3.05 3.05" damping="2" armature="0.05"/>
        <geom type="capsule" fromto="0 0 0.06 0 0 0.09" size="0.045" rgba=".8 .8 .85 1" mass="1.5"/>
        <body name="l_link2" pos="0 0 0.10" gravcomp="1">
          <joint name="l_j2" axis="0 1 0" range="-2.2 2.2" damping="2" armature="0.05"/>
          <geom type="capsule" fromto="0 0 0.03 0 0 0.21" size="0.042" rgba=".8 .8 .85 1" mass="1.5"/>
          <body name="l_link3" pos="0 0 0.22" gravcomp="1">
            <joint name="l_j3" axis="0 0 1" range="-3.05 3.05" damping="1.5" armature="0.04"/>
            <geom type="capsule" fromto="0 0 0.02 0 0 0.2" size="0.038" rgba=".3 .5 .8 1" mass="1.2"/>
            <body name="l_link4" pos="0 0 0.23" gravcomp="1">
              <joint name="l_j4" axis="0 1 0" range="-2.5 2.5" damping="1.5" armature="0.04"/>
              <geom type="capsule" fromto="0 0 0.03 0 0 0.16" size="0.035" rgba=".8 .8 .85 1" mass="1.0"/>
              <body name="l_link5" pos="0 0 0.17" gravcomp="1">
                <joint name="l_j5" axis="0 0 1" range="-3.05 3.05" damping="1" armature="0.03"/>
                <geom type="capsule" fromto="0 0 0.02 0 0 0.16" size="0.032" rgba=".3 .5 .8 1" mass="0.8"/>
                <body name="l_link6" pos="0 0 0.18" gravcomp="1">
                  <joint name="l_j6" axis="0 1 0" range="-2.1 2.1" damping="1" armature="0.02"/>
                  <geom type="capsule" fromto="0 0 0.03 0 0 0.06" size="0.03" rgba=".8 .8 .85 1" mass="0.6"/>
                  <body name="l_link7" pos="0 0 0.08" gravcomp="1">
                    <joint name="l_j7" axis="0 0 1" range="-3.05 3.05" damping="0.5" armature="0.01"/>
                    <geom type="cylinder" size="0.03 0.01" pos="0 0 0.01" rgba=".2 .2 .2 1" mass="0.2"/>
                    <body name="l_hand" pos="0 0 0.02" gravcomp="1">
                      <geom name="l_palm" type="box" size="0.065 0.03 0.015" pos="0 0 0.015" rgba=".2 .2 .2 1" mass="0.4"/>
                      <body name="l_finger_a" pos="0.055 0 0.03" gravcomp="1">
                        <joint name="l_fa" type="slide" axis="-1 0 0" range="0 0.05" damping="5" armature="0.01"/>
                        <geom name="l_pad_a" type="box" size="0.006 0.012 0.035" pos="0 0 0.04" rgba=".9 .5 .1 1" mass="0.05" friction="1.2 0.02 0.002" condim="4"/>
                      </body>
                      <body name="l_finger_b" pos="-0.055 0 0.03" gravcomp="1">
                        <joint name="l_fb" type="slide" axis="1 0 0" range="0 0.05" damping="5" armature="0.01"/>
                        <geom name="l_pad_b" type="box" size="0.006 0.012 0.035" pos="0 0 0.04" rgba=".9 .5 .1 1" mass="0.05" friction="1.2 0.02 0.002" condim="4"/>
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

    <body name="r_base" pos="0.35 -0.3 1.60" quat="0 1 0 0">
      <geom name="r_base_g" type="cylinder" size="0.06 0.03" pos="0 0 0.03" rgba=".3 .3 .35 1" mass="2"/>
      <body name="r_link1" pos="0 0 0.06" gravcomp="1">
        <joint name="r_j1" axis="0 0 1" range="-3.05 3.05" damping="2" armature="0.05"/>
        <geom type="capsule" fromto="0 0 0.06 0 0 0.09" size="0.045" rgba=".8 .8 .85 1" mass="1.5"/>
        <body name="r_link2" pos="0 0 0.10" gravcomp="1">
          <joint name="r_j2" axis="0 1 0" range="-2.2 2.2" damping="2" armature="0.05"/>
          <geom type="capsule" fromto="0 0 0.03 0 0 0.21" size="0.042" rgba=".8 .8 .85 1" mass="1.5"/>
          <body name="r_link3" pos="0 0 0.22" gravcomp="1">
            <joint name="r_j3" axis="0 0 1" range="-3.05 3.05" damping="1.5" armature="0.04"/>
            <geom type="capsule" fromto="0 0 0.02 0 0 0.2" size="0.038" rgba=".3 .5 .8 1" mass="1.2"/>
            <body name="r_link4" pos="0 0 0.23" gravcomp="1">
              <joint name="r_j4" axis="0 1 0" range="-2.5 2.5" damping="1.5" armature="0.04"/>
              <geom type="capsule" fromto="0 0 0.03 0 0 0.16" size="0.035" rgba=".8 .8 .85 1" mass="1.0"/>
              <body name="r_link5" pos="0 0 0.17" gravcomp="1">
                <joint name="r_j5" axis="0 0 1" range="-3.05 3.05" damping="1" armature="0.03"/>
                <geom type="capsule" fromto="0 0 0.02 0 0 0.16" size="0.032" rgba=".3 .5 .8 1" mass="0.8"/>
                <body name="r_link6" pos="0 0 0.18" gravcomp="1">
                  <joint name="r_j6" axis="0 1 0" range="-2.1 2.1" damping="1" armature="0.02"/>
                  <geom type="capsule" fromto="0 0 0.03 0 0 0.06" size="0.03" rgba=".8 .8 .85 1" mass="0.6"/>
                  <body name="r_link7" pos="0 0 0.08" gravcomp="1">
                    <joint name="r_j7" axis="0 0 1" range="-3.05 3.05" damping="0.5" armature="0.01"/>
                    <geom type="cylinder" size="0.03 0.01" pos="0 0 0.01" rgba=".2 .2 .2 1" mass="0.2"/>
                    <body name="r_hand" pos="0 0 0.02" gravcomp="1">
                      <geom name="r_palm" type="box" size="0.065 0.03 0.015" pos="0 0 0.015" rgba=".2 .2 .2 1" mass="0.4"/>
                      <body name="r_finger_a" pos="0.055 0 0.03" gravcomp="1">
                        <joint name="r_fa" type="slide" axis="-1 0 0" range="0 0.05" damping="5" armature="0.01"/>
                        <geom name="r_pad_a" type="box" size="0.006 0.012 0.035" pos="0 0 0.04" rgba=".9 .5 .1 1" mass="0.05" friction="1.2 0.02 0.002" condim="4"/>
                      </body>
                      <body name="r_finger_b" pos="-0.055 0 0.03" gravcomp="1">
                        <joint name="r_fb" type="slide" axis="1 0 0" range="0 0.05" damping="5" armature="0.01"/>
                        <geom name="r_pad_b" type="box" size="0.006 0.012 0.035" pos="0 0 0.04" rgba=".9 .5 .1 1" mass="0.05" friction="1.2 0.02 0.002" condim="4"/>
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
    <!-- objects -->
    <body name="cyl" pos="0.60 -0.15 0.82">
      <freejoint name="cyl_free"/>
      <geom name="cyl_geom" type="cylinder" size="0.03 0.07" mass="0.25" rgba=".8 .1 .1 1" friction="1 0.01 0.001" condim="6"/>
    </body>
    <body name="ball" pos="0.60 0.15 0.785">
      <freejoint name="ball_free"/>
      <geom name="ball_geom" type="sphere" size="0.035" mass="0.15" rgba=".1 .1 .8 1" friction="1 0.01 0.001" condim="6"/>
    </body>
  </worldbody>
  <actuator>
    <position joint="l_j1" kp="400" kv="20" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j2" kp="400" kv="20" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j3" kp="250" kv="12" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j4" kp="250" kv="12" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j5" kp="120" kv="6" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j6" kp="120" kv="6" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="l_j7" kp="60" kv="3" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position name="l_grip_a" joint="l_fa" kp="400" ctrlrange="0 0.05" forcerange="-25 25"/>
    <position name="l_grip_b" joint="l_fb" kp="400" ctrlrange="0 0.05" forcerange="-25 25"/>
    <position joint="r_j1" kp="400" kv="20" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j2" kp="400" kv="20" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j3" kp="250" kv="12" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j4" kp="250" kv="12" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j5" kp="120" kv="6" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j6" kp="120" kv="6" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position joint="r_j7" kp="60" kv="3" ctrlrange="-3.05 3.05" forcerange="-150 150"/>
    <position name="r_grip_a" joint="r_fa" kp="400" ctrlrange="0 0.05" forcerange="-25 25"/>
    <position name="r_grip_b" joint="r_fb" kp="400" ctrlrange="0 0.05" forcerange="-25 25"/>
  </actuator>
</mujoco>
