<mujoco model="slinky_plastic">
  <compiler angle="radian"/>

  <option timestep="9.51399e-05" integrator="discrete"/>

  <statistic extent="0.07" center="0 0 0.0273"/>

  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>

  <worldbody>
    <camera name="side" quat="0.707107 0.707107 0 0" pos="0 -0.155711 0.0273"/>
    <camera name="top" quat="1 2.73208e-06 0 0" pos="0 -1e-06 0.210311"/>
    <camera name="iso" quat="0.811731 0.441188 0.182746 0.33623" pos="0.0934264 -0.0934264 0.112941"/>
    <body name="seg_0000" pos="0.035 0 0.0007" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
      <joint name="seg_0000_twist" stiffness="0.133594" axis="1 0 0"/>
      <joint name="seg_0000_bend_out" stiffness="0.112297" axis="0 1 0"/>
      <joint name="seg_0000_bend_in" stiffness="1.43237"/>
      <geom name="seg_0000_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0001" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0001_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0001_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0001_bend_in" stiffness="1.43237"/>
        <geom name="seg_0001_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0002" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0002_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0002_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0002_bend_in" stiffness="1.43237"/>
          <geom name="seg_0002_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0003" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0003_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0003_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0003_bend_in" stiffness="1.43237"/>
            <geom name="seg_0003_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0004_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0004_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0004_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0004_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0004" pos="-0.0175 0.0303109 0.00116667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0004_free" type="free"/>
      <geom name="seg_0004_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0005" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0005_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0005_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0005_bend_in" stiffness="1.43237"/>
        <geom name="seg_0005_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0006" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0006_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0006_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0006_bend_in" stiffness="1.43237"/>
          <geom name="seg_0006_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0007" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0007_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0007_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0007_bend_in" stiffness="1.43237"/>
            <geom name="seg_0007_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0008_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0008_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0008_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0008_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0008" pos="-0.0175 -0.0303109 0.00163333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0008_free" type="free"/>
      <geom name="seg_0008_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0009" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0009_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0009_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0009_bend_in" stiffness="1.43237"/>
        <geom name="seg_0009_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_00" size="0.00375" rgba="0.95 0.095 0.095 1"/>
        <body name="seg_0010" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0010_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0010_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0010_bend_in" stiffness="1.43237"/>
          <geom name="seg_0010_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0011" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0011_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0011_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0011_bend_in" stiffness="1.43237"/>
            <geom name="seg_0011_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0012_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0012_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0012_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0012_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0012" pos="0.035 0 0.0021" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0012_free" type="free"/>
      <geom name="seg_0012_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0013" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0013_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0013_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0013_bend_in" stiffness="1.43237"/>
        <geom name="seg_0013_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0014" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0014_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0014_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0014_bend_in" stiffness="1.43237"/>
          <geom name="seg_0014_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0015" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0015_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0015_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0015_bend_in" stiffness="1.43237"/>
            <geom name="seg_0015_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0016_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0016_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0016_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0016_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0016" pos="-0.0175 0.0303109 0.00256667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0016_free" type="free"/>
      <geom name="seg_0016_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0017" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0017_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0017_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0017_bend_in" stiffness="1.43237"/>
        <geom name="seg_0017_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0018" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0018_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0018_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0018_bend_in" stiffness="1.43237"/>
          <geom name="seg_0018_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0019" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0019_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0019_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0019_bend_in" stiffness="1.43237"/>
            <geom name="seg_0019_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0020_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0020_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0020_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0020_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0020" pos="-0.0175 -0.0303109 0.00303333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0020_free" type="free"/>
      <geom name="seg_0020_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0021" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0021_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0021_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0021_bend_in" stiffness="1.43237"/>
        <geom name="seg_0021_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_01" size="0.00375" rgba="0.95 0.226538 0.095 1"/>
        <body name="seg_0022" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0022_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0022_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0022_bend_in" stiffness="1.43237"/>
          <geom name="seg_0022_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0023" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0023_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0023_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0023_bend_in" stiffness="1.43237"/>
            <geom name="seg_0023_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0024_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0024_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0024_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0024_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0024" pos="0.035 0 0.0035" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0024_free" type="free"/>
      <geom name="seg_0024_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0025" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0025_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0025_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0025_bend_in" stiffness="1.43237"/>
        <geom name="seg_0025_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0026" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0026_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0026_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0026_bend_in" stiffness="1.43237"/>
          <geom name="seg_0026_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0027" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0027_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0027_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0027_bend_in" stiffness="1.43237"/>
            <geom name="seg_0027_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0028_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0028_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0028_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0028_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0028" pos="-0.0175 0.0303109 0.00396667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0028_free" type="free"/>
      <geom name="seg_0028_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0029" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0029_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0029_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0029_bend_in" stiffness="1.43237"/>
        <geom name="seg_0029_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0030" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0030_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0030_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0030_bend_in" stiffness="1.43237"/>
          <geom name="seg_0030_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0031" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0031_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0031_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0031_bend_in" stiffness="1.43237"/>
            <geom name="seg_0031_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0032_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0032_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0032_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0032_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0032" pos="-0.0175 -0.0303109 0.00443333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0032_free" type="free"/>
      <geom name="seg_0032_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0033" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0033_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0033_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0033_bend_in" stiffness="1.43237"/>
        <geom name="seg_0033_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_02" size="0.00375" rgba="0.95 0.358077 0.095 1"/>
        <body name="seg_0034" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0034_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0034_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0034_bend_in" stiffness="1.43237"/>
          <geom name="seg_0034_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0035" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0035_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0035_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0035_bend_in" stiffness="1.43237"/>
            <geom name="seg_0035_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0036_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0036_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0036_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0036_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0036" pos="0.035 0 0.0049" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0036_free" type="free"/>
      <geom name="seg_0036_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0037" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0037_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0037_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0037_bend_in" stiffness="1.43237"/>
        <geom name="seg_0037_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0038" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0038_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0038_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0038_bend_in" stiffness="1.43237"/>
          <geom name="seg_0038_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0039" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0039_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0039_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0039_bend_in" stiffness="1.43237"/>
            <geom name="seg_0039_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0040_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0040_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0040_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0040_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0040" pos="-0.0175 0.0303109 0.00536667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0040_free" type="free"/>
      <geom name="seg_0040_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0041" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0041_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0041_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0041_bend_in" stiffness="1.43237"/>
        <geom name="seg_0041_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0042" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0042_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0042_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0042_bend_in" stiffness="1.43237"/>
          <geom name="seg_0042_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0043" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0043_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0043_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0043_bend_in" stiffness="1.43237"/>
            <geom name="seg_0043_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0044_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0044_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0044_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0044_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0044" pos="-0.0175 -0.0303109 0.00583333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0044_free" type="free"/>
      <geom name="seg_0044_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0045" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0045_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0045_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0045_bend_in" stiffness="1.43237"/>
        <geom name="seg_0045_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_03" size="0.00375" rgba="0.95 0.489615 0.095 1"/>
        <body name="seg_0046" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0046_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0046_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0046_bend_in" stiffness="1.43237"/>
          <geom name="seg_0046_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0047" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0047_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0047_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0047_bend_in" stiffness="1.43237"/>
            <geom name="seg_0047_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0048_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0048_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0048_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0048_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0048" pos="0.035 0 0.0063" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0048_free" type="free"/>
      <geom name="seg_0048_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0049" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0049_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0049_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0049_bend_in" stiffness="1.43237"/>
        <geom name="seg_0049_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0050" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0050_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0050_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0050_bend_in" stiffness="1.43237"/>
          <geom name="seg_0050_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0051" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0051_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0051_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0051_bend_in" stiffness="1.43237"/>
            <geom name="seg_0051_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0052_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0052_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0052_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0052_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0052" pos="-0.0175 0.0303109 0.00676667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0052_free" type="free"/>
      <geom name="seg_0052_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0053" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0053_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0053_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0053_bend_in" stiffness="1.43237"/>
        <geom name="seg_0053_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0054" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0054_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0054_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0054_bend_in" stiffness="1.43237"/>
          <geom name="seg_0054_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0055" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0055_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0055_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0055_bend_in" stiffness="1.43237"/>
            <geom name="seg_0055_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0056_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0056_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0056_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0056_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0056" pos="-0.0175 -0.0303109 0.00723333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0056_free" type="free"/>
      <geom name="seg_0056_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0057" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0057_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0057_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0057_bend_in" stiffness="1.43237"/>
        <geom name="seg_0057_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_04" size="0.00375" rgba="0.95 0.621154 0.095 1"/>
        <body name="seg_0058" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0058_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0058_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0058_bend_in" stiffness="1.43237"/>
          <geom name="seg_0058_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0059" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0059_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0059_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0059_bend_in" stiffness="1.43237"/>
            <geom name="seg_0059_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0060_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0060_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0060_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0060_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0060" pos="0.035 0 0.0077" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0060_free" type="free"/>
      <geom name="seg_0060_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0061" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0061_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0061_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0061_bend_in" stiffness="1.43237"/>
        <geom name="seg_0061_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0062" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0062_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0062_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0062_bend_in" stiffness="1.43237"/>
          <geom name="seg_0062_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0063" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0063_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0063_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0063_bend_in" stiffness="1.43237"/>
            <geom name="seg_0063_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0064_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0064_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0064_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0064_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0064" pos="-0.0175 0.0303109 0.00816667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0064_free" type="free"/>
      <geom name="seg_0064_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0065" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0065_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0065_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0065_bend_in" stiffness="1.43237"/>
        <geom name="seg_0065_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0066" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0066_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0066_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0066_bend_in" stiffness="1.43237"/>
          <geom name="seg_0066_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0067" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0067_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0067_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0067_bend_in" stiffness="1.43237"/>
            <geom name="seg_0067_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0068_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0068_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0068_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0068_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0068" pos="-0.0175 -0.0303109 0.00863333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0068_free" type="free"/>
      <geom name="seg_0068_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0069" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0069_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0069_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0069_bend_in" stiffness="1.43237"/>
        <geom name="seg_0069_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_05" size="0.00375" rgba="0.95 0.752692 0.095 1"/>
        <body name="seg_0070" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0070_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0070_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0070_bend_in" stiffness="1.43237"/>
          <geom name="seg_0070_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0071" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0071_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0071_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0071_bend_in" stiffness="1.43237"/>
            <geom name="seg_0071_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0072_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0072_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0072_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0072_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0072" pos="0.035 0 0.0091" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0072_free" type="free"/>
      <geom name="seg_0072_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0073" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0073_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0073_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0073_bend_in" stiffness="1.43237"/>
        <geom name="seg_0073_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0074" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0074_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0074_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0074_bend_in" stiffness="1.43237"/>
          <geom name="seg_0074_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0075" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0075_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0075_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0075_bend_in" stiffness="1.43237"/>
            <geom name="seg_0075_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0076_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0076_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0076_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0076_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0076" pos="-0.0175 0.0303109 0.00956667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0076_free" type="free"/>
      <geom name="seg_0076_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0077" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0077_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0077_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0077_bend_in" stiffness="1.43237"/>
        <geom name="seg_0077_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0078" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0078_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0078_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0078_bend_in" stiffness="1.43237"/>
          <geom name="seg_0078_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0079" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0079_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0079_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0079_bend_in" stiffness="1.43237"/>
            <geom name="seg_0079_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0080_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0080_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0080_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0080_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0080" pos="-0.0175 -0.0303109 0.0100333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0080_free" type="free"/>
      <geom name="seg_0080_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0081" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0081_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0081_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0081_bend_in" stiffness="1.43237"/>
        <geom name="seg_0081_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_06" size="0.00375" rgba="0.95 0.884231 0.095 1"/>
        <body name="seg_0082" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0082_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0082_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0082_bend_in" stiffness="1.43237"/>
          <geom name="seg_0082_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0083" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0083_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0083_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0083_bend_in" stiffness="1.43237"/>
            <geom name="seg_0083_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0084_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0084_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0084_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0084_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0084" pos="0.035 0 0.0105" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0084_free" type="free"/>
      <geom name="seg_0084_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0085" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0085_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0085_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0085_bend_in" stiffness="1.43237"/>
        <geom name="seg_0085_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0086" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0086_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0086_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0086_bend_in" stiffness="1.43237"/>
          <geom name="seg_0086_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0087" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0087_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0087_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0087_bend_in" stiffness="1.43237"/>
            <geom name="seg_0087_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0088_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0088_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0088_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0088_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0088" pos="-0.0175 0.0303109 0.0109667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0088_free" type="free"/>
      <geom name="seg_0088_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0089" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0089_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0089_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0089_bend_in" stiffness="1.43237"/>
        <geom name="seg_0089_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0090" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0090_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0090_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0090_bend_in" stiffness="1.43237"/>
          <geom name="seg_0090_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0091" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0091_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0091_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0091_bend_in" stiffness="1.43237"/>
            <geom name="seg_0091_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0092_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0092_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0092_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0092_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0092" pos="-0.0175 -0.0303109 0.0114333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0092_free" type="free"/>
      <geom name="seg_0092_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0093" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0093_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0093_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0093_bend_in" stiffness="1.43237"/>
        <geom name="seg_0093_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_07" size="0.00375" rgba="0.884231 0.95 0.095 1"/>
        <body name="seg_0094" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0094_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0094_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0094_bend_in" stiffness="1.43237"/>
          <geom name="seg_0094_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0095" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0095_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0095_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0095_bend_in" stiffness="1.43237"/>
            <geom name="seg_0095_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0096_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0096_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0096_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0096_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0096" pos="0.035 0 0.0119" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0096_free" type="free"/>
      <geom name="seg_0096_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0097" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0097_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0097_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0097_bend_in" stiffness="1.43237"/>
        <geom name="seg_0097_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0098" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0098_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0098_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0098_bend_in" stiffness="1.43237"/>
          <geom name="seg_0098_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0099" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0099_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0099_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0099_bend_in" stiffness="1.43237"/>
            <geom name="seg_0099_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0100_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0100_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0100_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0100_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0100" pos="-0.0175 0.0303109 0.0123667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0100_free" type="free"/>
      <geom name="seg_0100_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0101" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0101_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0101_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0101_bend_in" stiffness="1.43237"/>
        <geom name="seg_0101_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0102" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0102_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0102_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0102_bend_in" stiffness="1.43237"/>
          <geom name="seg_0102_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0103" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0103_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0103_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0103_bend_in" stiffness="1.43237"/>
            <geom name="seg_0103_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0104_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0104_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0104_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0104_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0104" pos="-0.0175 -0.0303109 0.0128333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0104_free" type="free"/>
      <geom name="seg_0104_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0105" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0105_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0105_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0105_bend_in" stiffness="1.43237"/>
        <geom name="seg_0105_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_08" size="0.00375" rgba="0.752692 0.95 0.095 1"/>
        <body name="seg_0106" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0106_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0106_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0106_bend_in" stiffness="1.43237"/>
          <geom name="seg_0106_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0107" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0107_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0107_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0107_bend_in" stiffness="1.43237"/>
            <geom name="seg_0107_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0108_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0108_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0108_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0108_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0108" pos="0.035 0 0.0133" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0108_free" type="free"/>
      <geom name="seg_0108_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0109" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0109_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0109_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0109_bend_in" stiffness="1.43237"/>
        <geom name="seg_0109_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0110" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0110_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0110_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0110_bend_in" stiffness="1.43237"/>
          <geom name="seg_0110_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0111" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0111_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0111_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0111_bend_in" stiffness="1.43237"/>
            <geom name="seg_0111_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0112_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0112_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0112_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0112_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0112" pos="-0.0175 0.0303109 0.0137667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0112_free" type="free"/>
      <geom name="seg_0112_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0113" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0113_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0113_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0113_bend_in" stiffness="1.43237"/>
        <geom name="seg_0113_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0114" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0114_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0114_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0114_bend_in" stiffness="1.43237"/>
          <geom name="seg_0114_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0115" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0115_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0115_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0115_bend_in" stiffness="1.43237"/>
            <geom name="seg_0115_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0116_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0116_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0116_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0116_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0116" pos="-0.0175 -0.0303109 0.0142333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0116_free" type="free"/>
      <geom name="seg_0116_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0117" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0117_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0117_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0117_bend_in" stiffness="1.43237"/>
        <geom name="seg_0117_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_09" size="0.00375" rgba="0.621154 0.95 0.095 1"/>
        <body name="seg_0118" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0118_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0118_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0118_bend_in" stiffness="1.43237"/>
          <geom name="seg_0118_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0119" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0119_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0119_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0119_bend_in" stiffness="1.43237"/>
            <geom name="seg_0119_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0120_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0120_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0120_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0120_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0120" pos="0.035 0 0.0147" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0120_free" type="free"/>
      <geom name="seg_0120_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0121" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0121_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0121_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0121_bend_in" stiffness="1.43237"/>
        <geom name="seg_0121_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0122" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0122_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0122_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0122_bend_in" stiffness="1.43237"/>
          <geom name="seg_0122_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0123" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0123_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0123_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0123_bend_in" stiffness="1.43237"/>
            <geom name="seg_0123_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0124_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0124_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0124_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0124_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0124" pos="-0.0175 0.0303109 0.0151667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0124_free" type="free"/>
      <geom name="seg_0124_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0125" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0125_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0125_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0125_bend_in" stiffness="1.43237"/>
        <geom name="seg_0125_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0126" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0126_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0126_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0126_bend_in" stiffness="1.43237"/>
          <geom name="seg_0126_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0127" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0127_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0127_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0127_bend_in" stiffness="1.43237"/>
            <geom name="seg_0127_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0128_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0128_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0128_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0128_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0128" pos="-0.0175 -0.0303109 0.0156333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0128_free" type="free"/>
      <geom name="seg_0128_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0129" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0129_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0129_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0129_bend_in" stiffness="1.43237"/>
        <geom name="seg_0129_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_10" size="0.00375" rgba="0.489615 0.95 0.095 1"/>
        <body name="seg_0130" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0130_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0130_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0130_bend_in" stiffness="1.43237"/>
          <geom name="seg_0130_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0131" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0131_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0131_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0131_bend_in" stiffness="1.43237"/>
            <geom name="seg_0131_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0132_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0132_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0132_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0132_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0132" pos="0.035 0 0.0161" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0132_free" type="free"/>
      <geom name="seg_0132_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0133" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0133_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0133_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0133_bend_in" stiffness="1.43237"/>
        <geom name="seg_0133_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0134" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0134_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0134_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0134_bend_in" stiffness="1.43237"/>
          <geom name="seg_0134_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0135" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0135_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0135_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0135_bend_in" stiffness="1.43237"/>
            <geom name="seg_0135_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0136_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0136_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0136_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0136_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0136" pos="-0.0175 0.0303109 0.0165667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0136_free" type="free"/>
      <geom name="seg_0136_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0137" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0137_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0137_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0137_bend_in" stiffness="1.43237"/>
        <geom name="seg_0137_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0138" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0138_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0138_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0138_bend_in" stiffness="1.43237"/>
          <geom name="seg_0138_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0139" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0139_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0139_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0139_bend_in" stiffness="1.43237"/>
            <geom name="seg_0139_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0140_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0140_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0140_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0140_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0140" pos="-0.0175 -0.0303109 0.0170333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0140_free" type="free"/>
      <geom name="seg_0140_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0141" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0141_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0141_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0141_bend_in" stiffness="1.43237"/>
        <geom name="seg_0141_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_11" size="0.00375" rgba="0.358077 0.95 0.095 1"/>
        <body name="seg_0142" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0142_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0142_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0142_bend_in" stiffness="1.43237"/>
          <geom name="seg_0142_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0143" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0143_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0143_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0143_bend_in" stiffness="1.43237"/>
            <geom name="seg_0143_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0144_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0144_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0144_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0144_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0144" pos="0.035 0 0.0175" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0144_free" type="free"/>
      <geom name="seg_0144_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0145" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0145_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0145_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0145_bend_in" stiffness="1.43237"/>
        <geom name="seg_0145_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0146" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0146_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0146_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0146_bend_in" stiffness="1.43237"/>
          <geom name="seg_0146_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0147" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0147_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0147_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0147_bend_in" stiffness="1.43237"/>
            <geom name="seg_0147_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0148_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0148_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0148_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0148_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0148" pos="-0.0175 0.0303109 0.0179667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0148_free" type="free"/>
      <geom name="seg_0148_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0149" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0149_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0149_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0149_bend_in" stiffness="1.43237"/>
        <geom name="seg_0149_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0150" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0150_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0150_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0150_bend_in" stiffness="1.43237"/>
          <geom name="seg_0150_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0151" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0151_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0151_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0151_bend_in" stiffness="1.43237"/>
            <geom name="seg_0151_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0152_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0152_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0152_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0152_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0152" pos="-0.0175 -0.0303109 0.0184333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0152_free" type="free"/>
      <geom name="seg_0152_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0153" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0153_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0153_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0153_bend_in" stiffness="1.43237"/>
        <geom name="seg_0153_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_12" size="0.00375" rgba="0.226538 0.95 0.095 1"/>
        <body name="seg_0154" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0154_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0154_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0154_bend_in" stiffness="1.43237"/>
          <geom name="seg_0154_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0155" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0155_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0155_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0155_bend_in" stiffness="1.43237"/>
            <geom name="seg_0155_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0156_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0156_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0156_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0156_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0156" pos="0.035 0 0.0189" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0156_free" type="free"/>
      <geom name="seg_0156_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0157" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0157_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0157_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0157_bend_in" stiffness="1.43237"/>
        <geom name="seg_0157_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0158" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0158_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0158_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0158_bend_in" stiffness="1.43237"/>
          <geom name="seg_0158_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0159" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0159_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0159_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0159_bend_in" stiffness="1.43237"/>
            <geom name="seg_0159_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0160_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0160_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0160_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0160_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0160" pos="-0.0175 0.0303109 0.0193667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0160_free" type="free"/>
      <geom name="seg_0160_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0161" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0161_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0161_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0161_bend_in" stiffness="1.43237"/>
        <geom name="seg_0161_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0162" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0162_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0162_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0162_bend_in" stiffness="1.43237"/>
          <geom name="seg_0162_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0163" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0163_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0163_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0163_bend_in" stiffness="1.43237"/>
            <geom name="seg_0163_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0164_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0164_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0164_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0164_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0164" pos="-0.0175 -0.0303109 0.0198333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0164_free" type="free"/>
      <geom name="seg_0164_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0165" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0165_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0165_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0165_bend_in" stiffness="1.43237"/>
        <geom name="seg_0165_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_13" size="0.00375" rgba="0.095 0.95 0.095 1"/>
        <body name="seg_0166" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0166_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0166_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0166_bend_in" stiffness="1.43237"/>
          <geom name="seg_0166_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0167" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0167_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0167_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0167_bend_in" stiffness="1.43237"/>
            <geom name="seg_0167_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0168_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0168_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0168_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0168_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0168" pos="0.035 0 0.0203" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0168_free" type="free"/>
      <geom name="seg_0168_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0169" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0169_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0169_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0169_bend_in" stiffness="1.43237"/>
        <geom name="seg_0169_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0170" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0170_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0170_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0170_bend_in" stiffness="1.43237"/>
          <geom name="seg_0170_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0171" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0171_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0171_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0171_bend_in" stiffness="1.43237"/>
            <geom name="seg_0171_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0172_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0172_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0172_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0172_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0172" pos="-0.0175 0.0303109 0.0207667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0172_free" type="free"/>
      <geom name="seg_0172_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0173" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0173_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0173_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0173_bend_in" stiffness="1.43237"/>
        <geom name="seg_0173_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0174" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0174_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0174_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0174_bend_in" stiffness="1.43237"/>
          <geom name="seg_0174_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0175" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0175_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0175_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0175_bend_in" stiffness="1.43237"/>
            <geom name="seg_0175_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0176_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0176_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0176_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0176_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0176" pos="-0.0175 -0.0303109 0.0212333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0176_free" type="free"/>
      <geom name="seg_0176_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0177" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0177_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0177_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0177_bend_in" stiffness="1.43237"/>
        <geom name="seg_0177_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_14" size="0.00375" rgba="0.095 0.95 0.226538 1"/>
        <body name="seg_0178" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0178_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0178_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0178_bend_in" stiffness="1.43237"/>
          <geom name="seg_0178_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0179" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0179_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0179_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0179_bend_in" stiffness="1.43237"/>
            <geom name="seg_0179_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0180_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0180_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0180_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0180_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0180" pos="0.035 0 0.0217" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0180_free" type="free"/>
      <geom name="seg_0180_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0181" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0181_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0181_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0181_bend_in" stiffness="1.43237"/>
        <geom name="seg_0181_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0182" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0182_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0182_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0182_bend_in" stiffness="1.43237"/>
          <geom name="seg_0182_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0183" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0183_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0183_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0183_bend_in" stiffness="1.43237"/>
            <geom name="seg_0183_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0184_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0184_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0184_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0184_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0184" pos="-0.0175 0.0303109 0.0221667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0184_free" type="free"/>
      <geom name="seg_0184_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0185" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0185_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0185_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0185_bend_in" stiffness="1.43237"/>
        <geom name="seg_0185_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0186" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0186_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0186_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0186_bend_in" stiffness="1.43237"/>
          <geom name="seg_0186_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0187" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0187_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0187_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0187_bend_in" stiffness="1.43237"/>
            <geom name="seg_0187_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0188_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0188_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0188_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0188_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0188" pos="-0.0175 -0.0303109 0.0226333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0188_free" type="free"/>
      <geom name="seg_0188_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0189" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0189_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0189_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0189_bend_in" stiffness="1.43237"/>
        <geom name="seg_0189_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_15" size="0.00375" rgba="0.095 0.95 0.358077 1"/>
        <body name="seg_0190" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0190_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0190_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0190_bend_in" stiffness="1.43237"/>
          <geom name="seg_0190_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0191" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0191_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0191_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0191_bend_in" stiffness="1.43237"/>
            <geom name="seg_0191_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0192_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0192_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0192_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0192_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0192" pos="0.035 0 0.0231" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0192_free" type="free"/>
      <geom name="seg_0192_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0193" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0193_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0193_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0193_bend_in" stiffness="1.43237"/>
        <geom name="seg_0193_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0194" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0194_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0194_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0194_bend_in" stiffness="1.43237"/>
          <geom name="seg_0194_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0195" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0195_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0195_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0195_bend_in" stiffness="1.43237"/>
            <geom name="seg_0195_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0196_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0196_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0196_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0196_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0196" pos="-0.0175 0.0303109 0.0235667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0196_free" type="free"/>
      <geom name="seg_0196_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0197" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0197_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0197_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0197_bend_in" stiffness="1.43237"/>
        <geom name="seg_0197_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0198" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0198_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0198_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0198_bend_in" stiffness="1.43237"/>
          <geom name="seg_0198_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0199" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0199_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0199_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0199_bend_in" stiffness="1.43237"/>
            <geom name="seg_0199_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0200_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0200_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0200_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0200_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0200" pos="-0.0175 -0.0303109 0.0240333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0200_free" type="free"/>
      <geom name="seg_0200_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0201" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0201_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0201_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0201_bend_in" stiffness="1.43237"/>
        <geom name="seg_0201_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_16" size="0.00375" rgba="0.095 0.95 0.489615 1"/>
        <body name="seg_0202" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0202_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0202_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0202_bend_in" stiffness="1.43237"/>
          <geom name="seg_0202_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0203" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0203_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0203_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0203_bend_in" stiffness="1.43237"/>
            <geom name="seg_0203_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0204_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0204_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0204_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0204_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0204" pos="0.035 0 0.0245" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0204_free" type="free"/>
      <geom name="seg_0204_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0205" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0205_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0205_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0205_bend_in" stiffness="1.43237"/>
        <geom name="seg_0205_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0206" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0206_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0206_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0206_bend_in" stiffness="1.43237"/>
          <geom name="seg_0206_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0207" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0207_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0207_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0207_bend_in" stiffness="1.43237"/>
            <geom name="seg_0207_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0208_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0208_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0208_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0208_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0208" pos="-0.0175 0.0303109 0.0249667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0208_free" type="free"/>
      <geom name="seg_0208_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0209" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0209_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0209_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0209_bend_in" stiffness="1.43237"/>
        <geom name="seg_0209_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0210" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0210_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0210_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0210_bend_in" stiffness="1.43237"/>
          <geom name="seg_0210_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0211" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0211_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0211_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0211_bend_in" stiffness="1.43237"/>
            <geom name="seg_0211_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0212_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0212_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0212_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0212_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0212" pos="-0.0175 -0.0303109 0.0254333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0212_free" type="free"/>
      <geom name="seg_0212_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0213" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0213_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0213_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0213_bend_in" stiffness="1.43237"/>
        <geom name="seg_0213_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_17" size="0.00375" rgba="0.095 0.95 0.621154 1"/>
        <body name="seg_0214" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0214_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0214_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0214_bend_in" stiffness="1.43237"/>
          <geom name="seg_0214_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0215" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0215_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0215_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0215_bend_in" stiffness="1.43237"/>
            <geom name="seg_0215_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0216_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0216_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0216_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0216_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0216" pos="0.035 0 0.0259" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0216_free" type="free"/>
      <geom name="seg_0216_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0217" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0217_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0217_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0217_bend_in" stiffness="1.43237"/>
        <geom name="seg_0217_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0218" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0218_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0218_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0218_bend_in" stiffness="1.43237"/>
          <geom name="seg_0218_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0219" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0219_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0219_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0219_bend_in" stiffness="1.43237"/>
            <geom name="seg_0219_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0220_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0220_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0220_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0220_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0220" pos="-0.0175 0.0303109 0.0263667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0220_free" type="free"/>
      <geom name="seg_0220_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0221" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0221_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0221_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0221_bend_in" stiffness="1.43237"/>
        <geom name="seg_0221_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0222" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0222_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0222_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0222_bend_in" stiffness="1.43237"/>
          <geom name="seg_0222_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0223" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0223_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0223_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0223_bend_in" stiffness="1.43237"/>
            <geom name="seg_0223_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0224_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0224_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0224_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0224_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0224" pos="-0.0175 -0.0303109 0.0268333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0224_free" type="free"/>
      <geom name="seg_0224_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0225" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0225_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0225_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0225_bend_in" stiffness="1.43237"/>
        <geom name="seg_0225_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_18" size="0.00375" rgba="0.095 0.95 0.752692 1"/>
        <body name="seg_0226" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0226_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0226_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0226_bend_in" stiffness="1.43237"/>
          <geom name="seg_0226_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0227" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0227_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0227_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0227_bend_in" stiffness="1.43237"/>
            <geom name="seg_0227_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0228_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0228_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0228_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0228_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0228" pos="0.035 0 0.0273" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0228_free" type="free"/>
      <geom name="seg_0228_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0229" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0229_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0229_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0229_bend_in" stiffness="1.43237"/>
        <geom name="seg_0229_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0230" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0230_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0230_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0230_bend_in" stiffness="1.43237"/>
          <geom name="seg_0230_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0231" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0231_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0231_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0231_bend_in" stiffness="1.43237"/>
            <geom name="seg_0231_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0232_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0232_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0232_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0232_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0232" pos="-0.0175 0.0303109 0.0277667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0232_free" type="free"/>
      <geom name="seg_0232_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0233" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0233_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0233_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0233_bend_in" stiffness="1.43237"/>
        <geom name="seg_0233_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0234" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0234_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0234_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0234_bend_in" stiffness="1.43237"/>
          <geom name="seg_0234_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0235" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0235_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0235_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0235_bend_in" stiffness="1.43237"/>
            <geom name="seg_0235_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0236_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0236_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0236_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0236_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0236" pos="-0.0175 -0.0303109 0.0282333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0236_free" type="free"/>
      <geom name="seg_0236_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0237" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0237_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0237_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0237_bend_in" stiffness="1.43237"/>
        <geom name="seg_0237_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_19" size="0.00375" rgba="0.095 0.95 0.884231 1"/>
        <body name="seg_0238" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0238_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0238_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0238_bend_in" stiffness="1.43237"/>
          <geom name="seg_0238_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0239" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0239_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0239_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0239_bend_in" stiffness="1.43237"/>
            <geom name="seg_0239_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0240_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0240_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0240_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0240_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0240" pos="0.035 0 0.0287" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0240_free" type="free"/>
      <geom name="seg_0240_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0241" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0241_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0241_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0241_bend_in" stiffness="1.43237"/>
        <geom name="seg_0241_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0242" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0242_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0242_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0242_bend_in" stiffness="1.43237"/>
          <geom name="seg_0242_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0243" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0243_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0243_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0243_bend_in" stiffness="1.43237"/>
            <geom name="seg_0243_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0244_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0244_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0244_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0244_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0244" pos="-0.0175 0.0303109 0.0291667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0244_free" type="free"/>
      <geom name="seg_0244_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0245" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0245_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0245_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0245_bend_in" stiffness="1.43237"/>
        <geom name="seg_0245_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0246" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0246_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0246_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0246_bend_in" stiffness="1.43237"/>
          <geom name="seg_0246_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0247" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0247_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0247_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0247_bend_in" stiffness="1.43237"/>
            <geom name="seg_0247_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0248_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0248_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0248_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0248_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0248" pos="-0.0175 -0.0303109 0.0296333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0248_free" type="free"/>
      <geom name="seg_0248_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0249" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0249_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0249_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0249_bend_in" stiffness="1.43237"/>
        <geom name="seg_0249_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_20" size="0.00375" rgba="0.095 0.884231 0.95 1"/>
        <body name="seg_0250" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0250_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0250_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0250_bend_in" stiffness="1.43237"/>
          <geom name="seg_0250_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0251" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0251_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0251_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0251_bend_in" stiffness="1.43237"/>
            <geom name="seg_0251_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0252_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0252_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0252_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0252_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0252" pos="0.035 0 0.0301" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0252_free" type="free"/>
      <geom name="seg_0252_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0253" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0253_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0253_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0253_bend_in" stiffness="1.43237"/>
        <geom name="seg_0253_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0254" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0254_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0254_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0254_bend_in" stiffness="1.43237"/>
          <geom name="seg_0254_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0255" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0255_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0255_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0255_bend_in" stiffness="1.43237"/>
            <geom name="seg_0255_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0256_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0256_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0256_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0256_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0256" pos="-0.0175 0.0303109 0.0305667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0256_free" type="free"/>
      <geom name="seg_0256_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0257" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0257_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0257_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0257_bend_in" stiffness="1.43237"/>
        <geom name="seg_0257_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0258" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0258_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0258_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0258_bend_in" stiffness="1.43237"/>
          <geom name="seg_0258_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0259" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0259_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0259_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0259_bend_in" stiffness="1.43237"/>
            <geom name="seg_0259_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0260_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0260_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0260_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0260_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0260" pos="-0.0175 -0.0303109 0.0310333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0260_free" type="free"/>
      <geom name="seg_0260_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0261" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0261_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0261_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0261_bend_in" stiffness="1.43237"/>
        <geom name="seg_0261_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_21" size="0.00375" rgba="0.095 0.752692 0.95 1"/>
        <body name="seg_0262" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0262_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0262_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0262_bend_in" stiffness="1.43237"/>
          <geom name="seg_0262_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0263" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0263_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0263_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0263_bend_in" stiffness="1.43237"/>
            <geom name="seg_0263_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0264_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0264_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0264_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0264_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0264" pos="0.035 0 0.0315" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0264_free" type="free"/>
      <geom name="seg_0264_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0265" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0265_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0265_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0265_bend_in" stiffness="1.43237"/>
        <geom name="seg_0265_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0266" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0266_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0266_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0266_bend_in" stiffness="1.43237"/>
          <geom name="seg_0266_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0267" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0267_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0267_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0267_bend_in" stiffness="1.43237"/>
            <geom name="seg_0267_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0268_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0268_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0268_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0268_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0268" pos="-0.0175 0.0303109 0.0319667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0268_free" type="free"/>
      <geom name="seg_0268_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0269" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0269_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0269_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0269_bend_in" stiffness="1.43237"/>
        <geom name="seg_0269_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0270" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0270_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0270_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0270_bend_in" stiffness="1.43237"/>
          <geom name="seg_0270_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0271" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0271_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0271_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0271_bend_in" stiffness="1.43237"/>
            <geom name="seg_0271_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0272_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0272_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0272_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0272_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0272" pos="-0.0175 -0.0303109 0.0324333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0272_free" type="free"/>
      <geom name="seg_0272_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0273" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0273_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0273_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0273_bend_in" stiffness="1.43237"/>
        <geom name="seg_0273_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_22" size="0.00375" rgba="0.095 0.621154 0.95 1"/>
        <body name="seg_0274" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0274_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0274_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0274_bend_in" stiffness="1.43237"/>
          <geom name="seg_0274_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0275" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0275_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0275_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0275_bend_in" stiffness="1.43237"/>
            <geom name="seg_0275_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0276_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0276_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0276_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0276_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0276" pos="0.035 0 0.0329" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0276_free" type="free"/>
      <geom name="seg_0276_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0277" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0277_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0277_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0277_bend_in" stiffness="1.43237"/>
        <geom name="seg_0277_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0278" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0278_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0278_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0278_bend_in" stiffness="1.43237"/>
          <geom name="seg_0278_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0279" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0279_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0279_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0279_bend_in" stiffness="1.43237"/>
            <geom name="seg_0279_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0280_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0280_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0280_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0280_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0280" pos="-0.0175 0.0303109 0.0333667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0280_free" type="free"/>
      <geom name="seg_0280_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0281" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0281_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0281_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0281_bend_in" stiffness="1.43237"/>
        <geom name="seg_0281_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0282" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0282_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0282_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0282_bend_in" stiffness="1.43237"/>
          <geom name="seg_0282_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0283" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0283_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0283_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0283_bend_in" stiffness="1.43237"/>
            <geom name="seg_0283_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0284_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0284_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0284_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0284_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0284" pos="-0.0175 -0.0303109 0.0338333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0284_free" type="free"/>
      <geom name="seg_0284_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0285" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0285_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0285_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0285_bend_in" stiffness="1.43237"/>
        <geom name="seg_0285_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_23" size="0.00375" rgba="0.095 0.489615 0.95 1"/>
        <body name="seg_0286" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0286_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0286_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0286_bend_in" stiffness="1.43237"/>
          <geom name="seg_0286_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0287" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0287_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0287_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0287_bend_in" stiffness="1.43237"/>
            <geom name="seg_0287_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0288_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0288_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0288_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0288_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0288" pos="0.035 0 0.0343" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0288_free" type="free"/>
      <geom name="seg_0288_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0289" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0289_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0289_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0289_bend_in" stiffness="1.43237"/>
        <geom name="seg_0289_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0290" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0290_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0290_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0290_bend_in" stiffness="1.43237"/>
          <geom name="seg_0290_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0291" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0291_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0291_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0291_bend_in" stiffness="1.43237"/>
            <geom name="seg_0291_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0292_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0292_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0292_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0292_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0292" pos="-0.0175 0.0303109 0.0347667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0292_free" type="free"/>
      <geom name="seg_0292_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0293" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0293_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0293_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0293_bend_in" stiffness="1.43237"/>
        <geom name="seg_0293_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0294" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0294_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0294_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0294_bend_in" stiffness="1.43237"/>
          <geom name="seg_0294_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0295" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0295_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0295_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0295_bend_in" stiffness="1.43237"/>
            <geom name="seg_0295_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0296_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0296_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0296_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0296_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0296" pos="-0.0175 -0.0303109 0.0352333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0296_free" type="free"/>
      <geom name="seg_0296_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0297" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0297_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0297_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0297_bend_in" stiffness="1.43237"/>
        <geom name="seg_0297_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_24" size="0.00375" rgba="0.095 0.358077 0.95 1"/>
        <body name="seg_0298" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0298_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0298_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0298_bend_in" stiffness="1.43237"/>
          <geom name="seg_0298_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0299" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0299_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0299_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0299_bend_in" stiffness="1.43237"/>
            <geom name="seg_0299_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0300_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0300_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0300_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0300_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0300" pos="0.035 0 0.0357" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0300_free" type="free"/>
      <geom name="seg_0300_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0301" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0301_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0301_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0301_bend_in" stiffness="1.43237"/>
        <geom name="seg_0301_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0302" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0302_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0302_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0302_bend_in" stiffness="1.43237"/>
          <geom name="seg_0302_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0303" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0303_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0303_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0303_bend_in" stiffness="1.43237"/>
            <geom name="seg_0303_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0304_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0304_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0304_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0304_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0304" pos="-0.0175 0.0303109 0.0361667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0304_free" type="free"/>
      <geom name="seg_0304_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0305" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0305_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0305_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0305_bend_in" stiffness="1.43237"/>
        <geom name="seg_0305_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0306" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0306_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0306_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0306_bend_in" stiffness="1.43237"/>
          <geom name="seg_0306_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0307" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0307_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0307_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0307_bend_in" stiffness="1.43237"/>
            <geom name="seg_0307_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0308_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0308_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0308_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0308_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0308" pos="-0.0175 -0.0303109 0.0366333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0308_free" type="free"/>
      <geom name="seg_0308_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0309" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0309_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0309_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0309_bend_in" stiffness="1.43237"/>
        <geom name="seg_0309_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_25" size="0.00375" rgba="0.095 0.226538 0.95 1"/>
        <body name="seg_0310" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0310_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0310_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0310_bend_in" stiffness="1.43237"/>
          <geom name="seg_0310_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0311" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0311_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0311_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0311_bend_in" stiffness="1.43237"/>
            <geom name="seg_0311_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0312_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0312_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0312_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0312_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0312" pos="0.035 0 0.0371" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0312_free" type="free"/>
      <geom name="seg_0312_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0313" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0313_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0313_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0313_bend_in" stiffness="1.43237"/>
        <geom name="seg_0313_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0314" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0314_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0314_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0314_bend_in" stiffness="1.43237"/>
          <geom name="seg_0314_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0315" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0315_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0315_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0315_bend_in" stiffness="1.43237"/>
            <geom name="seg_0315_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0316_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0316_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0316_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0316_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0316" pos="-0.0175 0.0303109 0.0375667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0316_free" type="free"/>
      <geom name="seg_0316_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0317" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0317_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0317_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0317_bend_in" stiffness="1.43237"/>
        <geom name="seg_0317_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0318" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0318_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0318_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0318_bend_in" stiffness="1.43237"/>
          <geom name="seg_0318_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0319" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0319_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0319_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0319_bend_in" stiffness="1.43237"/>
            <geom name="seg_0319_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0320_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0320_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0320_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0320_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0320" pos="-0.0175 -0.0303109 0.0380333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0320_free" type="free"/>
      <geom name="seg_0320_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0321" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0321_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0321_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0321_bend_in" stiffness="1.43237"/>
        <geom name="seg_0321_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_26" size="0.00375" rgba="0.095 0.095 0.95 1"/>
        <body name="seg_0322" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0322_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0322_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0322_bend_in" stiffness="1.43237"/>
          <geom name="seg_0322_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0323" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0323_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0323_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0323_bend_in" stiffness="1.43237"/>
            <geom name="seg_0323_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0324_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0324_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0324_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0324_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0324" pos="0.035 0 0.0385" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0324_free" type="free"/>
      <geom name="seg_0324_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0325" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0325_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0325_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0325_bend_in" stiffness="1.43237"/>
        <geom name="seg_0325_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0326" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0326_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0326_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0326_bend_in" stiffness="1.43237"/>
          <geom name="seg_0326_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0327" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0327_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0327_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0327_bend_in" stiffness="1.43237"/>
            <geom name="seg_0327_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0328_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0328_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0328_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0328_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0328" pos="-0.0175 0.0303109 0.0389667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0328_free" type="free"/>
      <geom name="seg_0328_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0329" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0329_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0329_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0329_bend_in" stiffness="1.43237"/>
        <geom name="seg_0329_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0330" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0330_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0330_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0330_bend_in" stiffness="1.43237"/>
          <geom name="seg_0330_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0331" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0331_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0331_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0331_bend_in" stiffness="1.43237"/>
            <geom name="seg_0331_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0332_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0332_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0332_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0332_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0332" pos="-0.0175 -0.0303109 0.0394333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0332_free" type="free"/>
      <geom name="seg_0332_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0333" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0333_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0333_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0333_bend_in" stiffness="1.43237"/>
        <geom name="seg_0333_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_27" size="0.00375" rgba="0.226538 0.095 0.95 1"/>
        <body name="seg_0334" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0334_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0334_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0334_bend_in" stiffness="1.43237"/>
          <geom name="seg_0334_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0335" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0335_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0335_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0335_bend_in" stiffness="1.43237"/>
            <geom name="seg_0335_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0336_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0336_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0336_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0336_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0336" pos="0.035 0 0.0399" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0336_free" type="free"/>
      <geom name="seg_0336_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0337" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0337_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0337_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0337_bend_in" stiffness="1.43237"/>
        <geom name="seg_0337_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0338" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0338_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0338_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0338_bend_in" stiffness="1.43237"/>
          <geom name="seg_0338_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0339" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0339_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0339_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0339_bend_in" stiffness="1.43237"/>
            <geom name="seg_0339_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0340_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0340_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0340_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0340_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0340" pos="-0.0175 0.0303109 0.0403667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0340_free" type="free"/>
      <geom name="seg_0340_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0341" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0341_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0341_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0341_bend_in" stiffness="1.43237"/>
        <geom name="seg_0341_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0342" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0342_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0342_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0342_bend_in" stiffness="1.43237"/>
          <geom name="seg_0342_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0343" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0343_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0343_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0343_bend_in" stiffness="1.43237"/>
            <geom name="seg_0343_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0344_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0344_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0344_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0344_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0344" pos="-0.0175 -0.0303109 0.0408333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0344_free" type="free"/>
      <geom name="seg_0344_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0345" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0345_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0345_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0345_bend_in" stiffness="1.43237"/>
        <geom name="seg_0345_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_28" size="0.00375" rgba="0.358077 0.095 0.95 1"/>
        <body name="seg_0346" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0346_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0346_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0346_bend_in" stiffness="1.43237"/>
          <geom name="seg_0346_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0347" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0347_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0347_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0347_bend_in" stiffness="1.43237"/>
            <geom name="seg_0347_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0348_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0348_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0348_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0348_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0348" pos="0.035 0 0.0413" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0348_free" type="free"/>
      <geom name="seg_0348_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0349" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0349_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0349_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0349_bend_in" stiffness="1.43237"/>
        <geom name="seg_0349_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0350" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0350_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0350_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0350_bend_in" stiffness="1.43237"/>
          <geom name="seg_0350_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0351" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0351_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0351_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0351_bend_in" stiffness="1.43237"/>
            <geom name="seg_0351_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0352_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0352_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0352_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0352_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0352" pos="-0.0175 0.0303109 0.0417667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0352_free" type="free"/>
      <geom name="seg_0352_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0353" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0353_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0353_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0353_bend_in" stiffness="1.43237"/>
        <geom name="seg_0353_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0354" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0354_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0354_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0354_bend_in" stiffness="1.43237"/>
          <geom name="seg_0354_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0355" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0355_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0355_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0355_bend_in" stiffness="1.43237"/>
            <geom name="seg_0355_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0356_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0356_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0356_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0356_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0356" pos="-0.0175 -0.0303109 0.0422333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0356_free" type="free"/>
      <geom name="seg_0356_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0357" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0357_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0357_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0357_bend_in" stiffness="1.43237"/>
        <geom name="seg_0357_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_29" size="0.00375" rgba="0.489615 0.095 0.95 1"/>
        <body name="seg_0358" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0358_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0358_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0358_bend_in" stiffness="1.43237"/>
          <geom name="seg_0358_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0359" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0359_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0359_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0359_bend_in" stiffness="1.43237"/>
            <geom name="seg_0359_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0360_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0360_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0360_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0360_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0360" pos="0.035 0 0.0427" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0360_free" type="free"/>
      <geom name="seg_0360_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0361" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0361_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0361_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0361_bend_in" stiffness="1.43237"/>
        <geom name="seg_0361_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0362" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0362_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0362_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0362_bend_in" stiffness="1.43237"/>
          <geom name="seg_0362_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0363" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0363_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0363_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0363_bend_in" stiffness="1.43237"/>
            <geom name="seg_0363_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0364_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0364_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0364_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0364_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0364" pos="-0.0175 0.0303109 0.0431667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0364_free" type="free"/>
      <geom name="seg_0364_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0365" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0365_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0365_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0365_bend_in" stiffness="1.43237"/>
        <geom name="seg_0365_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0366" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0366_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0366_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0366_bend_in" stiffness="1.43237"/>
          <geom name="seg_0366_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0367" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0367_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0367_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0367_bend_in" stiffness="1.43237"/>
            <geom name="seg_0367_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0368_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0368_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0368_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0368_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0368" pos="-0.0175 -0.0303109 0.0436333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0368_free" type="free"/>
      <geom name="seg_0368_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0369" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0369_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0369_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0369_bend_in" stiffness="1.43237"/>
        <geom name="seg_0369_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_30" size="0.00375" rgba="0.621154 0.095 0.95 1"/>
        <body name="seg_0370" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0370_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0370_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0370_bend_in" stiffness="1.43237"/>
          <geom name="seg_0370_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0371" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0371_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0371_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0371_bend_in" stiffness="1.43237"/>
            <geom name="seg_0371_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0372_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0372_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0372_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0372_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0372" pos="0.035 0 0.0441" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0372_free" type="free"/>
      <geom name="seg_0372_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0373" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0373_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0373_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0373_bend_in" stiffness="1.43237"/>
        <geom name="seg_0373_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0374" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0374_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0374_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0374_bend_in" stiffness="1.43237"/>
          <geom name="seg_0374_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0375" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0375_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0375_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0375_bend_in" stiffness="1.43237"/>
            <geom name="seg_0375_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0376_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0376_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0376_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0376_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0376" pos="-0.0175 0.0303109 0.0445667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0376_free" type="free"/>
      <geom name="seg_0376_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0377" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0377_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0377_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0377_bend_in" stiffness="1.43237"/>
        <geom name="seg_0377_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0378" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0378_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0378_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0378_bend_in" stiffness="1.43237"/>
          <geom name="seg_0378_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0379" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0379_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0379_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0379_bend_in" stiffness="1.43237"/>
            <geom name="seg_0379_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0380_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0380_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0380_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0380_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0380" pos="-0.0175 -0.0303109 0.0450333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0380_free" type="free"/>
      <geom name="seg_0380_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0381" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0381_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0381_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0381_bend_in" stiffness="1.43237"/>
        <geom name="seg_0381_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_31" size="0.00375" rgba="0.752692 0.095 0.95 1"/>
        <body name="seg_0382" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0382_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0382_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0382_bend_in" stiffness="1.43237"/>
          <geom name="seg_0382_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0383" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0383_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0383_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0383_bend_in" stiffness="1.43237"/>
            <geom name="seg_0383_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0384_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0384_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0384_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0384_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0384" pos="0.035 0 0.0455" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0384_free" type="free"/>
      <geom name="seg_0384_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0385" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0385_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0385_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0385_bend_in" stiffness="1.43237"/>
        <geom name="seg_0385_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0386" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0386_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0386_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0386_bend_in" stiffness="1.43237"/>
          <geom name="seg_0386_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0387" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0387_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0387_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0387_bend_in" stiffness="1.43237"/>
            <geom name="seg_0387_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0388_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0388_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0388_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0388_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0388" pos="-0.0175 0.0303109 0.0459667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0388_free" type="free"/>
      <geom name="seg_0388_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0389" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0389_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0389_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0389_bend_in" stiffness="1.43237"/>
        <geom name="seg_0389_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0390" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0390_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0390_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0390_bend_in" stiffness="1.43237"/>
          <geom name="seg_0390_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0391" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0391_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0391_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0391_bend_in" stiffness="1.43237"/>
            <geom name="seg_0391_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0392_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0392_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0392_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0392_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0392" pos="-0.0175 -0.0303109 0.0464333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0392_free" type="free"/>
      <geom name="seg_0392_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0393" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0393_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0393_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0393_bend_in" stiffness="1.43237"/>
        <geom name="seg_0393_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_32" size="0.00375" rgba="0.884231 0.095 0.95 1"/>
        <body name="seg_0394" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0394_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0394_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0394_bend_in" stiffness="1.43237"/>
          <geom name="seg_0394_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0395" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0395_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0395_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0395_bend_in" stiffness="1.43237"/>
            <geom name="seg_0395_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0396_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0396_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0396_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0396_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0396" pos="0.035 0 0.0469" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0396_free" type="free"/>
      <geom name="seg_0396_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0397" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0397_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0397_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0397_bend_in" stiffness="1.43237"/>
        <geom name="seg_0397_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0398" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0398_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0398_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0398_bend_in" stiffness="1.43237"/>
          <geom name="seg_0398_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0399" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0399_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0399_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0399_bend_in" stiffness="1.43237"/>
            <geom name="seg_0399_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0400_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0400_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0400_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0400_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0400" pos="-0.0175 0.0303109 0.0473667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0400_free" type="free"/>
      <geom name="seg_0400_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0401" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0401_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0401_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0401_bend_in" stiffness="1.43237"/>
        <geom name="seg_0401_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0402" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0402_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0402_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0402_bend_in" stiffness="1.43237"/>
          <geom name="seg_0402_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0403" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0403_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0403_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0403_bend_in" stiffness="1.43237"/>
            <geom name="seg_0403_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0404_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0404_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0404_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0404_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0404" pos="-0.0175 -0.0303109 0.0478333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0404_free" type="free"/>
      <geom name="seg_0404_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0405" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0405_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0405_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0405_bend_in" stiffness="1.43237"/>
        <geom name="seg_0405_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_33" size="0.00375" rgba="0.95 0.095 0.884231 1"/>
        <body name="seg_0406" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0406_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0406_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0406_bend_in" stiffness="1.43237"/>
          <geom name="seg_0406_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0407" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0407_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0407_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0407_bend_in" stiffness="1.43237"/>
            <geom name="seg_0407_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0408_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0408_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0408_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0408_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0408" pos="0.035 0 0.0483" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0408_free" type="free"/>
      <geom name="seg_0408_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0409" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0409_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0409_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0409_bend_in" stiffness="1.43237"/>
        <geom name="seg_0409_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0410" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0410_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0410_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0410_bend_in" stiffness="1.43237"/>
          <geom name="seg_0410_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0411" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0411_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0411_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0411_bend_in" stiffness="1.43237"/>
            <geom name="seg_0411_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0412_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0412_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0412_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0412_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0412" pos="-0.0175 0.0303109 0.0487667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0412_free" type="free"/>
      <geom name="seg_0412_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0413" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0413_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0413_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0413_bend_in" stiffness="1.43237"/>
        <geom name="seg_0413_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0414" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0414_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0414_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0414_bend_in" stiffness="1.43237"/>
          <geom name="seg_0414_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0415" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0415_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0415_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0415_bend_in" stiffness="1.43237"/>
            <geom name="seg_0415_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0416_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0416_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0416_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0416_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0416" pos="-0.0175 -0.0303109 0.0492333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0416_free" type="free"/>
      <geom name="seg_0416_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0417" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0417_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0417_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0417_bend_in" stiffness="1.43237"/>
        <geom name="seg_0417_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_34" size="0.00375" rgba="0.95 0.095 0.752692 1"/>
        <body name="seg_0418" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0418_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0418_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0418_bend_in" stiffness="1.43237"/>
          <geom name="seg_0418_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0419" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0419_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0419_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0419_bend_in" stiffness="1.43237"/>
            <geom name="seg_0419_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0420_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0420_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0420_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0420_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0420" pos="0.035 0 0.0497" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0420_free" type="free"/>
      <geom name="seg_0420_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0421" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0421_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0421_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0421_bend_in" stiffness="1.43237"/>
        <geom name="seg_0421_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0422" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0422_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0422_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0422_bend_in" stiffness="1.43237"/>
          <geom name="seg_0422_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0423" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0423_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0423_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0423_bend_in" stiffness="1.43237"/>
            <geom name="seg_0423_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0424_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0424_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0424_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0424_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0424" pos="-0.0175 0.0303109 0.0501667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0424_free" type="free"/>
      <geom name="seg_0424_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0425" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0425_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0425_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0425_bend_in" stiffness="1.43237"/>
        <geom name="seg_0425_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0426" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0426_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0426_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0426_bend_in" stiffness="1.43237"/>
          <geom name="seg_0426_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0427" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0427_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0427_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0427_bend_in" stiffness="1.43237"/>
            <geom name="seg_0427_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0428_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0428_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0428_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0428_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0428" pos="-0.0175 -0.0303109 0.0506333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0428_free" type="free"/>
      <geom name="seg_0428_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0429" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0429_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0429_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0429_bend_in" stiffness="1.43237"/>
        <geom name="seg_0429_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_35" size="0.00375" rgba="0.95 0.095 0.621154 1"/>
        <body name="seg_0430" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0430_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0430_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0430_bend_in" stiffness="1.43237"/>
          <geom name="seg_0430_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0431" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0431_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0431_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0431_bend_in" stiffness="1.43237"/>
            <geom name="seg_0431_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0432_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0432_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0432_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0432_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0432" pos="0.035 0 0.0511" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0432_free" type="free"/>
      <geom name="seg_0432_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0433" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0433_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0433_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0433_bend_in" stiffness="1.43237"/>
        <geom name="seg_0433_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0434" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0434_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0434_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0434_bend_in" stiffness="1.43237"/>
          <geom name="seg_0434_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0435" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0435_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0435_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0435_bend_in" stiffness="1.43237"/>
            <geom name="seg_0435_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0436_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0436_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0436_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0436_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0436" pos="-0.0175 0.0303109 0.0515667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0436_free" type="free"/>
      <geom name="seg_0436_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0437" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0437_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0437_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0437_bend_in" stiffness="1.43237"/>
        <geom name="seg_0437_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0438" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0438_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0438_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0438_bend_in" stiffness="1.43237"/>
          <geom name="seg_0438_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0439" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0439_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0439_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0439_bend_in" stiffness="1.43237"/>
            <geom name="seg_0439_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0440_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0440_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0440_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0440_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0440" pos="-0.0175 -0.0303109 0.0520333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0440_free" type="free"/>
      <geom name="seg_0440_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0441" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0441_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0441_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0441_bend_in" stiffness="1.43237"/>
        <geom name="seg_0441_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_36" size="0.00375" rgba="0.95 0.095 0.489615 1"/>
        <body name="seg_0442" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0442_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0442_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0442_bend_in" stiffness="1.43237"/>
          <geom name="seg_0442_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0443" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0443_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0443_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0443_bend_in" stiffness="1.43237"/>
            <geom name="seg_0443_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0444_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0444_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0444_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0444_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0444" pos="0.035 0 0.0525" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0444_free" type="free"/>
      <geom name="seg_0444_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0445" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0445_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0445_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0445_bend_in" stiffness="1.43237"/>
        <geom name="seg_0445_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0446" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0446_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0446_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0446_bend_in" stiffness="1.43237"/>
          <geom name="seg_0446_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0447" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0447_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0447_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0447_bend_in" stiffness="1.43237"/>
            <geom name="seg_0447_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0448_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0448_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0448_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0448_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0448" pos="-0.0175 0.0303109 0.0529667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0448_free" type="free"/>
      <geom name="seg_0448_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0449" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0449_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0449_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0449_bend_in" stiffness="1.43237"/>
        <geom name="seg_0449_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0450" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0450_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0450_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0450_bend_in" stiffness="1.43237"/>
          <geom name="seg_0450_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0451" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0451_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0451_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0451_bend_in" stiffness="1.43237"/>
            <geom name="seg_0451_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0452_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0452_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0452_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0452_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0452" pos="-0.0175 -0.0303109 0.0534333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0452_free" type="free"/>
      <geom name="seg_0452_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0453" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0453_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0453_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0453_bend_in" stiffness="1.43237"/>
        <geom name="seg_0453_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_37" size="0.00375" rgba="0.95 0.095 0.358077 1"/>
        <body name="seg_0454" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0454_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0454_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0454_bend_in" stiffness="1.43237"/>
          <geom name="seg_0454_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0455" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0455_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0455_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0455_bend_in" stiffness="1.43237"/>
            <geom name="seg_0455_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0456_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0456_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0456_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0456_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0456" pos="0.035 0 0.0539" quat="0.608758 0.00255436 -0.00196003 0.793349">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0456_free" type="free"/>
      <geom name="seg_0456_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0457" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0457_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0457_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0457_bend_in" stiffness="1.43237"/>
        <geom name="seg_0457_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0458" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0458_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0458_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0458_bend_in" stiffness="1.43237"/>
          <geom name="seg_0458_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0459" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0459_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0459_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0459_bend_in" stiffness="1.43237"/>
            <geom name="seg_0459_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0460_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0460_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0460_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0460_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0460" pos="-0.0175 0.0303109 0.0543667" quat="-0.382681 0.00297462 0.00123213 0.923875">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0460_free" type="free"/>
      <geom name="seg_0460_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0461" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0461_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0461_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0461_bend_in" stiffness="1.43237"/>
        <geom name="seg_0461_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0462" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0462_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0462_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0462_bend_in" stiffness="1.43237"/>
          <geom name="seg_0462_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0463" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0463_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0463_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0463_bend_in" stiffness="1.43237"/>
            <geom name="seg_0463_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0464_dummy" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
              <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
              <joint name="seg_0464_twist" stiffness="0.133594" axis="1 0 0"/>
              <joint name="seg_0464_bend_out" stiffness="0.112297" axis="0 1 0"/>
              <joint name="seg_0464_bend_in" stiffness="1.43237"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0464" pos="-0.0175 -0.0303109 0.0548333" quat="0.99144 -0.000420256 -0.00319216 -0.130526">
      <inertial pos="0.00905885 -0.000794154 0" mass="6.47836e-05" diaginertia="1.53751e-10 1.79897e-09 1.93156e-09"/>
      <joint name="seg_0464_free" type="free"/>
      <geom name="seg_0464_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0465" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
        <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
        <joint name="seg_0465_twist" stiffness="0.133594" axis="1 0 0"/>
        <joint name="seg_0465_bend_out" stiffness="0.112297" axis="0 1 0"/>
        <joint name="seg_0465_bend_in" stiffness="1.43237"/>
        <geom name="seg_0465_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
        <site name="marker_38" size="0.00375" rgba="0.95 0.095 0.226538 1"/>
        <body name="seg_0466" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
          <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
          <joint name="seg_0466_twist" stiffness="0.133594" axis="1 0 0"/>
          <joint name="seg_0466_bend_out" stiffness="0.112297" axis="0 1 0"/>
          <joint name="seg_0466_bend_in" stiffness="1.43237"/>
          <geom name="seg_0466_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0467" pos="0.0181177 0 0" quat="0.965926 0.00166663 0 0.258814">
            <inertial pos="0.00905885 -0.000794154 0" mass="0.000129567" diaginertia="3.07502e-10 3.59794e-09 3.86312e-09"/>
            <joint name="seg_0467_twist" stiffness="0.133594" axis="1 0 0"/>
            <joint name="seg_0467_bend_out" stiffness="0.112297" axis="0 1 0"/>
            <joint name="seg_0467_bend_in" stiffness="1.43237"/>
            <geom name="seg_0467_geom" size="0.00905885 0.0025 0.0007" pos="0.00905885 0 0" type="box" friction="0.3 0 0" solref="9.51399e-05" rgba="0.72 0.74 0.78 1"/>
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
    <exclude body1="seg_0239" body2="seg_0240"/>
    <exclude body1="seg_0243" body2="seg_0244"/>
    <exclude body1="seg_0247" body2="seg_0248"/>
    <exclude body1="seg_0251" body2="seg_0252"/>
    <exclude body1="seg_0255" body2="seg_0256"/>
    <exclude body1="seg_0259" body2="seg_0260"/>
    <exclude body1="seg_0263" body2="seg_0264"/>
    <exclude body1="seg_0267" body2="seg_0268"/>
    <exclude body1="seg_0271" body2="seg_0272"/>
    <exclude body1="seg_0275" body2="seg_0276"/>
    <exclude body1="seg_0279" body2="seg_0280"/>
    <exclude body1="seg_0283" body2="seg_0284"/>
    <exclude body1="seg_0287" body2="seg_0288"/>
    <exclude body1="seg_0291" body2="seg_0292"/>
    <exclude body1="seg_0295" body2="seg_0296"/>
    <exclude body1="seg_0299" body2="seg_0300"/>
    <exclude body1="seg_0303" body2="seg_0304"/>
    <exclude body1="seg_0307" body2="seg_0308"/>
    <exclude body1="seg_0311" body2="seg_0312"/>
    <exclude body1="seg_0315" body2="seg_0316"/>
    <exclude body1="seg_0319" body2="seg_0320"/>
    <exclude body1="seg_0323" body2="seg_0324"/>
    <exclude body1="seg_0327" body2="seg_0328"/>
    <exclude body1="seg_0331" body2="seg_0332"/>
    <exclude body1="seg_0335" body2="seg_0336"/>
    <exclude body1="seg_0339" body2="seg_0340"/>
    <exclude body1="seg_0343" body2="seg_0344"/>
    <exclude body1="seg_0347" body2="seg_0348"/>
    <exclude body1="seg_0351" body2="seg_0352"/>
    <exclude body1="seg_0355" body2="seg_0356"/>
    <exclude body1="seg_0359" body2="seg_0360"/>
    <exclude body1="seg_0363" body2="seg_0364"/>
    <exclude body1="seg_0367" body2="seg_0368"/>
    <exclude body1="seg_0371" body2="seg_0372"/>
    <exclude body1="seg_0375" body2="seg_0376"/>
    <exclude body1="seg_0379" body2="seg_0380"/>
    <exclude body1="seg_0383" body2="seg_0384"/>
    <exclude body1="seg_0387" body2="seg_0388"/>
    <exclude body1="seg_0391" body2="seg_0392"/>
    <exclude body1="seg_0395" body2="seg_0396"/>
    <exclude body1="seg_0399" body2="seg_0400"/>
    <exclude body1="seg_0403" body2="seg_0404"/>
    <exclude body1="seg_0407" body2="seg_0408"/>
    <exclude body1="seg_0411" body2="seg_0412"/>
    <exclude body1="seg_0415" body2="seg_0416"/>
    <exclude body1="seg_0419" body2="seg_0420"/>
    <exclude body1="seg_0423" body2="seg_0424"/>
    <exclude body1="seg_0427" body2="seg_0428"/>
    <exclude body1="seg_0431" body2="seg_0432"/>
    <exclude body1="seg_0435" body2="seg_0436"/>
    <exclude body1="seg_0439" body2="seg_0440"/>
    <exclude body1="seg_0443" body2="seg_0444"/>
    <exclude body1="seg_0447" body2="seg_0448"/>
    <exclude body1="seg_0451" body2="seg_0452"/>
    <exclude body1="seg_0455" body2="seg_0456"/>
    <exclude body1="seg_0459" body2="seg_0460"/>
    <exclude body1="seg_0463" body2="seg_0464"/>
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
    <weld name="cut_seg_0120" body1="seg_0120_dummy" body2="seg_0120" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0124" body1="seg_0124_dummy" body2="seg_0124" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0128" body1="seg_0128_dummy" body2="seg_0128" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0132" body1="seg_0132_dummy" body2="seg_0132" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0136" body1="seg_0136_dummy" body2="seg_0136" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0140" body1="seg_0140_dummy" body2="seg_0140" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0144" body1="seg_0144_dummy" body2="seg_0144" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0148" body1="seg_0148_dummy" body2="seg_0148" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0152" body1="seg_0152_dummy" body2="seg_0152" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0156" body1="seg_0156_dummy" body2="seg_0156" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0160" body1="seg_0160_dummy" body2="seg_0160" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0164" body1="seg_0164_dummy" body2="seg_0164" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0168" body1="seg_0168_dummy" body2="seg_0168" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0172" body1="seg_0172_dummy" body2="seg_0172" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0176" body1="seg_0176_dummy" body2="seg_0176" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0180" body1="seg_0180_dummy" body2="seg_0180" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0184" body1="seg_0184_dummy" body2="seg_0184" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0188" body1="seg_0188_dummy" body2="seg_0188" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0192" body1="seg_0192_dummy" body2="seg_0192" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0196" body1="seg_0196_dummy" body2="seg_0196" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0200" body1="seg_0200_dummy" body2="seg_0200" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0204" body1="seg_0204_dummy" body2="seg_0204" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0208" body1="seg_0208_dummy" body2="seg_0208" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0212" body1="seg_0212_dummy" body2="seg_0212" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0216" body1="seg_0216_dummy" body2="seg_0216" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0220" body1="seg_0220_dummy" body2="seg_0220" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0224" body1="seg_0224_dummy" body2="seg_0224" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0228" body1="seg_0228_dummy" body2="seg_0228" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0232" body1="seg_0232_dummy" body2="seg_0232" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0236" body1="seg_0236_dummy" body2="seg_0236" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0240" body1="seg_0240_dummy" body2="seg_0240" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0244" body1="seg_0244_dummy" body2="seg_0244" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0248" body1="seg_0248_dummy" body2="seg_0248" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0252" body1="seg_0252_dummy" body2="seg_0252" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0256" body1="seg_0256_dummy" body2="seg_0256" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0260" body1="seg_0260_dummy" body2="seg_0260" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0264" body1="seg_0264_dummy" body2="seg_0264" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0268" body1="seg_0268_dummy" body2="seg_0268" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0272" body1="seg_0272_dummy" body2="seg_0272" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0276" body1="seg_0276_dummy" body2="seg_0276" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0280" body1="seg_0280_dummy" body2="seg_0280" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0284" body1="seg_0284_dummy" body2="seg_0284" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0288" body1="seg_0288_dummy" body2="seg_0288" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0292" body1="seg_0292_dummy" body2="seg_0292" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0296" body1="seg_0296_dummy" body2="seg_0296" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0300" body1="seg_0300_dummy" body2="seg_0300" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0304" body1="seg_0304_dummy" body2="seg_0304" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0308" body1="seg_0308_dummy" body2="seg_0308" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0312" body1="seg_0312_dummy" body2="seg_0312" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0316" body1="seg_0316_dummy" body2="seg_0316" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0320" body1="seg_0320_dummy" body2="seg_0320" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0324" body1="seg_0324_dummy" body2="seg_0324" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0328" body1="seg_0328_dummy" body2="seg_0328" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0332" body1="seg_0332_dummy" body2="seg_0332" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0336" body1="seg_0336_dummy" body2="seg_0336" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0340" body1="seg_0340_dummy" body2="seg_0340" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0344" body1="seg_0344_dummy" body2="seg_0344" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0348" body1="seg_0348_dummy" body2="seg_0348" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0352" body1="seg_0352_dummy" body2="seg_0352" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0356" body1="seg_0356_dummy" body2="seg_0356" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0360" body1="seg_0360_dummy" body2="seg_0360" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0364" body1="seg_0364_dummy" body2="seg_0364" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0368" body1="seg_0368_dummy" body2="seg_0368" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0372" body1="seg_0372_dummy" body2="seg_0372" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0376" body1="seg_0376_dummy" body2="seg_0376" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0380" body1="seg_0380_dummy" body2="seg_0380" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0384" body1="seg_0384_dummy" body2="seg_0384" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0388" body1="seg_0388_dummy" body2="seg_0388" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0392" body1="seg_0392_dummy" body2="seg_0392" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0396" body1="seg_0396_dummy" body2="seg_0396" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0400" body1="seg_0400_dummy" body2="seg_0400" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0404" body1="seg_0404_dummy" body2="seg_0404" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0408" body1="seg_0408_dummy" body2="seg_0408" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0412" body1="seg_0412_dummy" body2="seg_0412" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0416" body1="seg_0416_dummy" body2="seg_0416" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0420" body1="seg_0420_dummy" body2="seg_0420" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0424" body1="seg_0424_dummy" body2="seg_0424" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0428" body1="seg_0428_dummy" body2="seg_0428" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0432" body1="seg_0432_dummy" body2="seg_0432" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0436" body1="seg_0436_dummy" body2="seg_0436" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0440" body1="seg_0440_dummy" body2="seg_0440" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0444" body1="seg_0444_dummy" body2="seg_0444" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0448" body1="seg_0448_dummy" body2="seg_0448" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0452" body1="seg_0452_dummy" body2="seg_0452" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0456" body1="seg_0456_dummy" body2="seg_0456" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0460" body1="seg_0460_dummy" body2="seg_0460" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
    <weld name="cut_seg_0464" body1="seg_0464_dummy" body2="seg_0464" torquescale="100" solref="1e-06" solimp="0.9999 0.9999"/>
  </equality>
</mujoco>
