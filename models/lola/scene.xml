<!-- LOLA on a floor, for MuJoCo's `simulate` viewer: simulate models/lola/scene.xml
     (the testbed composes its worlds from lola.xml and the scenario's terrain instead). -->
<mujoco model="lola scene">
  <include file="lola.xml"/>
  <worldbody>
    <light name="sun" pos="0 0 5" dir="0 0 -1" type="directional"/>
    <geom name="floor" type="plane" size="0 0 0.05" contype="0" conaffinity="1" condim="3" friction="1 0.02 0.001"/>
  </worldbody>
</mujoco>
