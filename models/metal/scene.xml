<mujoco model="slinky_metal scene">
  <include file="slinky_metal.xml"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0.268 0.268 0.05" material="grid" friction="0.3 0 0" solref="-3.67309e+09 -9012.74" solimp="0.1 0.1 0.001 0.5 2" condim="3"/>
    <light name="key" pos="0 -0.134 0.268" dir="0 0.45 -0.9" castshadow="false"/>
    <light name="top" pos="0 0 0.335" dir="0 0 -1" castshadow="false"/>
  </worldbody>
</mujoco>
