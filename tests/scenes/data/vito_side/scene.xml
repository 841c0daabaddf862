<mujoco model="vito_side">
  <!--
  The Vito scene (baton/scenes/vito, included unchanged) with a second, lower surface: a
  side table to the robot's right, its top 10 cm below the main table's and 5 cm from its
  edge. Only the right arm reaches it. For the derivation of several surfaces: each probed
  with the object resting on it, and the two joined where a hand reaches both.
  -->
  <include file="../../../../baton/scenes/vito/scene.xml"/>
  <worldbody>
    <body name="side_table" pos="0.42 -0.86 0">
      <geom name="side_top" type="box" pos="0 0 0.58" size="0.16 0.16 0.02" rgba="0.5 0.5 0.6 1" friction="0.8 0.01 0.001"/>
      <site name="side_surface" pos="0 0 0.60" size="0.01"/>
    </body>
  </worldbody>
</mujoco>
