<mujoco model="slinky_mini">
  <compiler angle="radian"/>

  <option timestep="0.000199114" integrator="discrete"/>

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
    <body name="seg_0000" pos="0.036715 0 0.001465" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
      <joint name="seg_0000_twist" stiffness="0.161293" axis="1 0 0"/>
      <joint name="seg_0000_bend_out" stiffness="0.225811" axis="0 1 0"/>
      <joint name="seg_0000_bend_in" stiffness="0.225811"/>
      <geom name="seg_0000_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0001" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0001_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0001_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0001_bend_in" stiffness="0.225811"/>
        <geom name="seg_0001_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0002" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0002_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0002_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0002_bend_in" stiffness="0.225811"/>
          <geom name="seg_0002_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0003" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0003_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0003_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0003_bend_in" stiffness="0.225811"/>
            <geom name="seg_0003_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0004_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0004_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0004_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0004_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0004" pos="-0.0183575 0.0317961 0.00244167" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0004_free" type="free"/>
      <geom name="seg_0004_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0005" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0005_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0005_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0005_bend_in" stiffness="0.225811"/>
        <geom name="seg_0005_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0006" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0006_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0006_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0006_bend_in" stiffness="0.225811"/>
          <geom name="seg_0006_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0007" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0007_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0007_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0007_bend_in" stiffness="0.225811"/>
            <geom name="seg_0007_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0008_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0008_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0008_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0008_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0008" pos="-0.0183575 -0.0317961 0.00341833" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0008_free" type="free"/>
      <geom name="seg_0008_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0009" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0009_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0009_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0009_bend_in" stiffness="0.225811"/>
        <geom name="seg_0009_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_00" size="0.0021975" rgba="0.95 0.095 0.095 1"/>
        <body name="seg_0010" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0010_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0010_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0010_bend_in" stiffness="0.225811"/>
          <geom name="seg_0010_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0011" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0011_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0011_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0011_bend_in" stiffness="0.225811"/>
            <geom name="seg_0011_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0012_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0012_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0012_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0012_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0012" pos="0.036715 0 0.004395" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0012_free" type="free"/>
      <geom name="seg_0012_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0013" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0013_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0013_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0013_bend_in" stiffness="0.225811"/>
        <geom name="seg_0013_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0014" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0014_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0014_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0014_bend_in" stiffness="0.225811"/>
          <geom name="seg_0014_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0015" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0015_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0015_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0015_bend_in" stiffness="0.225811"/>
            <geom name="seg_0015_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0016_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0016_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0016_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0016_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0016" pos="-0.0183575 0.0317961 0.00537167" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0016_free" type="free"/>
      <geom name="seg_0016_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0017" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0017_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0017_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0017_bend_in" stiffness="0.225811"/>
        <geom name="seg_0017_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0018" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0018_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0018_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0018_bend_in" stiffness="0.225811"/>
          <geom name="seg_0018_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0019" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0019_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0019_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0019_bend_in" stiffness="0.225811"/>
            <geom name="seg_0019_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0020_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0020_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0020_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0020_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0020" pos="-0.0183575 -0.0317961 0.00634833" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0020_free" type="free"/>
      <geom name="seg_0020_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0021" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0021_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0021_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0021_bend_in" stiffness="0.225811"/>
        <geom name="seg_0021_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_01" size="0.0021975" rgba="0.95 0.608 0.095 1"/>
        <body name="seg_0022" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0022_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0022_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0022_bend_in" stiffness="0.225811"/>
          <geom name="seg_0022_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0023" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0023_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0023_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0023_bend_in" stiffness="0.225811"/>
            <geom name="seg_0023_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0024_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0024_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0024_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0024_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0024" pos="0.036715 0 0.007325" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0024_free" type="free"/>
      <geom name="seg_0024_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0025" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0025_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0025_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0025_bend_in" stiffness="0.225811"/>
        <geom name="seg_0025_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0026" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0026_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0026_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0026_bend_in" stiffness="0.225811"/>
          <geom name="seg_0026_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0027" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0027_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0027_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0027_bend_in" stiffness="0.225811"/>
            <geom name="seg_0027_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0028_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0028_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0028_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0028_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0028" pos="-0.0183575 0.0317961 0.00830167" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0028_free" type="free"/>
      <geom name="seg_0028_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0029" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0029_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0029_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0029_bend_in" stiffness="0.225811"/>
        <geom name="seg_0029_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0030" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0030_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0030_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0030_bend_in" stiffness="0.225811"/>
          <geom name="seg_0030_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0031" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0031_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0031_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0031_bend_in" stiffness="0.225811"/>
            <geom name="seg_0031_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0032_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0032_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0032_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0032_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0032" pos="-0.0183575 -0.0317961 0.00927833" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0032_free" type="free"/>
      <geom name="seg_0032_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0033" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0033_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0033_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0033_bend_in" stiffness="0.225811"/>
        <geom name="seg_0033_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_02" size="0.0021975" rgba="0.779 0.95 0.095 1"/>
        <body name="seg_0034" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0034_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0034_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0034_bend_in" stiffness="0.225811"/>
          <geom name="seg_0034_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0035" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0035_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0035_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0035_bend_in" stiffness="0.225811"/>
            <geom name="seg_0035_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0036_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0036_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0036_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0036_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0036" pos="0.036715 0 0.010255" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0036_free" type="free"/>
      <geom name="seg_0036_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0037" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0037_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0037_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0037_bend_in" stiffness="0.225811"/>
        <geom name="seg_0037_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0038" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0038_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0038_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0038_bend_in" stiffness="0.225811"/>
          <geom name="seg_0038_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0039" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0039_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0039_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0039_bend_in" stiffness="0.225811"/>
            <geom name="seg_0039_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0040_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0040_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0040_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0040_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0040" pos="-0.0183575 0.0317961 0.0112317" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0040_free" type="free"/>
      <geom name="seg_0040_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0041" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0041_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0041_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0041_bend_in" stiffness="0.225811"/>
        <geom name="seg_0041_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0042" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0042_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0042_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0042_bend_in" stiffness="0.225811"/>
          <geom name="seg_0042_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0043" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0043_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0043_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0043_bend_in" stiffness="0.225811"/>
            <geom name="seg_0043_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0044_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0044_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0044_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0044_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0044" pos="-0.0183575 -0.0317961 0.0122083" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0044_free" type="free"/>
      <geom name="seg_0044_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0045" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0045_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0045_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0045_bend_in" stiffness="0.225811"/>
        <geom name="seg_0045_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_03" size="0.0021975" rgba="0.266 0.95 0.095 1"/>
        <body name="seg_0046" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0046_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0046_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0046_bend_in" stiffness="0.225811"/>
          <geom name="seg_0046_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0047" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0047_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0047_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0047_bend_in" stiffness="0.225811"/>
            <geom name="seg_0047_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0048_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0048_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0048_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0048_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0048" pos="0.036715 0 0.013185" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0048_free" type="free"/>
      <geom name="seg_0048_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0049" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0049_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0049_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0049_bend_in" stiffness="0.225811"/>
        <geom name="seg_0049_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0050" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0050_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0050_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0050_bend_in" stiffness="0.225811"/>
          <geom name="seg_0050_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0051" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0051_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0051_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0051_bend_in" stiffness="0.225811"/>
            <geom name="seg_0051_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0052_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0052_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0052_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0052_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0052" pos="-0.0183575 0.0317961 0.0141617" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0052_free" type="free"/>
      <geom name="seg_0052_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0053" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0053_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0053_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0053_bend_in" stiffness="0.225811"/>
        <geom name="seg_0053_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0054" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0054_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0054_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0054_bend_in" stiffness="0.225811"/>
          <geom name="seg_0054_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0055" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0055_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0055_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0055_bend_in" stiffness="0.225811"/>
            <geom name="seg_0055_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0056_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0056_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0056_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0056_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0056" pos="-0.0183575 -0.0317961 0.0151383" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0056_free" type="free"/>
      <geom name="seg_0056_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0057" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0057_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0057_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0057_bend_in" stiffness="0.225811"/>
        <geom name="seg_0057_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_04" size="0.0021975" rgba="0.095 0.95 0.437 1"/>
        <body name="seg_0058" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0058_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0058_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0058_bend_in" stiffness="0.225811"/>
          <geom name="seg_0058_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0059" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0059_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0059_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0059_bend_in" stiffness="0.225811"/>
            <geom name="seg_0059_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0060_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0060_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0060_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0060_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0060" pos="0.036715 0 0.016115" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0060_free" type="free"/>
      <geom name="seg_0060_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0061" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0061_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0061_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0061_bend_in" stiffness="0.225811"/>
        <geom name="seg_0061_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0062" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0062_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0062_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0062_bend_in" stiffness="0.225811"/>
          <geom name="seg_0062_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0063" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0063_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0063_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0063_bend_in" stiffness="0.225811"/>
            <geom name="seg_0063_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0064_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0064_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0064_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0064_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0064" pos="-0.0183575 0.0317961 0.0170917" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0064_free" type="free"/>
      <geom name="seg_0064_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0065" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0065_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0065_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0065_bend_in" stiffness="0.225811"/>
        <geom name="seg_0065_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0066" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0066_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0066_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0066_bend_in" stiffness="0.225811"/>
          <geom name="seg_0066_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0067" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0067_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0067_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0067_bend_in" stiffness="0.225811"/>
            <geom name="seg_0067_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0068_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0068_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0068_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0068_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0068" pos="-0.0183575 -0.0317961 0.0180683" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0068_free" type="free"/>
      <geom name="seg_0068_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0069" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0069_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0069_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0069_bend_in" stiffness="0.225811"/>
        <geom name="seg_0069_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_05" size="0.0021975" rgba="0.095 0.95 0.95 1"/>
        <body name="seg_0070" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0070_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0070_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0070_bend_in" stiffness="0.225811"/>
          <geom name="seg_0070_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0071" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0071_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0071_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0071_bend_in" stiffness="0.225811"/>
            <geom name="seg_0071_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0072_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0072_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0072_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0072_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0072" pos="0.036715 0 0.019045" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0072_free" type="free"/>
      <geom name="seg_0072_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0073" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0073_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0073_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0073_bend_in" stiffness="0.225811"/>
        <geom name="seg_0073_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0074" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0074_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0074_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0074_bend_in" stiffness="0.225811"/>
          <geom name="seg_0074_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0075" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0075_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0075_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0075_bend_in" stiffness="0.225811"/>
            <geom name="seg_0075_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0076_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0076_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0076_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0076_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0076" pos="-0.0183575 0.0317961 0.0200217" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0076_free" type="free"/>
      <geom name="seg_0076_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0077" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0077_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0077_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0077_bend_in" stiffness="0.225811"/>
        <geom name="seg_0077_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0078" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0078_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0078_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0078_bend_in" stiffness="0.225811"/>
          <geom name="seg_0078_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0079" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0079_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0079_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0079_bend_in" stiffness="0.225811"/>
            <geom name="seg_0079_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0080_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0080_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0080_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0080_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0080" pos="-0.0183575 -0.0317961 0.0209983" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0080_free" type="free"/>
      <geom name="seg_0080_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0081" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0081_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0081_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0081_bend_in" stiffness="0.225811"/>
        <geom name="seg_0081_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_06" size="0.0021975" rgba="0.095 0.437 0.95 1"/>
        <body name="seg_0082" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0082_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0082_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0082_bend_in" stiffness="0.225811"/>
          <geom name="seg_0082_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0083" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0083_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0083_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0083_bend_in" stiffness="0.225811"/>
            <geom name="seg_0083_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0084_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0084_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0084_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0084_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0084" pos="0.036715 0 0.021975" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0084_free" type="free"/>
      <geom name="seg_0084_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0085" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0085_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0085_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0085_bend_in" stiffness="0.225811"/>
        <geom name="seg_0085_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0086" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0086_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0086_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0086_bend_in" stiffness="0.225811"/>
          <geom name="seg_0086_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0087" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0087_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0087_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0087_bend_in" stiffness="0.225811"/>
            <geom name="seg_0087_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0088_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0088_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0088_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0088_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0088" pos="-0.0183575 0.0317961 0.0229517" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0088_free" type="free"/>
      <geom name="seg_0088_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0089" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0089_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0089_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0089_bend_in" stiffness="0.225811"/>
        <geom name="seg_0089_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0090" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0090_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0090_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0090_bend_in" stiffness="0.225811"/>
          <geom name="seg_0090_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0091" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0091_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0091_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0091_bend_in" stiffness="0.225811"/>
            <geom name="seg_0091_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0092_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0092_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0092_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0092_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0092" pos="-0.0183575 -0.0317961 0.0239283" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0092_free" type="free"/>
      <geom name="seg_0092_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0093" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0093_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0093_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0093_bend_in" stiffness="0.225811"/>
        <geom name="seg_0093_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_07" size="0.0021975" rgba="0.266 0.095 0.95 1"/>
        <body name="seg_0094" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0094_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0094_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0094_bend_in" stiffness="0.225811"/>
          <geom name="seg_0094_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0095" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0095_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0095_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0095_bend_in" stiffness="0.225811"/>
            <geom name="seg_0095_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0096_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0096_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0096_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0096_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0096" pos="0.036715 0 0.024905" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0096_free" type="free"/>
      <geom name="seg_0096_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0097" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0097_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0097_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0097_bend_in" stiffness="0.225811"/>
        <geom name="seg_0097_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0098" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0098_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0098_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0098_bend_in" stiffness="0.225811"/>
          <geom name="seg_0098_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0099" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0099_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0099_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0099_bend_in" stiffness="0.225811"/>
            <geom name="seg_0099_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0100_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0100_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0100_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0100_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0100" pos="-0.0183575 0.0317961 0.0258817" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0100_free" type="free"/>
      <geom name="seg_0100_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0101" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0101_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0101_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0101_bend_in" stiffness="0.225811"/>
        <geom name="seg_0101_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0102" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0102_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0102_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0102_bend_in" stiffness="0.225811"/>
          <geom name="seg_0102_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0103" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0103_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0103_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0103_bend_in" stiffness="0.225811"/>
            <geom name="seg_0103_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0104_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0104_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0104_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0104_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0104" pos="-0.0183575 -0.0317961 0.0268583" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0104_free" type="free"/>
      <geom name="seg_0104_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0105" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0105_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0105_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0105_bend_in" stiffness="0.225811"/>
        <geom name="seg_0105_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_08" size="0.0021975" rgba="0.779 0.095 0.95 1"/>
        <body name="seg_0106" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0106_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0106_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0106_bend_in" stiffness="0.225811"/>
          <geom name="seg_0106_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0107" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0107_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0107_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0107_bend_in" stiffness="0.225811"/>
            <geom name="seg_0107_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0108_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0108_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0108_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0108_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0108" pos="0.036715 0 0.027835" quat="0.608749 0.00509596 -0.00391027 0.793337">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0108_free" type="free"/>
      <geom name="seg_0108_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0109" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0109_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0109_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0109_bend_in" stiffness="0.225811"/>
        <geom name="seg_0109_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0110" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0110_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0110_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0110_bend_in" stiffness="0.225811"/>
          <geom name="seg_0110_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0111" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0111_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0111_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0111_bend_in" stiffness="0.225811"/>
            <geom name="seg_0111_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0112_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0112_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0112_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0112_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0112" pos="-0.0183575 0.0317961 0.0288117" quat="-0.382676 0.00593438 0.0024581 0.92386">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0112_free" type="free"/>
      <geom name="seg_0112_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0113" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0113_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0113_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0113_bend_in" stiffness="0.225811"/>
        <geom name="seg_0113_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0114" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0114_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0114_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0114_bend_in" stiffness="0.225811"/>
          <geom name="seg_0114_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0115" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0115_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0115_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0115_bend_in" stiffness="0.225811"/>
            <geom name="seg_0115_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0116_dummy" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
              <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
              <joint name="seg_0116_twist" stiffness="0.161293" axis="1 0 0"/>
              <joint name="seg_0116_bend_out" stiffness="0.225811" axis="0 1 0"/>
              <joint name="seg_0116_bend_in" stiffness="0.225811"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0116" pos="-0.0183575 -0.0317961 0.0297883" quat="0.991424 -0.000838412 -0.00636837 -0.130523">
      <inertial pos="0.00950333 -0.000833067 0" mass="5.83331e-05" diaginertia="7.07264e-11 1.80329e-09 1.81142e-09"/>
      <joint name="seg_0116_free" type="free"/>
      <geom name="seg_0116_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0117" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
        <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
        <joint name="seg_0117_twist" stiffness="0.161293" axis="1 0 0"/>
        <joint name="seg_0117_bend_out" stiffness="0.225811" axis="0 1 0"/>
        <joint name="seg_0117_bend_in" stiffness="0.225811"/>
        <geom name="seg_0117_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_09" size="0.0021975" rgba="0.95 0.095 0.608 1"/>
        <body name="seg_0118" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
          <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
          <joint name="seg_0118_twist" stiffness="0.161293" axis="1 0 0"/>
          <joint name="seg_0118_bend_out" stiffness="0.225811" axis="0 1 0"/>
          <joint name="seg_0118_bend_in" stiffness="0.225811"/>
          <geom name="seg_0118_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0119" pos="0.0190067 0 0" quat="0.965926 0.00332489 0 0.258798">
            <inertial pos="0.00950333 -0.000833067 0" mass="0.000116666" diaginertia="1.41453e-10 3.60659e-09 3.62285e-09"/>
            <joint name="seg_0119_twist" stiffness="0.161293" axis="1 0 0"/>
            <joint name="seg_0119_bend_out" stiffness="0.225811" axis="0 1 0"/>
            <joint name="seg_0119_bend_in" stiffness="0.225811"/>
            <geom name="seg_0119_geom" size="0.001465 0.00950333" pos="0.00950333 0 0" quat="0.707107 0 0.707107 0" type="capsule" friction="0.3 0 0" solref="0.000199114" rgba="0.72 0.74 0.78 1"/>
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
  </contact>

  <equality>
    <weld name="cut_seg_0004" body1="seg_0004_dummy" body2="seg_0004" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0008" body1="seg_0008_dummy" body2="seg_0008" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0012" body1="seg_0012_dummy" body2="seg_0012" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0016" body1="seg_0016_dummy" body2="seg_0016" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0020" body1="seg_0020_dummy" body2="seg_0020" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0024" body1="seg_0024_dummy" body2="seg_0024" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0028" body1="seg_0028_dummy" body2="seg_0028" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0032" body1="seg_0032_dummy" body2="seg_0032" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0036" body1="seg_0036_dummy" body2="seg_0036" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0040" body1="seg_0040_dummy" body2="seg_0040" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0044" body1="seg_0044_dummy" body2="seg_0044" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0048" body1="seg_0048_dummy" body2="seg_0048" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0052" body1="seg_0052_dummy" body2="seg_0052" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0056" body1="seg_0056_dummy" body2="seg_0056" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0060" body1="seg_0060_dummy" body2="seg_0060" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0064" body1="seg_0064_dummy" body2="seg_0064" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0068" body1="seg_0068_dummy" body2="seg_0068" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0072" body1="seg_0072_dummy" body2="seg_0072" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0076" body1="seg_0076_dummy" body2="seg_0076" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0080" body1="seg_0080_dummy" body2="seg_0080" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0084" body1="seg_0084_dummy" body2="seg_0084" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0088" body1="seg_0088_dummy" body2="seg_0088" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0092" body1="seg_0092_dummy" body2="seg_0092" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0096" body1="seg_0096_dummy" body2="seg_0096" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0100" body1="seg_0100_dummy" body2="seg_0100" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0104" body1="seg_0104_dummy" body2="seg_0104" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0108" body1="seg_0108_dummy" body2="seg_0108" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0112" body1="seg_0112_dummy" body2="seg_0112" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0116" body1="seg_0116_dummy" body2="seg_0116" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
  </equality>
</mujoco>
