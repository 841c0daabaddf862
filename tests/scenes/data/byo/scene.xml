<!-- A user's scene: the robot included from its own folder, a table drawn as a mesh, a can. -->
<mujoco model="byo">
  <include file="robot/arm6.xml"/>
  <option timestep="0.002"/>
  <asset>
    <mesh name="table" file="table.obj"/>
  </asset>
  <worldbody>
    <light pos="0 0 3"/>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="table" pos="0.3 -0.4 0">
      <geom name="table" type="mesh" mesh="table" pos="0 0 0.36"/>
      <geom type="box" size="0.02 0.02 0.18" pos="0.05 0.05 0.18"/>
      <geom type="box" size="0.02 0.02 0.18" pos="0.55 0.75 0.18"/>
    </body>
    <body name="can" pos="0.55 0.1 0.46">
      <freejoint/>
      <geom name="can" type="cylinder" size="0.03 0.06" mass="0.2" rgba="0.8 0.2 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
