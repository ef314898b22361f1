<mujoco model="slinky_mini">
  <compiler angle="radian"/>

  <option timestep="2.44167e-05" integrator="implicitfast"/>

  <statistic extent="0.07343" center="0 0 0.01465"/>

  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>

  <worldbody>
    <camera name="side" quat="0.707107 0.707107 0 0" pos="0 -0.163341 0.01465"/>
    <camera name="top" quat="1 2.80914e-06 0 0" pos="0 -1e-06 0.192641"/>
    <camera name="iso" quat="0.811731 0.441188 0.182746 0.33623" pos="0.0980043 -0.0980043 0.104487"/>
    <body name="seg_0000" pos="0.036715 0 0.001465" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
      <joint name="seg_0000_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
      <joint name="seg_0000_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
      <joint name="seg_0000_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
      <geom name="seg_0000_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0001" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0001_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0001_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0001_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0001_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0002" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0002_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0002_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0002_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0002_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0003" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0003_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0003_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0003_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0003_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0004_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0004_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0004_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0004_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0004" pos="0.0183575 0.0317961 0.00195333" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0004_free" type="free"/>
      <geom name="seg_0004_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0005" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0005_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0005_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0005_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0005_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0006" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0006_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0006_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0006_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0006_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0007" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0007_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0007_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0007_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0007_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0008_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0008_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0008_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0008_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0008" pos="-0.0183575 0.0317961 0.00244167" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0008_free" type="free"/>
      <geom name="seg_0008_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0009" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0009_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0009_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0009_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0009_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0010" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0010_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0010_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0010_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0010_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0011" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0011_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0011_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0011_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0011_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0012_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0012_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0012_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0012_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0012" pos="-0.036715 0 0.00293" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0012_free" type="free"/>
      <geom name="seg_0012_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0013" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0013_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0013_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0013_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0013_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0014" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0014_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0014_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0014_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0014_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0015" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0015_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0015_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0015_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0015_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0016_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0016_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0016_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0016_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0016" pos="-0.0183575 -0.0317961 0.00341833" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0016_free" type="free"/>
      <geom name="seg_0016_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0017" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0017_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0017_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0017_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0017_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0018" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0018_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0018_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0018_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0018_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_00" size="0.0021975" rgba="0.95 0.095 0.095 1"/>
          <body name="seg_0019" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0019_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0019_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0019_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0019_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0020_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0020_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0020_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0020_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0020" pos="0.0183575 -0.0317961 0.00390667" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0020_free" type="free"/>
      <geom name="seg_0020_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0021" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0021_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0021_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0021_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0021_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0022" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0022_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0022_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0022_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0022_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0023" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0023_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0023_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0023_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0023_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0024_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0024_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0024_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0024_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0024" pos="0.036715 0 0.004395" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0024_free" type="free"/>
      <geom name="seg_0024_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0025" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0025_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0025_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0025_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0025_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0026" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0026_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0026_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0026_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0026_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0027" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0027_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0027_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0027_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0027_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0028_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0028_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0028_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0028_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0028" pos="0.0183575 0.0317961 0.00488333" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0028_free" type="free"/>
      <geom name="seg_0028_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0029" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0029_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0029_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0029_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0029_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0030" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0030_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0030_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0030_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0030_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0031" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0031_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0031_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0031_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0031_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0032_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0032_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0032_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0032_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0032" pos="-0.0183575 0.0317961 0.00537167" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0032_free" type="free"/>
      <geom name="seg_0032_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0033" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0033_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0033_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0033_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0033_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0034" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0034_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0034_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0034_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0034_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0035" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0035_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0035_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0035_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0035_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0036_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0036_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0036_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0036_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0036" pos="-0.036715 0 0.00586" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0036_free" type="free"/>
      <geom name="seg_0036_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0037" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0037_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0037_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0037_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0037_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0038" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0038_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0038_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0038_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0038_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0039" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0039_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0039_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0039_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0039_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0040_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0040_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0040_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0040_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0040" pos="-0.0183575 -0.0317961 0.00634833" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0040_free" type="free"/>
      <geom name="seg_0040_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0041" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0041_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0041_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0041_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0041_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0042" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0042_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0042_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0042_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0042_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_01" size="0.0021975" rgba="0.95 0.608 0.095 1"/>
          <body name="seg_0043" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0043_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0043_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0043_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0043_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0044_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0044_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0044_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0044_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0044" pos="0.0183575 -0.0317961 0.00683667" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0044_free" type="free"/>
      <geom name="seg_0044_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0045" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0045_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0045_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0045_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0045_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0046" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0046_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0046_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0046_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0046_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0047" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0047_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0047_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0047_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0047_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0048_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0048_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0048_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0048_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0048" pos="0.036715 0 0.007325" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0048_free" type="free"/>
      <geom name="seg_0048_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0049" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0049_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0049_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0049_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0049_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0050" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0050_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0050_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0050_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0050_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0051" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0051_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0051_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0051_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0051_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0052_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0052_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0052_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0052_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0052" pos="0.0183575 0.0317961 0.00781333" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0052_free" type="free"/>
      <geom name="seg_0052_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0053" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0053_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0053_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0053_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0053_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0054" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0054_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0054_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0054_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0054_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0055" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0055_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0055_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0055_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0055_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0056_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0056_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0056_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0056_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0056" pos="-0.0183575 0.0317961 0.00830167" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0056_free" type="free"/>
      <geom name="seg_0056_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0057" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0057_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0057_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0057_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0057_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0058" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0058_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0058_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0058_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0058_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0059" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0059_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0059_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0059_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0059_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0060_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0060_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0060_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0060_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0060" pos="-0.036715 0 0.00879" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0060_free" type="free"/>
      <geom name="seg_0060_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0061" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0061_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0061_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0061_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0061_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0062" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0062_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0062_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0062_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0062_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0063" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0063_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0063_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0063_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0063_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0064_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0064_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0064_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0064_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0064" pos="-0.0183575 -0.0317961 0.00927833" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0064_free" type="free"/>
      <geom name="seg_0064_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0065" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0065_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0065_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0065_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0065_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0066" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0066_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0066_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0066_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0066_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_02" size="0.0021975" rgba="0.779 0.95 0.095 1"/>
          <body name="seg_0067" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0067_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0067_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0067_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0067_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0068_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0068_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0068_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0068_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0068" pos="0.0183575 -0.0317961 0.00976667" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0068_free" type="free"/>
      <geom name="seg_0068_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0069" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0069_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0069_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0069_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0069_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0070" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0070_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0070_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0070_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0070_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0071" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0071_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0071_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0071_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0071_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0072_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0072_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0072_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0072_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0072" pos="0.036715 0 0.010255" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0072_free" type="free"/>
      <geom name="seg_0072_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0073" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0073_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0073_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0073_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0073_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0074" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0074_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0074_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0074_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0074_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0075" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0075_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0075_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0075_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0075_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0076_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0076_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0076_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0076_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0076" pos="0.0183575 0.0317961 0.0107433" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0076_free" type="free"/>
      <geom name="seg_0076_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0077" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0077_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0077_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0077_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0077_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0078" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0078_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0078_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0078_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0078_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0079" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0079_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0079_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0079_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0079_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0080_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0080_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0080_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0080_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0080" pos="-0.0183575 0.0317961 0.0112317" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0080_free" type="free"/>
      <geom name="seg_0080_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0081" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0081_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0081_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0081_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0081_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0082" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0082_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0082_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0082_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0082_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0083" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0083_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0083_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0083_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0083_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0084_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0084_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0084_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0084_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0084" pos="-0.036715 0 0.01172" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0084_free" type="free"/>
      <geom name="seg_0084_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0085" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0085_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0085_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0085_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0085_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0086" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0086_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0086_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0086_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0086_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0087" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0087_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0087_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0087_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0087_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0088_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0088_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0088_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0088_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0088" pos="-0.0183575 -0.0317961 0.0122083" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0088_free" type="free"/>
      <geom name="seg_0088_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0089" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0089_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0089_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0089_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0089_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0090" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0090_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0090_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0090_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0090_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_03" size="0.0021975" rgba="0.266 0.95 0.095 1"/>
          <body name="seg_0091" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0091_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0091_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0091_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0091_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0092_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0092_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0092_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0092_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0092" pos="0.0183575 -0.0317961 0.0126967" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0092_free" type="free"/>
      <geom name="seg_0092_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0093" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0093_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0093_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0093_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0093_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0094" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0094_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0094_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0094_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0094_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0095" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0095_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0095_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0095_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0095_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0096_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0096_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0096_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0096_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0096" pos="0.036715 0 0.013185" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0096_free" type="free"/>
      <geom name="seg_0096_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0097" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0097_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0097_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0097_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0097_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0098" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0098_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0098_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0098_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0098_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0099" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0099_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0099_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0099_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0099_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0100_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0100_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0100_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0100_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0100" pos="0.0183575 0.0317961 0.0136733" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0100_free" type="free"/>
      <geom name="seg_0100_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0101" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0101_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0101_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0101_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0101_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0102" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0102_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0102_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0102_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0102_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0103" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0103_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0103_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0103_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0103_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0104_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0104_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0104_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0104_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0104" pos="-0.0183575 0.0317961 0.0141617" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0104_free" type="free"/>
      <geom name="seg_0104_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0105" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0105_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0105_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0105_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0105_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0106" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0106_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0106_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0106_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0106_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0107" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0107_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0107_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0107_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0107_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0108_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0108_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0108_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0108_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0108" pos="-0.036715 0 0.01465" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0108_free" type="free"/>
      <geom name="seg_0108_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0109" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0109_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0109_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0109_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0109_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0110" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0110_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0110_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0110_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0110_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0111" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0111_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0111_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0111_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0111_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0112_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0112_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0112_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0112_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0112" pos="-0.0183575 -0.0317961 0.0151383" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0112_free" type="free"/>
      <geom name="seg_0112_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0113" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0113_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0113_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0113_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0113_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0114" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0114_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0114_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0114_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0114_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_04" size="0.0021975" rgba="0.095 0.95 0.437 1"/>
          <body name="seg_0115" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0115_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0115_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0115_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0115_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0116_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0116_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0116_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0116_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0116" pos="0.0183575 -0.0317961 0.0156267" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0116_free" type="free"/>
      <geom name="seg_0116_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0117" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0117_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0117_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0117_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0117_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0118" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0118_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0118_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0118_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0118_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0119" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0119_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0119_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0119_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0119_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0120_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0120_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0120_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0120_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0120" pos="0.036715 0 0.016115" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0120_free" type="free"/>
      <geom name="seg_0120_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0121" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0121_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0121_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0121_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0121_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0122" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0122_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0122_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0122_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0122_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0123" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0123_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0123_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0123_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0123_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0124_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0124_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0124_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0124_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0124" pos="0.0183575 0.0317961 0.0166033" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0124_free" type="free"/>
      <geom name="seg_0124_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0125" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0125_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0125_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0125_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0125_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0126" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0126_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0126_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0126_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0126_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0127" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0127_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0127_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0127_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0127_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0128_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0128_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0128_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0128_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0128" pos="-0.0183575 0.0317961 0.0170917" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0128_free" type="free"/>
      <geom name="seg_0128_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0129" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0129_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0129_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0129_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0129_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0130" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0130_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0130_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0130_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0130_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0131" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0131_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0131_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0131_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0131_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0132_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0132_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0132_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0132_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0132" pos="-0.036715 0 0.01758" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0132_free" type="free"/>
      <geom name="seg_0132_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0133" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0133_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0133_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0133_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0133_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0134" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0134_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0134_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0134_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0134_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0135" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0135_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0135_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0135_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0135_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0136_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0136_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0136_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0136_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0136" pos="-0.0183575 -0.0317961 0.0180683" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0136_free" type="free"/>
      <geom name="seg_0136_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0137" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0137_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0137_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0137_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0137_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0138" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0138_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0138_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0138_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0138_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_05" size="0.0021975" rgba="0.095 0.95 0.95 1"/>
          <body name="seg_0139" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0139_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0139_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0139_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0139_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0140_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0140_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0140_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0140_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0140" pos="0.0183575 -0.0317961 0.0185567" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0140_free" type="free"/>
      <geom name="seg_0140_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0141" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0141_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0141_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0141_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0141_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0142" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0142_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0142_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0142_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0142_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0143" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0143_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0143_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0143_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0143_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0144_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0144_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0144_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0144_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0144" pos="0.036715 0 0.019045" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0144_free" type="free"/>
      <geom name="seg_0144_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0145" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0145_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0145_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0145_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0145_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0146" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0146_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0146_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0146_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0146_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0147" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0147_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0147_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0147_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0147_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0148_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0148_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0148_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0148_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0148" pos="0.0183575 0.0317961 0.0195333" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0148_free" type="free"/>
      <geom name="seg_0148_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0149" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0149_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0149_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0149_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0149_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0150" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0150_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0150_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0150_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0150_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0151" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0151_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0151_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0151_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0151_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0152_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0152_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0152_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0152_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0152" pos="-0.0183575 0.0317961 0.0200217" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0152_free" type="free"/>
      <geom name="seg_0152_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0153" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0153_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0153_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0153_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0153_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0154" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0154_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0154_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0154_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0154_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0155" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0155_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0155_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0155_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0155_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0156_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0156_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0156_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0156_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0156" pos="-0.036715 0 0.02051" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0156_free" type="free"/>
      <geom name="seg_0156_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0157" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0157_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0157_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0157_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0157_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0158" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0158_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0158_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0158_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0158_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0159" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0159_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0159_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0159_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0159_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0160_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0160_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0160_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0160_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0160" pos="-0.0183575 -0.0317961 0.0209983" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0160_free" type="free"/>
      <geom name="seg_0160_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0161" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0161_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0161_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0161_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0161_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0162" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0162_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0162_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0162_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0162_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_06" size="0.0021975" rgba="0.095 0.437 0.95 1"/>
          <body name="seg_0163" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0163_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0163_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0163_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0163_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0164_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0164_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0164_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0164_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0164" pos="0.0183575 -0.0317961 0.0214867" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0164_free" type="free"/>
      <geom name="seg_0164_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0165" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0165_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0165_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0165_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0165_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0166" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0166_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0166_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0166_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0166_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0167" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0167_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0167_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0167_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0167_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0168_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0168_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0168_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0168_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0168" pos="0.036715 0 0.021975" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0168_free" type="free"/>
      <geom name="seg_0168_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0169" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0169_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0169_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0169_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0169_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0170" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0170_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0170_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0170_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0170_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0171" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0171_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0171_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0171_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0171_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0172_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0172_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0172_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0172_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0172" pos="0.0183575 0.0317961 0.0224633" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0172_free" type="free"/>
      <geom name="seg_0172_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0173" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0173_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0173_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0173_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0173_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0174" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0174_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0174_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0174_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0174_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0175" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0175_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0175_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0175_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0175_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0176_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0176_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0176_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0176_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0176" pos="-0.0183575 0.0317961 0.0229517" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0176_free" type="free"/>
      <geom name="seg_0176_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0177" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0177_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0177_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0177_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0177_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0178" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0178_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0178_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0178_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0178_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0179" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0179_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0179_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0179_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0179_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0180_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0180_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0180_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0180_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0180" pos="-0.036715 0 0.02344" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0180_free" type="free"/>
      <geom name="seg_0180_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0181" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0181_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0181_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0181_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0181_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0182" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0182_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0182_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0182_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0182_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0183" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0183_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0183_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0183_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0183_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0184_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0184_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0184_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0184_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0184" pos="-0.0183575 -0.0317961 0.0239283" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0184_free" type="free"/>
      <geom name="seg_0184_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0185" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0185_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0185_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0185_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0185_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0186" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0186_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0186_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0186_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0186_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_07" size="0.0021975" rgba="0.266 0.095 0.95 1"/>
          <body name="seg_0187" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0187_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0187_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0187_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0187_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0188_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0188_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0188_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0188_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0188" pos="0.0183575 -0.0317961 0.0244167" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0188_free" type="free"/>
      <geom name="seg_0188_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0189" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0189_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0189_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0189_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0189_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0190" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0190_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0190_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0190_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0190_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0191" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0191_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0191_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0191_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0191_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0192_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0192_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0192_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0192_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0192" pos="0.036715 0 0.024905" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0192_free" type="free"/>
      <geom name="seg_0192_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0193" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0193_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0193_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0193_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0193_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0194" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0194_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0194_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0194_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0194_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0195" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0195_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0195_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0195_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0195_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0196_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0196_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0196_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0196_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0196" pos="0.0183575 0.0317961 0.0253933" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0196_free" type="free"/>
      <geom name="seg_0196_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0197" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0197_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0197_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0197_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0197_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0198" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0198_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0198_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0198_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0198_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0199" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0199_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0199_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0199_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0199_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0200_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0200_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0200_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0200_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0200" pos="-0.0183575 0.0317961 0.0258817" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0200_free" type="free"/>
      <geom name="seg_0200_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0201" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0201_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0201_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0201_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0201_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0202" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0202_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0202_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0202_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0202_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0203" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0203_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0203_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0203_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0203_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0204_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0204_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0204_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0204_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0204" pos="-0.036715 0 0.02637" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0204_free" type="free"/>
      <geom name="seg_0204_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0205" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0205_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0205_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0205_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0205_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0206" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0206_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0206_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0206_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0206_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0207" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0207_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0207_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0207_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0207_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0208_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0208_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0208_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0208_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0208" pos="-0.0183575 -0.0317961 0.0268583" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0208_free" type="free"/>
      <geom name="seg_0208_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0209" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0209_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0209_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0209_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0209_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0210" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0210_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0210_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0210_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0210_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_08" size="0.0021975" rgba="0.779 0.095 0.95 1"/>
          <body name="seg_0211" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0211_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0211_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0211_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0211_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0212_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0212_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0212_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0212_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0212" pos="0.0183575 -0.0317961 0.0273467" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0212_free" type="free"/>
      <geom name="seg_0212_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0213" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0213_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0213_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0213_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0213_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0214" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0214_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0214_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0214_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0214_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0215" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0215_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0215_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0215_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0215_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0216_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0216_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0216_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0216_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0216" pos="0.036715 0 0.027835" quat="0.659332 0.004788 -0.00419896 0.751825">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0216_free" type="free"/>
      <geom name="seg_0216_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0217" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0217_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0217_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0217_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0217_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0218" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0218_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0218_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0218_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0218_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0219" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0219_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0219_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0219_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0219_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0220_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0220_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0220_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0220_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0220" pos="0.0183575 0.0317961 0.0283233" quat="0.195086 0.00624601 -0.00124241 0.980765">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0220_free" type="free"/>
      <geom name="seg_0220_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0221" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0221_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0221_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0221_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0221_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0222" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0222_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0222_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0222_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0222_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0223" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0223_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0223_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0223_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0223_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0224_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0224_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0224_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0224_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0224" pos="-0.0183575 0.0317961 0.0288117" quat="-0.321433 0.00603041 0.00204705 0.946911">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0224_free" type="free"/>
      <geom name="seg_0224_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0225" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0225_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0225_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0225_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0225_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0226" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0226_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0226_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0226_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0226_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0227" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0227_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0227_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0227_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0227_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0228_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0228_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0228_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0228_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0228" pos="-0.036715 0 0.0293" quat="0.751825 -0.00419896 -0.004788 -0.659332">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0228_free" type="free"/>
      <geom name="seg_0228_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0229" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0229_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0229_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0229_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0229_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0230" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0230_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0230_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0230_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0230_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0231" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0231_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0231_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0231_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0231_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0232_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0232_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0232_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0232_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0232" pos="-0.0183575 -0.0317961 0.0297883" quat="0.980765 -0.00124241 -0.00624601 -0.195086">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0232_free" type="free"/>
      <geom name="seg_0232_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0233" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0233_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0233_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0233_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0233_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0234" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0234_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0234_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0234_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0234_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_09" size="0.0021975" rgba="0.95 0.095 0.608 1"/>
          <body name="seg_0235" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0235_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0235_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0235_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0235_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0236_dummy" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
              <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
              <joint name="seg_0236_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
              <joint name="seg_0236_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
              <joint name="seg_0236_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0236" pos="0.0183575 -0.0317961 0.0302767" quat="0.946911 0.00204705 -0.00603041 0.321433">
      <inertial pos="0.00479266 -0.000209341 0" mass="2.91665e-05" diaginertia="3.15549e-11 2.39439e-10 2.39695e-10"/>
      <joint name="seg_0236_free" type="free"/>
      <geom name="seg_0236_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0237" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
        <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
        <joint name="seg_0237_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
        <joint name="seg_0237_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
        <joint name="seg_0237_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
        <geom name="seg_0237_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0238" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
          <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
          <joint name="seg_0238_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
          <joint name="seg_0238_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
          <joint name="seg_0238_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
          <geom name="seg_0238_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0239" pos="0.00958532 0 0" quat="0.991445 0.00166245 0 0.130516">
            <inertial pos="0.00479266 -0.000209341 0" mass="5.83331e-05" diaginertia="6.31097e-11 4.78878e-10 4.7939e-10"/>
            <joint name="seg_0239_twist" stiffness="0.322587" armature="6.21716e-09" damping="0.0010283" axis="1 0 0"/>
            <joint name="seg_0239_bend_out" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963" axis="0 1 0"/>
            <joint name="seg_0239_bend_in" stiffness="0.451621" armature="8.31118e-09" damping="0.00143963"/>
            <geom name="seg_0239_geom" size="0.001465 0.00479266" pos="0.00479266 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="-1.86374e+08 -4938.11" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="seg_0003" body2="seg_0004"/>
    <exclude body1="seg_0007" body2="seg_0008"/>
    <exclude body1="seg_0011" body2="seg_0012"/>
    <exclude body1="seg_0015" body2="seg_0016"/>
    <exclude body1="seg_0019" body2="seg_0020"/>
    <exclude body1="seg_0023" body2="seg_0024"/>
    <exclude body1="seg_0027" body2="seg_0028"/>
    <exclude body1="seg_0031" body2="seg_0032"/>
    <exclude body1="seg_0035" body2="seg_0036"/>
    <exclude body1="seg_0039" body2="seg_0040"/>
    <exclude body1="seg_0043" body2="seg_0044"/>
    <exclude body1="seg_0047" body2="seg_0048"/>
    <exclude body1="seg_0051" body2="seg_0052"/>
    <exclude body1="seg_0055" body2="seg_0056"/>
    <exclude body1="seg_0059" body2="seg_0060"/>
    <exclude body1="seg_0063" body2="seg_0064"/>
    <exclude body1="seg_0067" body2="seg_0068"/>
    <exclude body1="seg_0071" body2="seg_0072"/>
    <exclude body1="seg_0075" body2="seg_0076"/>
    <exclude body1="seg_0079" body2="seg_0080"/>
    <exclude body1="seg_0083" body2="seg_0084"/>
    <exclude body1="seg_0087" body2="seg_0088"/>
    <exclude body1="seg_0091" body2="seg_0092"/>
    <exclude body1="seg_0095" body2="seg_0096"/>
    <exclude body1="seg_0099" body2="seg_0100"/>
    <exclude body1="seg_0103" body2="seg_0104"/>
    <exclude body1="seg_0107" body2="seg_0108"/>
    <exclude body1="seg_0111" body2="seg_0112"/>
    <exclude body1="seg_0115" body2="seg_0116"/>
    <exclude body1="seg_0119" body2="seg_0120"/>
    <exclude body1="seg_0123" body2="seg_0124"/>
    <exclude body1="seg_0127" body2="seg_0128"/>
    <exclude body1="seg_0131" body2="seg_0132"/>
    <exclude body1="seg_0135" body2="seg_0136"/>
    <exclude body1="seg_0139" body2="seg_0140"/>
    <exclude body1="seg_0143" body2="seg_0144"/>
    <exclude body1="seg_0147" body2="seg_0148"/>
    <exclude body1="seg_0151" body2="seg_0152"/>
    <exclude body1="seg_0155" body2="seg_0156"/>
    <exclude body1="seg_0159" body2="seg_0160"/>
    <exclude body1="seg_0163" body2="seg_0164"/>
    <exclude body1="seg_0167" body2="seg_0168"/>
    <exclude body1="seg_0171" body2="seg_0172"/>
    <exclude body1="seg_0175" body2="seg_0176"/>
    <exclude body1="seg_0179" body2="seg_0180"/>
    <exclude body1="seg_0183" body2="seg_0184"/>
    <exclude body1="seg_0187" body2="seg_0188"/>
    <exclude body1="seg_0191" body2="seg_0192"/>
    <exclude body1="seg_0195" body2="seg_0196"/>
    <exclude body1="seg_0199" body2="seg_0200"/>
    <exclude body1="seg_0203" body2="seg_0204"/>
    <exclude body1="seg_0207" body2="seg_0208"/>
    <exclude body1="seg_0211" body2="seg_0212"/>
    <exclude body1="seg_0215" body2="seg_0216"/>
    <exclude body1="seg_0219" body2="seg_0220"/>
    <exclude body1="seg_0223" body2="seg_0224"/>
    <exclude body1="seg_0227" body2="seg_0228"/>
    <exclude body1="seg_0231" body2="seg_0232"/>
    <exclude body1="seg_0235" body2="seg_0236"/>
  </contact>

  <equality>
    <weld name="cut_seg_0004" body1="seg_0004_dummy" body2="seg_0004" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0008" body1="seg_0008_dummy" body2="seg_0008" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0012" body1="seg_0012_dummy" body2="seg_0012" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0016" body1="seg_0016_dummy" body2="seg_0016" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0020" body1="seg_0020_dummy" body2="seg_0020" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0024" body1="seg_0024_dummy" body2="seg_0024" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0028" body1="seg_0028_dummy" body2="seg_0028" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0032" body1="seg_0032_dummy" body2="seg_0032" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0036" body1="seg_0036_dummy" body2="seg_0036" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0040" body1="seg_0040_dummy" body2="seg_0040" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0044" body1="seg_0044_dummy" body2="seg_0044" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0048" body1="seg_0048_dummy" body2="seg_0048" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0052" body1="seg_0052_dummy" body2="seg_0052" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0056" body1="seg_0056_dummy" body2="seg_0056" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0060" body1="seg_0060_dummy" body2="seg_0060" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0064" body1="seg_0064_dummy" body2="seg_0064" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0068" body1="seg_0068_dummy" body2="seg_0068" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0072" body1="seg_0072_dummy" body2="seg_0072" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0076" body1="seg_0076_dummy" body2="seg_0076" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0080" body1="seg_0080_dummy" body2="seg_0080" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0084" body1="seg_0084_dummy" body2="seg_0084" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0088" body1="seg_0088_dummy" body2="seg_0088" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0092" body1="seg_0092_dummy" body2="seg_0092" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0096" body1="seg_0096_dummy" body2="seg_0096" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0100" body1="seg_0100_dummy" body2="seg_0100" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0104" body1="seg_0104_dummy" body2="seg_0104" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0108" body1="seg_0108_dummy" body2="seg_0108" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0112" body1="seg_0112_dummy" body2="seg_0112" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0116" body1="seg_0116_dummy" body2="seg_0116" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0120" body1="seg_0120_dummy" body2="seg_0120" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0124" body1="seg_0124_dummy" body2="seg_0124" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0128" body1="seg_0128_dummy" body2="seg_0128" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0132" body1="seg_0132_dummy" body2="seg_0132" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0136" body1="seg_0136_dummy" body2="seg_0136" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0140" body1="seg_0140_dummy" body2="seg_0140" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0144" body1="seg_0144_dummy" body2="seg_0144" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0148" body1="seg_0148_dummy" body2="seg_0148" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0152" body1="seg_0152_dummy" body2="seg_0152" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0156" body1="seg_0156_dummy" body2="seg_0156" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0160" body1="seg_0160_dummy" body2="seg_0160" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0164" body1="seg_0164_dummy" body2="seg_0164" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0168" body1="seg_0168_dummy" body2="seg_0168" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0172" body1="seg_0172_dummy" body2="seg_0172" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0176" body1="seg_0176_dummy" body2="seg_0176" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0180" body1="seg_0180_dummy" body2="seg_0180" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0184" body1="seg_0184_dummy" body2="seg_0184" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0188" body1="seg_0188_dummy" body2="seg_0188" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0192" body1="seg_0192_dummy" body2="seg_0192" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0196" body1="seg_0196_dummy" body2="seg_0196" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0200" body1="seg_0200_dummy" body2="seg_0200" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0204" body1="seg_0204_dummy" body2="seg_0204" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0208" body1="seg_0208_dummy" body2="seg_0208" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0212" body1="seg_0212_dummy" body2="seg_0212" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0216" body1="seg_0216_dummy" body2="seg_0216" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0220" body1="seg_0220_dummy" body2="seg_0220" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0224" body1="seg_0224_dummy" body2="seg_0224" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0228" body1="seg_0228_dummy" body2="seg_0228" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0232" body1="seg_0232_dummy" body2="seg_0232" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0236" body1="seg_0236_dummy" body2="seg_0236" torquescale="100" solref="1e-06"/>
  </equality>
</mujoco>
