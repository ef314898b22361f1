<mujoco model="slinky_mini scene">
  <include file="slinky_mini.xml"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0.29372 0.29372 0.05" material="grid" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1 0.001 0.5 2" condim="3"/>
    <light name="key" pos="0 -0.14686 0.29372" dir="0 0.45 -0.9" castshadow="false"/>
    <light name="top" pos="0 0 0.36715" dir="0 0 -1" castshadow="false"/>
  </worldbody>
</mujoco>
