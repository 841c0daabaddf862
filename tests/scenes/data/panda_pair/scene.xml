<mujoco model="panda_pair">
  <compiler angle="radian" autolimits="true"/>
  <option integrator="implicitfast" timestep="0.002" cone="elliptic" impratio="10" noslip_iterations="10"/>
  <default>
    <default class="panda">
      <joint armature="0.1" damping="1" axis="0 0 1" range="-2.8973 2.8973"/>
      <general dyntype="none" biastype="affine" ctrlrange="-2.8973 2.8973" forcerange="-87 87"/>
      <default class="finger">
        <joint axis="0 1 0" type="slide" range="0 0.04"/>
      </default>
      <default class="coll">
        <geom rgba="0.9 0.9 0.9 1"/>
      </default>
      <default class="pad">
        <geom rgba="0.2 0.2 0.2 1" friction="1.5 0.01 0.001" condim="4"/>
      </default>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="table">
      <geom name="table_top" type="box" pos="0 0 0.40" size="0.35 0.45 0.02" rgba="0.6 0.4 0.2 1" friction="1 0.005 0.0001"/>
      <geom type="box" pos="0.3 0.4 0.19" size="0.02 0.02 0.19"/>
      <geom type="box" pos="-0.3 0.4 0.19" size="0.02 0.02 0.19"/>
      <geom type="box" pos="0.3 -0.4 0.19" size="0.02 0.02 0.19"/>
      <geom type="box" pos="-0.3 -0.4 0.19" size="0.02 0.02 0.19"/>
    </body>
    <geom name="left_pedestal" type="box" pos="-0.55 0 0.2" size="0.1 0.1 0.2" rgba="0.3 0.3 0.3 1"/>
    <geom name="right_pedestal" type="box" pos="0.55 0 0.2" size="0.1 0.1 0.2" rgba="0.3 0.3 0.3 1"/>

    <body name="left_link0" childclass="panda" pos="-0.55 0 0.4" quat="1 0 0 0">
      <inertial mass="0.63" pos="-0.04 0 0.05" diaginertia="0.003 0.003 0.003"/>
      <geom class="coll" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.07"/>
      <body name="left_link1" pos="0 0 0.333">
        <inertial mass="4.97" pos="0 0 -0.05" diaginertia="0.7 0.7 0.01"/>
        <joint name="left_joint1"/>
        <geom class="coll" type="cylinder" fromto="0 0 -0.18 0 0 -0.03" size="0.06"/>
        <body name="left_link2" quat="1 -1 0 0">
          <inertial mass="0.65" pos="0 -0.03 0.03" diaginertia="0.008 0.03 0.03"/>
          <joint name="left_joint2" range="-1.7628 1.7628"/>
          <geom class="coll" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <geom class="coll" type="capsule" fromto="0 -0.07 0 0 -0.19 0" size="0.05"/>
          <body name="left_link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial mass="3.23" pos="0.03 0.04 -0.07" diaginertia="0.04 0.04 0.01"/>
            <joint name="left_joint3"/>
            <geom class="coll" type="capsule" fromto="0 0 -0.1 0 0 -0.02" size="0.05"/>
            <geom class="coll" type="cylinder" fromto="0.0825 0.055 0 0.0825 -0.055 0" size="0.055"/>
            <body name="left_link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial mass="3.59" pos="-0.05 0.1 0.03" diaginertia="0.03 0.03 0.01"/>
              <joint name="left_joint4" range="-3.0718 -0.0698"/>
              <geom class="coll" type="capsule" fromto="-0.02 0.08 0 -0.0825 0.2 0" size="0.045"/>
              <body name="left_link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial mass="1.23" pos="0 0.04 -0.1" diaginertia="0.04 0.03 0.01"/>
                <joint name="left_joint5"/>
                <geom class="coll" type="capsule" fromto="0 0 -0.22 0 0 -0.08" size="0.045"/>
                <geom class="coll" type="cylinder" fromto="0 0.05 0 0 -0.05 0" size="0.04"/>
                <body name="left_link6" quat="1 1 0 0">
                  <inertial mass="1.67" pos="0.06 0 0" diaginertia="0.003 0.004 0.005"/>
                  <joint name="left_joint6" range="-0.0175 3.7525"/>
                  <geom class="coll" type="capsule" fromto="0.03 0 0 0.088 0 0" size="0.04"/>
                  <body name="left_link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial mass="0.74" pos="0 0 0.08" diaginertia="0.01 0.01 0.01"/>
                    <joint name="left_joint7"/>
                    <geom class="coll" type="cylinder" fromto="0 0 0.02 0 0 0.085" size="0.035"/>
                    <body name="left_hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <inertial mass="0.73" pos="0 0 0.03" diaginertia="0.001 0.0025 0.0017"/>
                      <geom class="coll" type="box" pos="0 0 0.03" size="0.03 0.1 0.025"/>
                      <body name="left_left_finger" pos="0 0 0.0584">
                        <inertial mass="0.015" pos="0 0 0" diaginertia="2.4e-06 2.3e-06 7e-07"/>
                        <joint name="left_finger_joint1" class="finger"/>
                        <geom class="coll" type="box" pos="0 0.0115 0.025" size="0.009 0.0075 0.03"/>
                        <geom class="pad" type="box" pos="0 0.004 0.045" size="0.009 0.0025 0.01"/>
                      </body>
                      <body name="left_right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <inertial mass="0.015" pos="0 0 0" diaginertia="2.4e-06 2.3e-06 7e-07"/>
                        <joint name="left_finger_joint2" class="finger"/>
                        <geom class="coll" type="box" pos="0 0.0115 0.025" size="0.009 0.0075 0.03"/>
                        <geom class="pad" type="box" pos="0 0.004 0.045" size="0.009 0.0025 0.01"/>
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

    <body name="right_link0" childclass="panda" pos="0.55 0 0.4" quat="0 0 0 1">
      <inertial mass="0.63" pos="-0.04 0 0.05" diaginertia="0.003 0.003 0.003"/>
      <geom class="coll" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.07"/>
      <body name="right_link1" pos="0 0 0.333">
        <inertial mass="4.97" pos="0 0 -0.05" diaginertia="0.7 0.7 0.01"/>
        <joint name="right_joint1"/>
        <geom class="coll" type="cylinder" fromto="0 0 -0.18 0 0 -0.03" size="0.06"/>
        <body name="right_link2" quat="1 -1 0 0">
          <inertial mass="0.65" pos="0 -0.03 0.03" diaginertia="0.008 0.03 0.03"/>
          <joint name="right_joint2" range="-1.7628 1.7628"/>
          <geom class="coll" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <geom class="coll" type="capsule" fromto="0 -0.07 0 0 -0.19 0" size="0.05"/>
          <body name="right_link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial mass="3.23" pos="0.03 0.04 -0.07" diaginertia="0.04 0.04 0.01"/>
            <joint name="right_joint3"/>
            <geom class="coll" type="capsule" fromto="0 0 -0.1 0 0 -0.02" size="0.05"/>
            <geom class="coll" type="cylinder" fromto="0.0825 0.055 0 0.0825 -0.055 0" size="0.055"/>
            <body name="right_link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial mass="3.59" pos="-0.05 0.1 0.03" diaginertia="0.03 0.03 0.01"/>
              <joint name="right_joint4" range="-3.0718 -0.0698"/>
              <geom class="coll" type="capsule" fromto="-0.02 0.08 0 -0.0825 0.2 0" size="0.045"/>
              <body name="right_link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial mass="1.23" pos="0 0.04 -0.1" diaginertia="0.04 0.03 0.01"/>
                <joint name="right_joint5"/>
                <geom class="coll" type="capsule" fromto="0 0 -0.22 0 0 -0.08" size="0.045"/>
                <geom class="coll" type="cylinder" fromto="0 0.05 0 0 -0.05 0" size="0.04"/>
                <body name="right_link6" quat="1 1 0 0">
                  <inertial mass="1.67" pos="0.06 0 0" diaginertia="0.003 0.004 0.005"/>
                  <joint name="right_joint6" range="-0.0175 3.7525"/>
                  <geom class="coll" type="capsule" fromto="0.03 0 0 0.088 0 0" size="0.04"/>
                  <body name="right_link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial mass="0.74" pos="0 0 0.08" diaginertia="0.01 0.01 0.01"/>
                    <joint name="right_joint7"/>
                    <geom class="coll" type="cylinder" fromto="0 0 0.02 0 0 0.085" size="0.035"/>
                    <body name="right_hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <inertial mass="0.73" pos="0 0 0.03" diaginertia="0.001 0.0025 0.0017"/>
                      <geom class="coll" type="box" pos="0 0 0.03" size="0.03 0.1 0.025"/>
                      <body name="right_left_finger" pos="0 0 0.0584">
                        <inertial mass="0.015" pos="0 0 0" diaginertia="2.4e-06 2.3e-06 7e-07"/>
                        <joint name="right_finger_joint1" class="finger"/>
                        <geom class="coll" type="box" pos="0 0.0115 0.025" size="0.009 0.0075 0.03"/>
                        <geom class="pad" type="box" pos="0 0.004 0.045" size="0.009 0.0025 0.01"/>
                      </body>
                      <body name="right_right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <inertial mass="0.015" pos="0 0 0" diaginertia="2.4e-06 2.3e-06 7e-07"/>
                        <joint name="right_finger_joint2" class="finger"/>
                        <geom class="coll" type="box" pos="0 0.0115 0.025" size="0.009 0.0075 0.03"/>
                        <geom class="pad" type="box" pos="0 0.004 0.045" size="0.009 0.0025 0.01"/>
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
    <body name="box" pos="-0.15 0.2 0.445">
      <freejoint name="box_free"/>
      <geom name="box" type="box" size="0.025 0.025 0.025" mass="0.1" friction="1 0.005 0.0001" condim="4" rgba="0.2 0.6 0.9 1"/>
    </body>
    <body name="cylinder" pos="0.15 -0.2 0.48">
      <freejoint name="cylinder_free"/>
      <geom name="cylinder" type="cylinder" size="0.025 0.06" mass="0.15" friction="1 0.01 0.001" condim="6" rgba="0.9 0.3 0.2 1"/>
    </body>
  </worldbody>
  <tendon>
    <fixed name="split_left">
      <joint joint="left_finger_joint1" coef="0.5"/>
      <joint joint="left_finger_joint2" coef="0.5"/>
    </fixed>
    <fixed name="split_right">
      <joint joint="right_finger_joint1" coef="0.5"/>
      <joint joint="right_finger_joint2" coef="0.5"/>
    </fixed>
  </tendon>
  <equality>
    <joint joint1="left_finger_joint1" joint2="left_finger_joint2" polycoef="0 1 0 0 0" solimp="0.95 0.99 0.001" solref="0.005 1"/>
    <joint joint1="right_finger_joint1" joint2="right_finger_joint2" polycoef="0 1 0 0 0" solimp="0.95 0.99 0.001" solref="0.005 1"/>
  </equality>
  <actuator>
    <general class="panda" name="left_actuator1" joint="left_joint1" gainprm="4500" biasprm="0 -4500 -450"/>
    <general class="panda" name="left_actuator2" joint="left_joint2" gainprm="4500" biasprm="0 -4500 -450" ctrlrange="-1.7628 1.7628"/>
    <general class="panda" name="left_actuator3" joint="left_joint3" gainprm="3500" biasprm="0 -3500 -350"/>
    <general class="panda" name="left_actuator4" joint="left_joint4" gainprm="3500" biasprm="0 -3500 -350" ctrlrange="-3.0718 -0.0698"/>
    <general class="panda" name="left_actuator5" joint="left_joint5" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
    <general class="panda" name="left_actuator6" joint="left_joint6" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12" ctrlrange="-0.0175 3.7525"/>
    <general class="panda" name="left_actuator7" joint="left_joint7" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
    <general class="panda" name="left_gripper" tendon="split_left" forcerange="-100 100" ctrlrange="0 255" gainprm="0.01568627451 0 0" biasprm="0 -100 -10"/>
    <general class="panda" name="right_actuator1" joint="right_joint1" gainprm="4500" biasprm="0 -4500 -450"/>
    <general class="panda" name="right_actuator2" joint="right_joint2" gainprm="4500" biasprm="0 -4500 -450" ctrlrange="-1.7628 1.7628"/>
    <general class="panda" name="right_actuator3" joint="right_joint3" gainprm="3500" biasprm="0 -3500 -350"/>
    <general class="panda" name="right_actuator4" joint="right_joint4" gainprm="3500" biasprm="0 -3500 -350" ctrlrange="-3.0718 -0.0698"/>
    <general class="panda" name="right_actuator5" joint="right_joint5" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
    <general class="panda" name="right_actuator6" joint="right_joint6" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12" ctrlrange="-0.0175 3.7525"/>
    <general class="panda" name="right_actuator7" joint="right_joint7" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
    <general class="panda" name="right_gripper" tendon="split_right" forcerange="-100 100" ctrlrange="0 255" gainprm="0.01568627451 0 0" biasprm="0 -100 -10"/>
  </actuator>
  <keyframe>
    <key name="home"
      qpos="0 -0.6 0 -2.6 0 2.0 0.785 0.04 0.04 0 -0.6 0 -2.6 0 2.0 0.785 0.04 0.04 -0.15 0.2 0.445 1 0 0 0 0.15 -0.2 0.48 1 0 0 0"
      ctrl="0 -0.6 0 -2.6 0 2.0 0.785 255 0 -0.6 0 -2.6 0 2.0 0.785 255"/>
  </keyframe>
</mujoco>
