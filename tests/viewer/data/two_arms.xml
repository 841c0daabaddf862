<!-- A small two-arm robot for the viewer's tests: a table, a torso, two 3-joint capsule arms
     with hand sites, and a free cylinder. Not a real robot; the real scene is scenes/vito. -->
<mujoco model="two_arms">
  <compiler angle="radian"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.9 0.9 0.9 1"/>
    <body name="table" pos="0.6 0 0.35">
      <geom name="table_top" type="box" size="0.4 0.6 0.35" rgba="0.6 0.4 0.2 1"/>
    </body>
    <body name="torso" pos="0 0 0.9">
      <geom name="torso_geom" type="cylinder" size="0.1 0.3" rgba="0.3 0.3 0.35 1"/>
      <body name="head" pos="0 0 0.4">
        <geom name="head_geom" type="sphere" size="0.1" rgba="0.8 0.8 0.8 1"/>
      </body>
      <body name="left_link1" pos="0 0.2 0.2">
        <joint name="left_j1" type="hinge" axis="0 0 1" range="-3 3"/>
        <geom name="left_link1_geom" type="capsule" fromto="0 0 0 0.25 0 0" size="0.04"/>
        <body name="left_link2" pos="0.25 0 0">
          <joint name="left_j2" type="hinge" axis="0 1 0" range="-3 3"/>
          <geom name="left_link2_geom" type="capsule" fromto="0 0 0 0.25 0 0" size="0.035"/>
          <body name="left_link3" pos="0.25 0 0">
            <joint name="left_j3" type="hinge" axis="0 1 0" range="-3 3"/>
            <geom name="left_palm" type="box" size="0.05 0.03 0.05" pos="0.05 0 0"/>
            <site name="left_hand" pos="0.1 0 0"/>
          </body>
        </body>
      </body>
      <body name="right_link1" pos="0 -0.2 0.2">
        <joint name="right_j1" type="hinge" axis="0 0 1" range="-3 3"/>
        <geom name="right_link1_geom" type="capsule" fromto="0 0 0 0.25 0 0" size="0.04"/>
        <body name="right_link2" pos="0.25 0 0">
          <joint name="right_j2" type="hinge" axis="0 1 0" range="-3 3"/>
          <geom name="right_link2_geom" type="capsule" fromto="0 0 0 0.25 0 0" size="0.035"/>
          <body name="right_link3" pos="0.25 0 0">
            <joint name="right_j3" type="hinge" axis="0 1 0" range="-3 3"/>
            <geom name="right_palm" type="box" size="0.05 0.03 0.05" pos="0.05 0 0"/>
            <site name="right_hand" pos="0.1 0 0"/>
          </body>
        </body>
      </body>
    </body>
    <body name="cylinder" pos="0.5 -0.3 0.8">
      <freejoint name="cylinder_free"/>
      <geom name="cylinder_geom" type="cylinder" size="0.035 0.1" rgba="0.2 0.5 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
