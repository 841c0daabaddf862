<mujoco model="twin6 scene">
  <!--
  The Twin6 robot (twin6.xml) in front of a table, with a cylinder to move.
  Table top: the box geom table_top, its top face at z = 0.70 (x 0.25 .. 0.95,
  y -0.80 .. 0.80). Cylinder: radius 35 mm, height 0.20 m, 0.3 kg, on a free joint,
  standing on the right part of the table.
  -->
  <include file="twin6.xml"/>
  <statistic center="0.5 0 0.8" extent="1.2"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light pos="0.5 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" rgba="0.8 0.8 0.8 1"/>
    <body name="table" pos="0.60 0 0">
      <geom name="table_top" type="box" pos="0 0 0.68" size="0.35 0.80 0.02" rgba="0.6 0.45 0.3 1" friction="0.8 0.01 0.001"/>
      <geom name="table_leg_1" type="box" pos="0.3 0.75 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_2" type="box" pos="0.3 -0.75 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_3" type="box" pos="-0.3 0.75 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
      <geom name="table_leg_4" type="box" pos="-0.3 -0.75 0.33" size="0.02 0.02 0.33" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
    </body>
    <body name="cylinder" pos="0.55 -0.55 0.80">
      <freejoint name="cylinder"/>
      <geom name="cylinder" type="cylinder" size="0.035 0.10" mass="0.3" rgba="0.1 0.4 0.9 1" friction="1 0.01 0.001" condim="6" solref="0.005 1"/>
    </body>
  </worldbody>
</mujoco>
