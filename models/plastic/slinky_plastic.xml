<mujoco model="slinky_plastic">
  <compiler angle="radian"/>

  <option timestep="1.16667e-05" integrator="implicitfast"/>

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
    <body name="seg_0000" pos="0.035 0 0.0007" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
      <joint name="seg_0000_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
      <joint name="seg_0000_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
      <joint name="seg_0000_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
      <geom name="seg_0000_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0001" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0001_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0001_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0001_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0001_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0002" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0002_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0002_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0002_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0002_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0003" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0003_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0003_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0003_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0003_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0004_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0004_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0004_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0004_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0004" pos="0.0175 0.0303109 0.000933333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0004_free" type="free"/>
      <geom name="seg_0004_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0005" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0005_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0005_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0005_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0005_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0006" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0006_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0006_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0006_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0006_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0007" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0007_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0007_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0007_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0007_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0008_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0008_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0008_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0008_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0008" pos="-0.0175 0.0303109 0.00116667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0008_free" type="free"/>
      <geom name="seg_0008_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0009" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0009_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0009_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0009_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0009_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0010" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0010_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0010_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0010_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0010_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0011" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0011_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0011_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0011_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0011_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0012_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0012_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0012_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0012_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0012" pos="-0.035 0 0.0014" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0012_free" type="free"/>
      <geom name="seg_0012_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0013" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0013_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0013_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0013_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0013_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0014" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0014_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0014_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0014_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0014_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0015" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0015_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0015_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0015_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0015_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0016_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0016_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0016_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0016_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0016" pos="-0.0175 -0.0303109 0.00163333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0016_free" type="free"/>
      <geom name="seg_0016_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0017" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0017_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0017_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0017_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0017_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0018" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0018_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0018_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0018_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0018_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_00" size="0.00375" rgba="0.95 0.095 0.095 1"/>
          <body name="seg_0019" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0019_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0019_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0019_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0019_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0020_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0020_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0020_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0020_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0020" pos="0.0175 -0.0303109 0.00186667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0020_free" type="free"/>
      <geom name="seg_0020_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0021" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0021_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0021_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0021_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0021_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0022" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0022_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0022_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0022_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0022_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0023" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0023_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0023_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0023_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0023_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0024_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0024_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0024_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0024_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0024" pos="0.035 0 0.0021" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0024_free" type="free"/>
      <geom name="seg_0024_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0025" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0025_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0025_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0025_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0025_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0026" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0026_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0026_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0026_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0026_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0027" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0027_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0027_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0027_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0027_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0028_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0028_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0028_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0028_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0028" pos="0.0175 0.0303109 0.00233333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0028_free" type="free"/>
      <geom name="seg_0028_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0029" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0029_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0029_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0029_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0029_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0030" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0030_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0030_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0030_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0030_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0031" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0031_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0031_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0031_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0031_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0032_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0032_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0032_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0032_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0032" pos="-0.0175 0.0303109 0.00256667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0032_free" type="free"/>
      <geom name="seg_0032_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0033" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0033_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0033_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0033_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0033_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0034" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0034_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0034_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0034_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0034_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0035" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0035_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0035_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0035_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0035_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0036_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0036_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0036_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0036_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0036" pos="-0.035 0 0.0028" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0036_free" type="free"/>
      <geom name="seg_0036_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0037" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0037_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0037_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0037_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0037_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0038" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0038_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0038_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0038_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0038_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0039" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0039_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0039_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0039_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0039_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0040_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0040_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0040_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0040_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0040" pos="-0.0175 -0.0303109 0.00303333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0040_free" type="free"/>
      <geom name="seg_0040_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0041" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0041_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0041_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0041_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0041_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0042" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0042_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0042_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0042_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0042_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_01" size="0.00375" rgba="0.95 0.226538 0.095 1"/>
          <body name="seg_0043" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0043_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0043_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0043_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0043_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0044_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0044_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0044_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0044_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0044" pos="0.0175 -0.0303109 0.00326667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0044_free" type="free"/>
      <geom name="seg_0044_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0045" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0045_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0045_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0045_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0045_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0046" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0046_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0046_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0046_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0046_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0047" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0047_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0047_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0047_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0047_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0048_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0048_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0048_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0048_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0048" pos="0.035 0 0.0035" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0048_free" type="free"/>
      <geom name="seg_0048_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0049" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0049_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0049_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0049_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0049_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0050" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0050_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0050_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0050_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0050_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0051" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0051_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0051_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0051_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0051_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0052_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0052_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0052_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0052_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0052" pos="0.0175 0.0303109 0.00373333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0052_free" type="free"/>
      <geom name="seg_0052_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0053" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0053_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0053_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0053_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0053_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0054" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0054_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0054_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0054_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0054_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0055" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0055_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0055_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0055_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0055_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0056_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0056_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0056_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0056_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0056" pos="-0.0175 0.0303109 0.00396667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0056_free" type="free"/>
      <geom name="seg_0056_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0057" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0057_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0057_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0057_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0057_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0058" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0058_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0058_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0058_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0058_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0059" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0059_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0059_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0059_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0059_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0060_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0060_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0060_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0060_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0060" pos="-0.035 0 0.0042" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0060_free" type="free"/>
      <geom name="seg_0060_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0061" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0061_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0061_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0061_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0061_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0062" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0062_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0062_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0062_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0062_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0063" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0063_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0063_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0063_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0063_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0064_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0064_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0064_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0064_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0064" pos="-0.0175 -0.0303109 0.00443333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0064_free" type="free"/>
      <geom name="seg_0064_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0065" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0065_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0065_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0065_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0065_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0066" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0066_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0066_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0066_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0066_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_02" size="0.00375" rgba="0.95 0.358077 0.095 1"/>
          <body name="seg_0067" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0067_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0067_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0067_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0067_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0068_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0068_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0068_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0068_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0068" pos="0.0175 -0.0303109 0.00466667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0068_free" type="free"/>
      <geom name="seg_0068_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0069" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0069_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0069_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0069_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0069_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0070" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0070_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0070_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0070_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0070_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0071" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0071_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0071_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0071_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0071_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0072_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0072_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0072_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0072_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0072" pos="0.035 0 0.0049" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0072_free" type="free"/>
      <geom name="seg_0072_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0073" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0073_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0073_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0073_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0073_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0074" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0074_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0074_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0074_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0074_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0075" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0075_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0075_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0075_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0075_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0076_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0076_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0076_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0076_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0076" pos="0.0175 0.0303109 0.00513333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0076_free" type="free"/>
      <geom name="seg_0076_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0077" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0077_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0077_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0077_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0077_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0078" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0078_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0078_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0078_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0078_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0079" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0079_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0079_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0079_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0079_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0080_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0080_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0080_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0080_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0080" pos="-0.0175 0.0303109 0.00536667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0080_free" type="free"/>
      <geom name="seg_0080_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0081" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0081_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0081_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0081_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0081_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0082" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0082_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0082_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0082_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0082_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0083" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0083_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0083_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0083_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0083_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0084_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0084_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0084_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0084_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0084" pos="-0.035 0 0.0056" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0084_free" type="free"/>
      <geom name="seg_0084_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0085" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0085_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0085_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0085_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0085_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0086" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0086_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0086_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0086_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0086_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0087" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0087_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0087_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0087_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0087_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0088_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0088_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0088_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0088_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0088" pos="-0.0175 -0.0303109 0.00583333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0088_free" type="free"/>
      <geom name="seg_0088_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0089" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0089_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0089_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0089_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0089_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0090" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0090_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0090_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0090_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0090_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_03" size="0.00375" rgba="0.95 0.489615 0.095 1"/>
          <body name="seg_0091" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0091_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0091_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0091_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0091_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0092_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0092_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0092_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0092_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0092" pos="0.0175 -0.0303109 0.00606667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0092_free" type="free"/>
      <geom name="seg_0092_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0093" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0093_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0093_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0093_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0093_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0094" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0094_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0094_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0094_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0094_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0095" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0095_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0095_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0095_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0095_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0096_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0096_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0096_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0096_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0096" pos="0.035 0 0.0063" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0096_free" type="free"/>
      <geom name="seg_0096_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0097" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0097_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0097_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0097_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0097_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0098" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0098_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0098_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0098_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0098_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0099" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0099_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0099_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0099_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0099_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0100_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0100_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0100_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0100_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0100" pos="0.0175 0.0303109 0.00653333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0100_free" type="free"/>
      <geom name="seg_0100_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0101" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0101_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0101_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0101_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0101_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0102" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0102_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0102_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0102_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0102_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0103" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0103_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0103_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0103_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0103_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0104_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0104_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0104_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0104_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0104" pos="-0.0175 0.0303109 0.00676667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0104_free" type="free"/>
      <geom name="seg_0104_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0105" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0105_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0105_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0105_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0105_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0106" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0106_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0106_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0106_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0106_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0107" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0107_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0107_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0107_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0107_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0108_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0108_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0108_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0108_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0108" pos="-0.035 0 0.007" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0108_free" type="free"/>
      <geom name="seg_0108_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0109" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0109_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0109_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0109_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0109_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0110" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0110_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0110_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0110_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0110_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0111" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0111_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0111_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0111_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0111_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0112_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0112_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0112_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0112_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0112" pos="-0.0175 -0.0303109 0.00723333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0112_free" type="free"/>
      <geom name="seg_0112_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0113" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0113_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0113_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0113_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0113_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0114" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0114_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0114_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0114_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0114_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_04" size="0.00375" rgba="0.95 0.621154 0.095 1"/>
          <body name="seg_0115" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0115_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0115_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0115_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0115_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0116_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0116_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0116_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0116_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0116" pos="0.0175 -0.0303109 0.00746667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0116_free" type="free"/>
      <geom name="seg_0116_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0117" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0117_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0117_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0117_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0117_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0118" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0118_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0118_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0118_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0118_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0119" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0119_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0119_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0119_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0119_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0120_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0120_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0120_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0120_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0120" pos="0.035 0 0.0077" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0120_free" type="free"/>
      <geom name="seg_0120_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0121" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0121_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0121_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0121_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0121_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0122" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0122_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0122_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0122_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0122_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0123" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0123_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0123_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0123_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0123_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0124_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0124_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0124_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0124_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0124" pos="0.0175 0.0303109 0.00793333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0124_free" type="free"/>
      <geom name="seg_0124_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0125" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0125_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0125_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0125_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0125_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0126" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0126_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0126_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0126_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0126_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0127" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0127_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0127_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0127_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0127_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0128_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0128_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0128_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0128_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0128" pos="-0.0175 0.0303109 0.00816667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0128_free" type="free"/>
      <geom name="seg_0128_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0129" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0129_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0129_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0129_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0129_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0130" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0130_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0130_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0130_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0130_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0131" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0131_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0131_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0131_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0131_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0132_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0132_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0132_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0132_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0132" pos="-0.035 0 0.0084" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0132_free" type="free"/>
      <geom name="seg_0132_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0133" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0133_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0133_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0133_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0133_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0134" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0134_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0134_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0134_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0134_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0135" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0135_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0135_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0135_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0135_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0136_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0136_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0136_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0136_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0136" pos="-0.0175 -0.0303109 0.00863333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0136_free" type="free"/>
      <geom name="seg_0136_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0137" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0137_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0137_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0137_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0137_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0138" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0138_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0138_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0138_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0138_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_05" size="0.00375" rgba="0.95 0.752692 0.095 1"/>
          <body name="seg_0139" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0139_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0139_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0139_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0139_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0140_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0140_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0140_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0140_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0140" pos="0.0175 -0.0303109 0.00886667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0140_free" type="free"/>
      <geom name="seg_0140_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0141" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0141_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0141_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0141_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0141_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0142" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0142_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0142_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0142_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0142_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0143" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0143_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0143_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0143_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0143_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0144_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0144_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0144_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0144_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0144" pos="0.035 0 0.0091" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0144_free" type="free"/>
      <geom name="seg_0144_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0145" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0145_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0145_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0145_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0145_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0146" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0146_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0146_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0146_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0146_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0147" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0147_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0147_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0147_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0147_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0148_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0148_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0148_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0148_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0148" pos="0.0175 0.0303109 0.00933333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0148_free" type="free"/>
      <geom name="seg_0148_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0149" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0149_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0149_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0149_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0149_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0150" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0150_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0150_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0150_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0150_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0151" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0151_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0151_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0151_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0151_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0152_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0152_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0152_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0152_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0152" pos="-0.0175 0.0303109 0.00956667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0152_free" type="free"/>
      <geom name="seg_0152_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0153" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0153_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0153_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0153_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0153_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0154" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0154_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0154_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0154_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0154_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0155" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0155_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0155_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0155_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0155_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0156_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0156_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0156_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0156_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0156" pos="-0.035 0 0.0098" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0156_free" type="free"/>
      <geom name="seg_0156_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0157" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0157_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0157_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0157_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0157_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0158" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0158_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0158_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0158_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0158_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0159" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0159_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0159_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0159_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0159_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0160_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0160_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0160_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0160_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0160" pos="-0.0175 -0.0303109 0.0100333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0160_free" type="free"/>
      <geom name="seg_0160_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0161" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0161_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0161_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0161_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0161_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0162" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0162_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0162_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0162_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0162_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_06" size="0.00375" rgba="0.95 0.884231 0.095 1"/>
          <body name="seg_0163" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0163_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0163_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0163_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0163_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0164_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0164_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0164_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0164_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0164" pos="0.0175 -0.0303109 0.0102667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0164_free" type="free"/>
      <geom name="seg_0164_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0165" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0165_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0165_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0165_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0165_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0166" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0166_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0166_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0166_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0166_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0167" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0167_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0167_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0167_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0167_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0168_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0168_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0168_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0168_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0168" pos="0.035 0 0.0105" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0168_free" type="free"/>
      <geom name="seg_0168_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0169" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0169_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0169_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0169_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0169_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0170" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0170_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0170_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0170_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0170_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0171" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0171_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0171_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0171_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0171_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0172_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0172_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0172_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0172_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0172" pos="0.0175 0.0303109 0.0107333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0172_free" type="free"/>
      <geom name="seg_0172_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0173" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0173_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0173_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0173_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0173_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0174" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0174_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0174_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0174_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0174_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0175" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0175_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0175_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0175_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0175_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0176_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0176_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0176_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0176_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0176" pos="-0.0175 0.0303109 0.0109667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0176_free" type="free"/>
      <geom name="seg_0176_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0177" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0177_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0177_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0177_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0177_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0178" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0178_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0178_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0178_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0178_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0179" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0179_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0179_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0179_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0179_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0180_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0180_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0180_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0180_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0180" pos="-0.035 0 0.0112" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0180_free" type="free"/>
      <geom name="seg_0180_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0181" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0181_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0181_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0181_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0181_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0182" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0182_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0182_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0182_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0182_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0183" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0183_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0183_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0183_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0183_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0184_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0184_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0184_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0184_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0184" pos="-0.0175 -0.0303109 0.0114333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0184_free" type="free"/>
      <geom name="seg_0184_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0185" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0185_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0185_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0185_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0185_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0186" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0186_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0186_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0186_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0186_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_07" size="0.00375" rgba="0.884231 0.95 0.095 1"/>
          <body name="seg_0187" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0187_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0187_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0187_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0187_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0188_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0188_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0188_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0188_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0188" pos="0.0175 -0.0303109 0.0116667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0188_free" type="free"/>
      <geom name="seg_0188_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0189" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0189_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0189_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0189_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0189_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0190" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0190_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0190_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0190_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0190_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0191" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0191_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0191_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0191_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0191_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0192_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0192_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0192_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0192_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0192" pos="0.035 0 0.0119" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0192_free" type="free"/>
      <geom name="seg_0192_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0193" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0193_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0193_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0193_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0193_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0194" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0194_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0194_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0194_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0194_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0195" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0195_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0195_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0195_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0195_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0196_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0196_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0196_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0196_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0196" pos="0.0175 0.0303109 0.0121333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0196_free" type="free"/>
      <geom name="seg_0196_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0197" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0197_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0197_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0197_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0197_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0198" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0198_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0198_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0198_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0198_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0199" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0199_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0199_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0199_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0199_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0200_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0200_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0200_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0200_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0200" pos="-0.0175 0.0303109 0.0123667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0200_free" type="free"/>
      <geom name="seg_0200_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0201" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0201_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0201_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0201_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0201_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0202" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0202_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0202_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0202_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0202_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0203" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0203_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0203_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0203_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0203_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0204_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0204_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0204_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0204_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0204" pos="-0.035 0 0.0126" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0204_free" type="free"/>
      <geom name="seg_0204_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0205" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0205_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0205_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0205_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0205_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0206" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0206_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0206_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0206_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0206_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0207" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0207_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0207_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0207_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0207_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0208_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0208_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0208_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0208_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0208" pos="-0.0175 -0.0303109 0.0128333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0208_free" type="free"/>
      <geom name="seg_0208_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0209" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0209_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0209_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0209_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0209_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0210" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0210_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0210_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0210_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0210_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_08" size="0.00375" rgba="0.752692 0.95 0.095 1"/>
          <body name="seg_0211" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0211_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0211_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0211_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0211_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0212_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0212_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0212_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0212_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0212" pos="0.0175 -0.0303109 0.0130667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0212_free" type="free"/>
      <geom name="seg_0212_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0213" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0213_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0213_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0213_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0213_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0214" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0214_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0214_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0214_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0214_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0215" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0215_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0215_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0215_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0215_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0216_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0216_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0216_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0216_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0216" pos="0.035 0 0.0133" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0216_free" type="free"/>
      <geom name="seg_0216_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0217" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0217_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0217_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0217_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0217_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0218" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0218_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0218_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0218_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0218_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0219" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0219_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0219_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0219_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0219_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0220_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0220_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0220_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0220_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0220" pos="0.0175 0.0303109 0.0135333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0220_free" type="free"/>
      <geom name="seg_0220_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0221" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0221_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0221_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0221_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0221_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0222" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0222_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0222_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0222_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0222_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0223" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0223_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0223_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0223_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0223_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0224_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0224_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0224_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0224_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0224" pos="-0.0175 0.0303109 0.0137667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0224_free" type="free"/>
      <geom name="seg_0224_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0225" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0225_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0225_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0225_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0225_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0226" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0226_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0226_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0226_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0226_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0227" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0227_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0227_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0227_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0227_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0228_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0228_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0228_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0228_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0228" pos="-0.035 0 0.014" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0228_free" type="free"/>
      <geom name="seg_0228_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0229" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0229_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0229_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0229_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0229_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0230" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0230_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0230_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0230_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0230_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0231" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0231_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0231_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0231_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0231_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0232_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0232_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0232_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0232_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0232" pos="-0.0175 -0.0303109 0.0142333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0232_free" type="free"/>
      <geom name="seg_0232_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0233" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0233_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0233_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0233_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0233_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0234" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0234_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0234_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0234_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0234_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_09" size="0.00375" rgba="0.621154 0.95 0.095 1"/>
          <body name="seg_0235" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0235_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0235_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0235_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0235_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0236_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0236_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0236_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0236_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0236" pos="0.0175 -0.0303109 0.0144667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0236_free" type="free"/>
      <geom name="seg_0236_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0237" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0237_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0237_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0237_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0237_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0238" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0238_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0238_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0238_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0238_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0239" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0239_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0239_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0239_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0239_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0240_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0240_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0240_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0240_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0240" pos="0.035 0 0.0147" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0240_free" type="free"/>
      <geom name="seg_0240_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0241" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0241_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0241_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0241_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0241_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0242" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0242_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0242_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0242_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0242_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0243" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0243_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0243_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0243_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0243_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0244_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0244_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0244_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0244_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0244" pos="0.0175 0.0303109 0.0149333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0244_free" type="free"/>
      <geom name="seg_0244_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0245" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0245_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0245_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0245_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0245_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0246" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0246_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0246_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0246_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0246_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0247" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0247_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0247_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0247_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0247_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0248_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0248_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0248_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0248_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0248" pos="-0.0175 0.0303109 0.0151667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0248_free" type="free"/>
      <geom name="seg_0248_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0249" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0249_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0249_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0249_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0249_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0250" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0250_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0250_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0250_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0250_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0251" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0251_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0251_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0251_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0251_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0252_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0252_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0252_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0252_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0252" pos="-0.035 0 0.0154" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0252_free" type="free"/>
      <geom name="seg_0252_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0253" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0253_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0253_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0253_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0253_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0254" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0254_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0254_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0254_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0254_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0255" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0255_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0255_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0255_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0255_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0256_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0256_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0256_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0256_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0256" pos="-0.0175 -0.0303109 0.0156333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0256_free" type="free"/>
      <geom name="seg_0256_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0257" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0257_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0257_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0257_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0257_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0258" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0258_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0258_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0258_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0258_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_10" size="0.00375" rgba="0.489615 0.95 0.095 1"/>
          <body name="seg_0259" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0259_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0259_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0259_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0259_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0260_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0260_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0260_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0260_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0260" pos="0.0175 -0.0303109 0.0158667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0260_free" type="free"/>
      <geom name="seg_0260_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0261" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0261_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0261_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0261_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0261_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0262" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0262_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0262_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0262_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0262_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0263" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0263_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0263_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0263_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0263_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0264_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0264_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0264_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0264_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0264" pos="0.035 0 0.0161" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0264_free" type="free"/>
      <geom name="seg_0264_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0265" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0265_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0265_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0265_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0265_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0266" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0266_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0266_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0266_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0266_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0267" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0267_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0267_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0267_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0267_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0268_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0268_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0268_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0268_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0268" pos="0.0175 0.0303109 0.0163333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0268_free" type="free"/>
      <geom name="seg_0268_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0269" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0269_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0269_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0269_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0269_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0270" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0270_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0270_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0270_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0270_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0271" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0271_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0271_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0271_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0271_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0272_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0272_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0272_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0272_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0272" pos="-0.0175 0.0303109 0.0165667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0272_free" type="free"/>
      <geom name="seg_0272_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0273" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0273_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0273_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0273_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0273_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0274" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0274_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0274_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0274_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0274_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0275" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0275_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0275_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0275_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0275_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0276_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0276_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0276_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0276_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0276" pos="-0.035 0 0.0168" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0276_free" type="free"/>
      <geom name="seg_0276_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0277" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0277_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0277_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0277_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0277_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0278" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0278_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0278_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0278_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0278_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0279" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0279_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0279_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0279_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0279_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0280_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0280_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0280_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0280_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0280" pos="-0.0175 -0.0303109 0.0170333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0280_free" type="free"/>
      <geom name="seg_0280_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0281" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0281_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0281_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0281_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0281_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0282" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0282_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0282_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0282_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0282_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_11" size="0.00375" rgba="0.358077 0.95 0.095 1"/>
          <body name="seg_0283" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0283_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0283_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0283_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0283_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0284_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0284_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0284_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0284_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0284" pos="0.0175 -0.0303109 0.0172667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0284_free" type="free"/>
      <geom name="seg_0284_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0285" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0285_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0285_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0285_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0285_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0286" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0286_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0286_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0286_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0286_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0287" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0287_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0287_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0287_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0287_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0288_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0288_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0288_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0288_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0288" pos="0.035 0 0.0175" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0288_free" type="free"/>
      <geom name="seg_0288_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0289" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0289_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0289_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0289_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0289_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0290" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0290_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0290_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0290_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0290_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0291" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0291_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0291_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0291_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0291_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0292_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0292_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0292_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0292_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0292" pos="0.0175 0.0303109 0.0177333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0292_free" type="free"/>
      <geom name="seg_0292_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0293" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0293_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0293_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0293_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0293_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0294" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0294_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0294_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0294_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0294_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0295" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0295_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0295_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0295_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0295_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0296_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0296_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0296_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0296_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0296" pos="-0.0175 0.0303109 0.0179667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0296_free" type="free"/>
      <geom name="seg_0296_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0297" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0297_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0297_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0297_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0297_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0298" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0298_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0298_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0298_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0298_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0299" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0299_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0299_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0299_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0299_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0300_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0300_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0300_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0300_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0300" pos="-0.035 0 0.0182" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0300_free" type="free"/>
      <geom name="seg_0300_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0301" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0301_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0301_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0301_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0301_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0302" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0302_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0302_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0302_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0302_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0303" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0303_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0303_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0303_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0303_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0304_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0304_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0304_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0304_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0304" pos="-0.0175 -0.0303109 0.0184333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0304_free" type="free"/>
      <geom name="seg_0304_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0305" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0305_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0305_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0305_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0305_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0306" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0306_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0306_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0306_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0306_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_12" size="0.00375" rgba="0.226538 0.95 0.095 1"/>
          <body name="seg_0307" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0307_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0307_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0307_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0307_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0308_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0308_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0308_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0308_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0308" pos="0.0175 -0.0303109 0.0186667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0308_free" type="free"/>
      <geom name="seg_0308_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0309" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0309_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0309_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0309_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0309_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0310" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0310_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0310_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0310_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0310_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0311" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0311_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0311_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0311_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0311_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0312_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0312_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0312_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0312_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0312" pos="0.035 0 0.0189" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0312_free" type="free"/>
      <geom name="seg_0312_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0313" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0313_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0313_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0313_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0313_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0314" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0314_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0314_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0314_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0314_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0315" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0315_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0315_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0315_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0315_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0316_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0316_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0316_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0316_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0316" pos="0.0175 0.0303109 0.0191333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0316_free" type="free"/>
      <geom name="seg_0316_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0317" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0317_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0317_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0317_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0317_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0318" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0318_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0318_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0318_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0318_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0319" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0319_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0319_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0319_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0319_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0320_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0320_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0320_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0320_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0320" pos="-0.0175 0.0303109 0.0193667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0320_free" type="free"/>
      <geom name="seg_0320_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0321" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0321_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0321_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0321_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0321_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0322" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0322_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0322_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0322_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0322_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0323" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0323_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0323_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0323_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0323_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0324_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0324_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0324_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0324_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0324" pos="-0.035 0 0.0196" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0324_free" type="free"/>
      <geom name="seg_0324_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0325" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0325_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0325_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0325_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0325_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0326" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0326_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0326_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0326_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0326_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0327" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0327_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0327_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0327_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0327_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0328_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0328_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0328_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0328_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0328" pos="-0.0175 -0.0303109 0.0198333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0328_free" type="free"/>
      <geom name="seg_0328_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0329" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0329_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0329_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0329_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0329_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0330" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0330_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0330_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0330_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0330_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_13" size="0.00375" rgba="0.095 0.95 0.095 1"/>
          <body name="seg_0331" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0331_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0331_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0331_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0331_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0332_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0332_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0332_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0332_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0332" pos="0.0175 -0.0303109 0.0200667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0332_free" type="free"/>
      <geom name="seg_0332_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0333" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0333_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0333_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0333_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0333_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0334" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0334_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0334_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0334_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0334_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0335" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0335_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0335_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0335_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0335_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0336_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0336_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0336_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0336_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0336" pos="0.035 0 0.0203" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0336_free" type="free"/>
      <geom name="seg_0336_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0337" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0337_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0337_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0337_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0337_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0338" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0338_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0338_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0338_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0338_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0339" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0339_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0339_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0339_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0339_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0340_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0340_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0340_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0340_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0340" pos="0.0175 0.0303109 0.0205333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0340_free" type="free"/>
      <geom name="seg_0340_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0341" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0341_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0341_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0341_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0341_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0342" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0342_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0342_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0342_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0342_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0343" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0343_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0343_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0343_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0343_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0344_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0344_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0344_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0344_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0344" pos="-0.0175 0.0303109 0.0207667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0344_free" type="free"/>
      <geom name="seg_0344_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0345" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0345_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0345_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0345_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0345_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0346" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0346_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0346_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0346_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0346_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0347" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0347_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0347_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0347_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0347_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0348_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0348_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0348_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0348_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0348" pos="-0.035 0 0.021" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0348_free" type="free"/>
      <geom name="seg_0348_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0349" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0349_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0349_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0349_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0349_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0350" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0350_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0350_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0350_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0350_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0351" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0351_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0351_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0351_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0351_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0352_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0352_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0352_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0352_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0352" pos="-0.0175 -0.0303109 0.0212333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0352_free" type="free"/>
      <geom name="seg_0352_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0353" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0353_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0353_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0353_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0353_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0354" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0354_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0354_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0354_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0354_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_14" size="0.00375" rgba="0.095 0.95 0.226538 1"/>
          <body name="seg_0355" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0355_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0355_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0355_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0355_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0356_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0356_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0356_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0356_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0356" pos="0.0175 -0.0303109 0.0214667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0356_free" type="free"/>
      <geom name="seg_0356_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0357" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0357_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0357_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0357_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0357_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0358" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0358_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0358_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0358_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0358_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0359" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0359_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0359_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0359_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0359_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0360_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0360_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0360_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0360_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0360" pos="0.035 0 0.0217" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0360_free" type="free"/>
      <geom name="seg_0360_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0361" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0361_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0361_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0361_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0361_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0362" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0362_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0362_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0362_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0362_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0363" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0363_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0363_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0363_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0363_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0364_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0364_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0364_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0364_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0364" pos="0.0175 0.0303109 0.0219333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0364_free" type="free"/>
      <geom name="seg_0364_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0365" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0365_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0365_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0365_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0365_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0366" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0366_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0366_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0366_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0366_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0367" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0367_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0367_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0367_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0367_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0368_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0368_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0368_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0368_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0368" pos="-0.0175 0.0303109 0.0221667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0368_free" type="free"/>
      <geom name="seg_0368_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0369" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0369_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0369_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0369_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0369_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0370" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0370_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0370_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0370_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0370_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0371" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0371_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0371_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0371_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0371_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0372_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0372_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0372_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0372_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0372" pos="-0.035 0 0.0224" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0372_free" type="free"/>
      <geom name="seg_0372_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0373" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0373_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0373_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0373_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0373_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0374" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0374_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0374_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0374_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0374_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0375" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0375_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0375_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0375_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0375_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0376_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0376_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0376_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0376_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0376" pos="-0.0175 -0.0303109 0.0226333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0376_free" type="free"/>
      <geom name="seg_0376_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0377" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0377_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0377_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0377_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0377_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0378" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0378_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0378_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0378_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0378_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_15" size="0.00375" rgba="0.095 0.95 0.358077 1"/>
          <body name="seg_0379" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0379_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0379_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0379_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0379_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0380_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0380_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0380_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0380_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0380" pos="0.0175 -0.0303109 0.0228667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0380_free" type="free"/>
      <geom name="seg_0380_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0381" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0381_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0381_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0381_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0381_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0382" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0382_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0382_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0382_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0382_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0383" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0383_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0383_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0383_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0383_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0384_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0384_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0384_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0384_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0384" pos="0.035 0 0.0231" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0384_free" type="free"/>
      <geom name="seg_0384_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0385" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0385_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0385_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0385_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0385_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0386" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0386_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0386_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0386_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0386_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0387" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0387_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0387_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0387_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0387_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0388_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0388_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0388_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0388_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0388" pos="0.0175 0.0303109 0.0233333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0388_free" type="free"/>
      <geom name="seg_0388_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0389" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0389_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0389_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0389_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0389_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0390" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0390_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0390_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0390_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0390_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0391" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0391_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0391_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0391_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0391_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0392_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0392_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0392_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0392_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0392" pos="-0.0175 0.0303109 0.0235667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0392_free" type="free"/>
      <geom name="seg_0392_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0393" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0393_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0393_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0393_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0393_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0394" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0394_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0394_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0394_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0394_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0395" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0395_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0395_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0395_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0395_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0396_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0396_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0396_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0396_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0396" pos="-0.035 0 0.0238" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0396_free" type="free"/>
      <geom name="seg_0396_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0397" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0397_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0397_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0397_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0397_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0398" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0398_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0398_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0398_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0398_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0399" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0399_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0399_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0399_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0399_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0400_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0400_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0400_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0400_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0400" pos="-0.0175 -0.0303109 0.0240333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0400_free" type="free"/>
      <geom name="seg_0400_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0401" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0401_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0401_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0401_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0401_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0402" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0402_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0402_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0402_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0402_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_16" size="0.00375" rgba="0.095 0.95 0.489615 1"/>
          <body name="seg_0403" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0403_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0403_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0403_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0403_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0404_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0404_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0404_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0404_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0404" pos="0.0175 -0.0303109 0.0242667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0404_free" type="free"/>
      <geom name="seg_0404_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0405" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0405_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0405_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0405_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0405_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0406" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0406_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0406_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0406_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0406_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0407" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0407_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0407_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0407_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0407_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0408_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0408_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0408_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0408_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0408" pos="0.035 0 0.0245" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0408_free" type="free"/>
      <geom name="seg_0408_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0409" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0409_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0409_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0409_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0409_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0410" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0410_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0410_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0410_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0410_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0411" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0411_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0411_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0411_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0411_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0412_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0412_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0412_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0412_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0412" pos="0.0175 0.0303109 0.0247333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0412_free" type="free"/>
      <geom name="seg_0412_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0413" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0413_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0413_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0413_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0413_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0414" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0414_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0414_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0414_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0414_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0415" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0415_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0415_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0415_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0415_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0416_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0416_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0416_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0416_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0416" pos="-0.0175 0.0303109 0.0249667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0416_free" type="free"/>
      <geom name="seg_0416_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0417" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0417_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0417_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0417_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0417_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0418" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0418_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0418_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0418_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0418_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0419" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0419_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0419_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0419_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0419_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0420_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0420_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0420_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0420_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0420" pos="-0.035 0 0.0252" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0420_free" type="free"/>
      <geom name="seg_0420_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0421" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0421_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0421_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0421_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0421_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0422" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0422_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0422_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0422_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0422_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0423" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0423_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0423_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0423_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0423_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0424_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0424_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0424_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0424_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0424" pos="-0.0175 -0.0303109 0.0254333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0424_free" type="free"/>
      <geom name="seg_0424_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0425" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0425_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0425_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0425_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0425_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0426" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0426_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0426_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0426_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0426_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_17" size="0.00375" rgba="0.095 0.95 0.621154 1"/>
          <body name="seg_0427" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0427_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0427_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0427_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0427_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0428_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0428_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0428_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0428_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0428" pos="0.0175 -0.0303109 0.0256667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0428_free" type="free"/>
      <geom name="seg_0428_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0429" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0429_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0429_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0429_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0429_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0430" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0430_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0430_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0430_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0430_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0431" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0431_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0431_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0431_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0431_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0432_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0432_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0432_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0432_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0432" pos="0.035 0 0.0259" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0432_free" type="free"/>
      <geom name="seg_0432_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0433" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0433_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0433_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0433_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0433_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0434" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0434_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0434_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0434_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0434_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0435" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0435_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0435_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0435_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0435_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0436_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0436_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0436_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0436_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0436" pos="0.0175 0.0303109 0.0261333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0436_free" type="free"/>
      <geom name="seg_0436_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0437" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0437_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0437_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0437_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0437_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0438" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0438_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0438_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0438_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0438_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0439" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0439_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0439_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0439_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0439_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0440_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0440_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0440_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0440_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0440" pos="-0.0175 0.0303109 0.0263667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0440_free" type="free"/>
      <geom name="seg_0440_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0441" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0441_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0441_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0441_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0441_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0442" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0442_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0442_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0442_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0442_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0443" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0443_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0443_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0443_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0443_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0444_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0444_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0444_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0444_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0444" pos="-0.035 0 0.0266" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0444_free" type="free"/>
      <geom name="seg_0444_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0445" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0445_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0445_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0445_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0445_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0446" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0446_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0446_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0446_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0446_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0447" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0447_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0447_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0447_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0447_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0448_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0448_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0448_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0448_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0448" pos="-0.0175 -0.0303109 0.0268333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0448_free" type="free"/>
      <geom name="seg_0448_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0449" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0449_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0449_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0449_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0449_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0450" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0450_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0450_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0450_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0450_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_18" size="0.00375" rgba="0.095 0.95 0.752692 1"/>
          <body name="seg_0451" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0451_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0451_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0451_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0451_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0452_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0452_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0452_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0452_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0452" pos="0.0175 -0.0303109 0.0270667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0452_free" type="free"/>
      <geom name="seg_0452_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0453" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0453_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0453_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0453_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0453_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0454" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0454_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0454_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0454_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0454_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0455" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0455_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0455_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0455_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0455_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0456_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0456_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0456_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0456_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0456" pos="0.035 0 0.0273" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0456_free" type="free"/>
      <geom name="seg_0456_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0457" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0457_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0457_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0457_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0457_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0458" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0458_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0458_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0458_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0458_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0459" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0459_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0459_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0459_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0459_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0460_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0460_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0460_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0460_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0460" pos="0.0175 0.0303109 0.0275333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0460_free" type="free"/>
      <geom name="seg_0460_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0461" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0461_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0461_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0461_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0461_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0462" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0462_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0462_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0462_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0462_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0463" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0463_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0463_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0463_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0463_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0464_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0464_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0464_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0464_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0464" pos="-0.0175 0.0303109 0.0277667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0464_free" type="free"/>
      <geom name="seg_0464_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0465" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0465_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0465_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0465_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0465_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0466" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0466_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0466_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0466_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0466_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0467" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0467_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0467_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0467_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0467_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0468_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0468_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0468_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0468_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0468" pos="-0.035 0 0.028" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0468_free" type="free"/>
      <geom name="seg_0468_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0469" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0469_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0469_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0469_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0469_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0470" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0470_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0470_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0470_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0470_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0471" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0471_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0471_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0471_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0471_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0472_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0472_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0472_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0472_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0472" pos="-0.0175 -0.0303109 0.0282333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0472_free" type="free"/>
      <geom name="seg_0472_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0473" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0473_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0473_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0473_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0473_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0474" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0474_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0474_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0474_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0474_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_19" size="0.00375" rgba="0.095 0.95 0.884231 1"/>
          <body name="seg_0475" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0475_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0475_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0475_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0475_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0476_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0476_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0476_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0476_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0476" pos="0.0175 -0.0303109 0.0284667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0476_free" type="free"/>
      <geom name="seg_0476_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0477" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0477_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0477_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0477_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0477_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0478" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0478_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0478_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0478_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0478_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0479" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0479_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0479_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0479_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0479_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0480_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0480_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0480_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0480_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0480" pos="0.035 0 0.0287" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0480_free" type="free"/>
      <geom name="seg_0480_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0481" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0481_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0481_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0481_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0481_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0482" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0482_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0482_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0482_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0482_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0483" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0483_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0483_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0483_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0483_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0484_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0484_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0484_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0484_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0484" pos="0.0175 0.0303109 0.0289333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0484_free" type="free"/>
      <geom name="seg_0484_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0485" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0485_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0485_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0485_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0485_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0486" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0486_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0486_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0486_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0486_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0487" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0487_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0487_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0487_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0487_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0488_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0488_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0488_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0488_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0488" pos="-0.0175 0.0303109 0.0291667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0488_free" type="free"/>
      <geom name="seg_0488_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0489" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0489_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0489_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0489_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0489_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0490" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0490_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0490_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0490_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0490_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0491" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0491_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0491_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0491_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0491_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0492_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0492_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0492_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0492_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0492" pos="-0.035 0 0.0294" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0492_free" type="free"/>
      <geom name="seg_0492_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0493" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0493_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0493_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0493_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0493_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0494" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0494_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0494_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0494_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0494_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0495" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0495_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0495_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0495_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0495_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0496_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0496_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0496_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0496_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0496" pos="-0.0175 -0.0303109 0.0296333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0496_free" type="free"/>
      <geom name="seg_0496_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0497" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0497_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0497_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0497_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0497_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0498" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0498_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0498_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0498_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0498_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_20" size="0.00375" rgba="0.095 0.884231 0.95 1"/>
          <body name="seg_0499" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0499_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0499_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0499_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0499_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0500_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0500_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0500_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0500_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0500" pos="0.0175 -0.0303109 0.0298667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0500_free" type="free"/>
      <geom name="seg_0500_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0501" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0501_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0501_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0501_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0501_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0502" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0502_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0502_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0502_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0502_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0503" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0503_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0503_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0503_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0503_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0504_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0504_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0504_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0504_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0504" pos="0.035 0 0.0301" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0504_free" type="free"/>
      <geom name="seg_0504_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0505" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0505_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0505_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0505_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0505_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0506" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0506_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0506_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0506_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0506_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0507" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0507_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0507_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0507_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0507_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0508_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0508_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0508_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0508_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0508" pos="0.0175 0.0303109 0.0303333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0508_free" type="free"/>
      <geom name="seg_0508_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0509" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0509_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0509_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0509_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0509_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0510" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0510_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0510_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0510_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0510_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0511" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0511_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0511_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0511_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0511_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0512_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0512_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0512_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0512_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0512" pos="-0.0175 0.0303109 0.0305667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0512_free" type="free"/>
      <geom name="seg_0512_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0513" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0513_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0513_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0513_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0513_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0514" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0514_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0514_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0514_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0514_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0515" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0515_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0515_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0515_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0515_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0516_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0516_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0516_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0516_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0516" pos="-0.035 0 0.0308" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0516_free" type="free"/>
      <geom name="seg_0516_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0517" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0517_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0517_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0517_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0517_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0518" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0518_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0518_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0518_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0518_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0519" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0519_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0519_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0519_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0519_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0520_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0520_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0520_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0520_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0520" pos="-0.0175 -0.0303109 0.0310333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0520_free" type="free"/>
      <geom name="seg_0520_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0521" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0521_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0521_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0521_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0521_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0522" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0522_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0522_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0522_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0522_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_21" size="0.00375" rgba="0.095 0.752692 0.95 1"/>
          <body name="seg_0523" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0523_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0523_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0523_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0523_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0524_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0524_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0524_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0524_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0524" pos="0.0175 -0.0303109 0.0312667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0524_free" type="free"/>
      <geom name="seg_0524_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0525" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0525_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0525_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0525_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0525_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0526" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0526_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0526_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0526_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0526_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0527" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0527_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0527_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0527_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0527_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0528_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0528_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0528_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0528_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0528" pos="0.035 0 0.0315" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0528_free" type="free"/>
      <geom name="seg_0528_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0529" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0529_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0529_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0529_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0529_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0530" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0530_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0530_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0530_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0530_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0531" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0531_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0531_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0531_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0531_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0532_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0532_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0532_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0532_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0532" pos="0.0175 0.0303109 0.0317333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0532_free" type="free"/>
      <geom name="seg_0532_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0533" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0533_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0533_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0533_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0533_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0534" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0534_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0534_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0534_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0534_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0535" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0535_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0535_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0535_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0535_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0536_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0536_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0536_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0536_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0536" pos="-0.0175 0.0303109 0.0319667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0536_free" type="free"/>
      <geom name="seg_0536_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0537" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0537_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0537_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0537_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0537_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0538" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0538_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0538_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0538_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0538_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0539" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0539_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0539_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0539_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0539_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0540_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0540_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0540_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0540_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0540" pos="-0.035 0 0.0322" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0540_free" type="free"/>
      <geom name="seg_0540_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0541" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0541_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0541_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0541_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0541_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0542" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0542_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0542_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0542_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0542_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0543" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0543_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0543_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0543_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0543_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0544_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0544_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0544_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0544_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0544" pos="-0.0175 -0.0303109 0.0324333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0544_free" type="free"/>
      <geom name="seg_0544_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0545" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0545_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0545_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0545_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0545_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0546" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0546_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0546_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0546_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0546_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_22" size="0.00375" rgba="0.095 0.621154 0.95 1"/>
          <body name="seg_0547" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0547_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0547_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0547_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0547_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0548_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0548_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0548_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0548_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0548" pos="0.0175 -0.0303109 0.0326667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0548_free" type="free"/>
      <geom name="seg_0548_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0549" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0549_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0549_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0549_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0549_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0550" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0550_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0550_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0550_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0550_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0551" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0551_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0551_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0551_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0551_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0552_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0552_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0552_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0552_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0552" pos="0.035 0 0.0329" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0552_free" type="free"/>
      <geom name="seg_0552_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0553" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0553_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0553_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0553_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0553_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0554" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0554_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0554_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0554_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0554_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0555" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0555_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0555_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0555_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0555_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0556_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0556_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0556_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0556_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0556" pos="0.0175 0.0303109 0.0331333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0556_free" type="free"/>
      <geom name="seg_0556_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0557" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0557_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0557_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0557_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0557_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0558" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0558_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0558_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0558_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0558_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0559" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0559_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0559_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0559_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0559_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0560_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0560_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0560_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0560_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0560" pos="-0.0175 0.0303109 0.0333667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0560_free" type="free"/>
      <geom name="seg_0560_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0561" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0561_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0561_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0561_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0561_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0562" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0562_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0562_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0562_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0562_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0563" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0563_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0563_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0563_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0563_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0564_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0564_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0564_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0564_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0564" pos="-0.035 0 0.0336" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0564_free" type="free"/>
      <geom name="seg_0564_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0565" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0565_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0565_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0565_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0565_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0566" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0566_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0566_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0566_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0566_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0567" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0567_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0567_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0567_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0567_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0568_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0568_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0568_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0568_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0568" pos="-0.0175 -0.0303109 0.0338333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0568_free" type="free"/>
      <geom name="seg_0568_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0569" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0569_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0569_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0569_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0569_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0570" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0570_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0570_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0570_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0570_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_23" size="0.00375" rgba="0.095 0.489615 0.95 1"/>
          <body name="seg_0571" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0571_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0571_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0571_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0571_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0572_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0572_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0572_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0572_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0572" pos="0.0175 -0.0303109 0.0340667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0572_free" type="free"/>
      <geom name="seg_0572_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0573" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0573_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0573_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0573_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0573_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0574" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0574_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0574_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0574_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0574_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0575" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0575_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0575_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0575_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0575_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0576_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0576_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0576_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0576_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0576" pos="0.035 0 0.0343" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0576_free" type="free"/>
      <geom name="seg_0576_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0577" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0577_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0577_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0577_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0577_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0578" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0578_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0578_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0578_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0578_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0579" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0579_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0579_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0579_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0579_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0580_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0580_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0580_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0580_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0580" pos="0.0175 0.0303109 0.0345333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0580_free" type="free"/>
      <geom name="seg_0580_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0581" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0581_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0581_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0581_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0581_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0582" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0582_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0582_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0582_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0582_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0583" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0583_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0583_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0583_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0583_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0584_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0584_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0584_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0584_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0584" pos="-0.0175 0.0303109 0.0347667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0584_free" type="free"/>
      <geom name="seg_0584_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0585" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0585_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0585_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0585_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0585_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0586" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0586_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0586_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0586_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0586_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0587" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0587_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0587_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0587_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0587_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0588_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0588_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0588_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0588_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0588" pos="-0.035 0 0.035" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0588_free" type="free"/>
      <geom name="seg_0588_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0589" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0589_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0589_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0589_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0589_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0590" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0590_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0590_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0590_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0590_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0591" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0591_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0591_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0591_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0591_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0592_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0592_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0592_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0592_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0592" pos="-0.0175 -0.0303109 0.0352333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0592_free" type="free"/>
      <geom name="seg_0592_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0593" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0593_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0593_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0593_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0593_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0594" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0594_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0594_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0594_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0594_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_24" size="0.00375" rgba="0.095 0.358077 0.95 1"/>
          <body name="seg_0595" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0595_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0595_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0595_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0595_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0596_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0596_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0596_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0596_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0596" pos="0.0175 -0.0303109 0.0354667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0596_free" type="free"/>
      <geom name="seg_0596_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0597" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0597_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0597_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0597_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0597_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0598" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0598_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0598_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0598_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0598_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0599" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0599_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0599_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0599_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0599_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0600_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0600_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0600_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0600_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0600" pos="0.035 0 0.0357" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0600_free" type="free"/>
      <geom name="seg_0600_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0601" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0601_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0601_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0601_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0601_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0602" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0602_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0602_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0602_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0602_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0603" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0603_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0603_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0603_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0603_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0604_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0604_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0604_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0604_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0604" pos="0.0175 0.0303109 0.0359333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0604_free" type="free"/>
      <geom name="seg_0604_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0605" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0605_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0605_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0605_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0605_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0606" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0606_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0606_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0606_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0606_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0607" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0607_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0607_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0607_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0607_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0608_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0608_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0608_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0608_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0608" pos="-0.0175 0.0303109 0.0361667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0608_free" type="free"/>
      <geom name="seg_0608_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0609" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0609_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0609_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0609_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0609_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0610" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0610_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0610_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0610_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0610_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0611" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0611_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0611_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0611_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0611_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0612_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0612_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0612_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0612_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0612" pos="-0.035 0 0.0364" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0612_free" type="free"/>
      <geom name="seg_0612_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0613" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0613_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0613_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0613_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0613_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0614" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0614_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0614_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0614_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0614_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0615" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0615_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0615_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0615_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0615_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0616_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0616_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0616_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0616_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0616" pos="-0.0175 -0.0303109 0.0366333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0616_free" type="free"/>
      <geom name="seg_0616_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0617" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0617_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0617_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0617_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0617_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0618" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0618_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0618_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0618_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0618_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_25" size="0.00375" rgba="0.095 0.226538 0.95 1"/>
          <body name="seg_0619" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0619_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0619_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0619_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0619_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0620_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0620_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0620_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0620_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0620" pos="0.0175 -0.0303109 0.0368667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0620_free" type="free"/>
      <geom name="seg_0620_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0621" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0621_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0621_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0621_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0621_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0622" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0622_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0622_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0622_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0622_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0623" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0623_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0623_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0623_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0623_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0624_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0624_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0624_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0624_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0624" pos="0.035 0 0.0371" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0624_free" type="free"/>
      <geom name="seg_0624_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0625" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0625_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0625_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0625_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0625_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0626" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0626_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0626_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0626_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0626_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0627" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0627_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0627_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0627_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0627_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0628_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0628_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0628_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0628_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0628" pos="0.0175 0.0303109 0.0373333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0628_free" type="free"/>
      <geom name="seg_0628_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0629" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0629_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0629_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0629_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0629_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0630" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0630_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0630_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0630_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0630_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0631" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0631_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0631_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0631_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0631_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0632_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0632_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0632_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0632_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0632" pos="-0.0175 0.0303109 0.0375667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0632_free" type="free"/>
      <geom name="seg_0632_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0633" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0633_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0633_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0633_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0633_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0634" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0634_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0634_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0634_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0634_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0635" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0635_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0635_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0635_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0635_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0636_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0636_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0636_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0636_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0636" pos="-0.035 0 0.0378" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0636_free" type="free"/>
      <geom name="seg_0636_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0637" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0637_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0637_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0637_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0637_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0638" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0638_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0638_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0638_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0638_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0639" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0639_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0639_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0639_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0639_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0640_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0640_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0640_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0640_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0640" pos="-0.0175 -0.0303109 0.0380333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0640_free" type="free"/>
      <geom name="seg_0640_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0641" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0641_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0641_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0641_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0641_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0642" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0642_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0642_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0642_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0642_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_26" size="0.00375" rgba="0.095 0.095 0.95 1"/>
          <body name="seg_0643" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0643_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0643_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0643_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0643_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0644_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0644_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0644_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0644_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0644" pos="0.0175 -0.0303109 0.0382667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0644_free" type="free"/>
      <geom name="seg_0644_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0645" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0645_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0645_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0645_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0645_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0646" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0646_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0646_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0646_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0646_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0647" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0647_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0647_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0647_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0647_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0648_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0648_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0648_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0648_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0648" pos="0.035 0 0.0385" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0648_free" type="free"/>
      <geom name="seg_0648_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0649" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0649_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0649_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0649_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0649_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0650" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0650_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0650_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0650_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0650_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0651" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0651_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0651_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0651_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0651_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0652_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0652_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0652_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0652_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0652" pos="0.0175 0.0303109 0.0387333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0652_free" type="free"/>
      <geom name="seg_0652_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0653" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0653_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0653_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0653_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0653_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0654" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0654_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0654_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0654_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0654_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0655" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0655_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0655_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0655_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0655_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0656_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0656_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0656_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0656_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0656" pos="-0.0175 0.0303109 0.0389667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0656_free" type="free"/>
      <geom name="seg_0656_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0657" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0657_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0657_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0657_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0657_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0658" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0658_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0658_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0658_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0658_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0659" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0659_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0659_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0659_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0659_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0660_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0660_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0660_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0660_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0660" pos="-0.035 0 0.0392" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0660_free" type="free"/>
      <geom name="seg_0660_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0661" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0661_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0661_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0661_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0661_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0662" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0662_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0662_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0662_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0662_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0663" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0663_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0663_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0663_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0663_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0664_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0664_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0664_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0664_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0664" pos="-0.0175 -0.0303109 0.0394333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0664_free" type="free"/>
      <geom name="seg_0664_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0665" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0665_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0665_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0665_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0665_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0666" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0666_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0666_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0666_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0666_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_27" size="0.00375" rgba="0.226538 0.095 0.95 1"/>
          <body name="seg_0667" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0667_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0667_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0667_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0667_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0668_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0668_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0668_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0668_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0668" pos="0.0175 -0.0303109 0.0396667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0668_free" type="free"/>
      <geom name="seg_0668_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0669" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0669_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0669_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0669_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0669_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0670" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0670_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0670_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0670_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0670_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0671" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0671_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0671_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0671_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0671_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0672_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0672_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0672_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0672_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0672" pos="0.035 0 0.0399" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0672_free" type="free"/>
      <geom name="seg_0672_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0673" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0673_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0673_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0673_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0673_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0674" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0674_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0674_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0674_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0674_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0675" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0675_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0675_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0675_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0675_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0676_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0676_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0676_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0676_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0676" pos="0.0175 0.0303109 0.0401333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0676_free" type="free"/>
      <geom name="seg_0676_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0677" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0677_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0677_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0677_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0677_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0678" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0678_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0678_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0678_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0678_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0679" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0679_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0679_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0679_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0679_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0680_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0680_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0680_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0680_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0680" pos="-0.0175 0.0303109 0.0403667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0680_free" type="free"/>
      <geom name="seg_0680_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0681" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0681_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0681_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0681_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0681_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0682" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0682_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0682_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0682_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0682_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0683" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0683_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0683_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0683_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0683_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0684_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0684_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0684_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0684_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0684" pos="-0.035 0 0.0406" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0684_free" type="free"/>
      <geom name="seg_0684_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0685" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0685_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0685_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0685_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0685_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0686" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0686_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0686_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0686_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0686_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0687" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0687_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0687_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0687_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0687_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0688_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0688_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0688_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0688_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0688" pos="-0.0175 -0.0303109 0.0408333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0688_free" type="free"/>
      <geom name="seg_0688_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0689" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0689_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0689_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0689_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0689_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0690" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0690_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0690_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0690_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0690_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_28" size="0.00375" rgba="0.358077 0.095 0.95 1"/>
          <body name="seg_0691" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0691_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0691_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0691_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0691_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0692_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0692_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0692_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0692_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0692" pos="0.0175 -0.0303109 0.0410667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0692_free" type="free"/>
      <geom name="seg_0692_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0693" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0693_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0693_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0693_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0693_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0694" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0694_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0694_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0694_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0694_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0695" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0695_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0695_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0695_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0695_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0696_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0696_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0696_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0696_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0696" pos="0.035 0 0.0413" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0696_free" type="free"/>
      <geom name="seg_0696_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0697" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0697_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0697_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0697_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0697_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0698" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0698_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0698_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0698_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0698_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0699" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0699_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0699_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0699_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0699_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0700_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0700_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0700_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0700_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0700" pos="0.0175 0.0303109 0.0415333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0700_free" type="free"/>
      <geom name="seg_0700_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0701" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0701_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0701_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0701_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0701_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0702" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0702_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0702_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0702_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0702_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0703" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0703_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0703_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0703_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0703_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0704_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0704_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0704_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0704_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0704" pos="-0.0175 0.0303109 0.0417667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0704_free" type="free"/>
      <geom name="seg_0704_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0705" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0705_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0705_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0705_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0705_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0706" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0706_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0706_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0706_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0706_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0707" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0707_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0707_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0707_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0707_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0708_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0708_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0708_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0708_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0708" pos="-0.035 0 0.042" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0708_free" type="free"/>
      <geom name="seg_0708_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0709" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0709_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0709_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0709_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0709_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0710" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0710_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0710_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0710_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0710_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0711" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0711_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0711_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0711_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0711_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0712_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0712_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0712_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0712_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0712" pos="-0.0175 -0.0303109 0.0422333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0712_free" type="free"/>
      <geom name="seg_0712_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0713" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0713_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0713_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0713_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0713_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0714" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0714_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0714_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0714_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0714_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_29" size="0.00375" rgba="0.489615 0.095 0.95 1"/>
          <body name="seg_0715" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0715_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0715_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0715_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0715_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0716_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0716_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0716_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0716_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0716" pos="0.0175 -0.0303109 0.0424667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0716_free" type="free"/>
      <geom name="seg_0716_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0717" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0717_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0717_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0717_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0717_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0718" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0718_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0718_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0718_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0718_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0719" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0719_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0719_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0719_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0719_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0720_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0720_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0720_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0720_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0720" pos="0.035 0 0.0427" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0720_free" type="free"/>
      <geom name="seg_0720_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0721" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0721_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0721_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0721_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0721_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0722" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0722_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0722_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0722_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0722_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0723" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0723_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0723_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0723_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0723_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0724_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0724_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0724_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0724_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0724" pos="0.0175 0.0303109 0.0429333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0724_free" type="free"/>
      <geom name="seg_0724_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0725" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0725_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0725_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0725_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0725_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0726" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0726_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0726_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0726_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0726_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0727" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0727_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0727_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0727_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0727_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0728_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0728_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0728_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0728_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0728" pos="-0.0175 0.0303109 0.0431667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0728_free" type="free"/>
      <geom name="seg_0728_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0729" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0729_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0729_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0729_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0729_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0730" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0730_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0730_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0730_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0730_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0731" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0731_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0731_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0731_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0731_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0732_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0732_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0732_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0732_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0732" pos="-0.035 0 0.0434" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0732_free" type="free"/>
      <geom name="seg_0732_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0733" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0733_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0733_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0733_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0733_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0734" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0734_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0734_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0734_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0734_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0735" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0735_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0735_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0735_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0735_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0736_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0736_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0736_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0736_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0736" pos="-0.0175 -0.0303109 0.0436333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0736_free" type="free"/>
      <geom name="seg_0736_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0737" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0737_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0737_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0737_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0737_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0738" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0738_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0738_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0738_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0738_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_30" size="0.00375" rgba="0.621154 0.095 0.95 1"/>
          <body name="seg_0739" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0739_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0739_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0739_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0739_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0740_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0740_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0740_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0740_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0740" pos="0.0175 -0.0303109 0.0438667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0740_free" type="free"/>
      <geom name="seg_0740_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0741" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0741_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0741_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0741_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0741_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0742" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0742_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0742_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0742_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0742_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0743" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0743_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0743_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0743_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0743_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0744_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0744_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0744_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0744_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0744" pos="0.035 0 0.0441" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0744_free" type="free"/>
      <geom name="seg_0744_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0745" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0745_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0745_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0745_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0745_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0746" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0746_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0746_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0746_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0746_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0747" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0747_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0747_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0747_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0747_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0748_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0748_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0748_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0748_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0748" pos="0.0175 0.0303109 0.0443333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0748_free" type="free"/>
      <geom name="seg_0748_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0749" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0749_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0749_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0749_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0749_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0750" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0750_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0750_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0750_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0750_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0751" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0751_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0751_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0751_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0751_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0752_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0752_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0752_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0752_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0752" pos="-0.0175 0.0303109 0.0445667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0752_free" type="free"/>
      <geom name="seg_0752_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0753" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0753_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0753_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0753_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0753_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0754" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0754_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0754_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0754_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0754_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0755" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0755_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0755_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0755_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0755_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0756_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0756_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0756_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0756_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0756" pos="-0.035 0 0.0448" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0756_free" type="free"/>
      <geom name="seg_0756_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0757" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0757_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0757_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0757_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0757_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0758" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0758_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0758_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0758_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0758_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0759" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0759_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0759_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0759_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0759_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0760_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0760_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0760_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0760_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0760" pos="-0.0175 -0.0303109 0.0450333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0760_free" type="free"/>
      <geom name="seg_0760_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0761" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0761_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0761_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0761_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0761_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0762" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0762_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0762_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0762_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0762_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_31" size="0.00375" rgba="0.752692 0.095 0.95 1"/>
          <body name="seg_0763" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0763_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0763_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0763_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0763_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0764_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0764_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0764_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0764_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0764" pos="0.0175 -0.0303109 0.0452667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0764_free" type="free"/>
      <geom name="seg_0764_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0765" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0765_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0765_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0765_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0765_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0766" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0766_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0766_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0766_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0766_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0767" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0767_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0767_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0767_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0767_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0768_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0768_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0768_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0768_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0768" pos="0.035 0 0.0455" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0768_free" type="free"/>
      <geom name="seg_0768_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0769" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0769_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0769_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0769_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0769_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0770" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0770_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0770_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0770_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0770_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0771" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0771_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0771_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0771_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0771_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0772_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0772_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0772_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0772_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0772" pos="0.0175 0.0303109 0.0457333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0772_free" type="free"/>
      <geom name="seg_0772_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0773" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0773_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0773_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0773_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0773_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0774" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0774_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0774_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0774_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0774_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0775" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0775_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0775_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0775_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0775_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0776_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0776_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0776_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0776_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0776" pos="-0.0175 0.0303109 0.0459667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0776_free" type="free"/>
      <geom name="seg_0776_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0777" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0777_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0777_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0777_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0777_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0778" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0778_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0778_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0778_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0778_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0779" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0779_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0779_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0779_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0779_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0780_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0780_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0780_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0780_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0780" pos="-0.035 0 0.0462" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0780_free" type="free"/>
      <geom name="seg_0780_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0781" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0781_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0781_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0781_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0781_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0782" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0782_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0782_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0782_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0782_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0783" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0783_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0783_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0783_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0783_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0784_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0784_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0784_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0784_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0784" pos="-0.0175 -0.0303109 0.0464333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0784_free" type="free"/>
      <geom name="seg_0784_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0785" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0785_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0785_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0785_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0785_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0786" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0786_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0786_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0786_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0786_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_32" size="0.00375" rgba="0.884231 0.095 0.95 1"/>
          <body name="seg_0787" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0787_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0787_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0787_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0787_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0788_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0788_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0788_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0788_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0788" pos="0.0175 -0.0303109 0.0466667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0788_free" type="free"/>
      <geom name="seg_0788_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0789" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0789_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0789_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0789_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0789_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0790" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0790_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0790_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0790_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0790_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0791" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0791_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0791_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0791_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0791_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0792_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0792_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0792_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0792_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0792" pos="0.035 0 0.0469" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0792_free" type="free"/>
      <geom name="seg_0792_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0793" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0793_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0793_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0793_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0793_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0794" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0794_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0794_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0794_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0794_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0795" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0795_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0795_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0795_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0795_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0796_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0796_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0796_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0796_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0796" pos="0.0175 0.0303109 0.0471333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0796_free" type="free"/>
      <geom name="seg_0796_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0797" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0797_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0797_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0797_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0797_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0798" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0798_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0798_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0798_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0798_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0799" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0799_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0799_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0799_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0799_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0800_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0800_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0800_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0800_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0800" pos="-0.0175 0.0303109 0.0473667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0800_free" type="free"/>
      <geom name="seg_0800_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0801" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0801_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0801_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0801_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0801_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0802" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0802_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0802_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0802_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0802_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0803" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0803_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0803_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0803_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0803_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0804_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0804_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0804_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0804_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0804" pos="-0.035 0 0.0476" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0804_free" type="free"/>
      <geom name="seg_0804_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0805" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0805_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0805_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0805_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0805_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0806" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0806_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0806_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0806_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0806_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0807" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0807_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0807_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0807_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0807_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0808_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0808_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0808_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0808_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0808" pos="-0.0175 -0.0303109 0.0478333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0808_free" type="free"/>
      <geom name="seg_0808_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0809" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0809_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0809_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0809_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0809_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0810" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0810_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0810_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0810_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0810_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_33" size="0.00375" rgba="0.95 0.095 0.884231 1"/>
          <body name="seg_0811" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0811_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0811_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0811_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0811_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0812_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0812_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0812_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0812_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0812" pos="0.0175 -0.0303109 0.0480667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0812_free" type="free"/>
      <geom name="seg_0812_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0813" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0813_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0813_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0813_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0813_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0814" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0814_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0814_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0814_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0814_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0815" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0815_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0815_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0815_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0815_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0816_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0816_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0816_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0816_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0816" pos="0.035 0 0.0483" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0816_free" type="free"/>
      <geom name="seg_0816_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0817" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0817_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0817_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0817_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0817_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0818" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0818_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0818_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0818_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0818_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0819" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0819_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0819_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0819_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0819_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0820_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0820_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0820_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0820_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0820" pos="0.0175 0.0303109 0.0485333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0820_free" type="free"/>
      <geom name="seg_0820_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0821" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0821_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0821_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0821_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0821_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0822" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0822_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0822_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0822_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0822_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0823" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0823_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0823_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0823_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0823_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0824_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0824_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0824_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0824_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0824" pos="-0.0175 0.0303109 0.0487667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0824_free" type="free"/>
      <geom name="seg_0824_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0825" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0825_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0825_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0825_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0825_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0826" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0826_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0826_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0826_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0826_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0827" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0827_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0827_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0827_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0827_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0828_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0828_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0828_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0828_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0828" pos="-0.035 0 0.049" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0828_free" type="free"/>
      <geom name="seg_0828_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0829" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0829_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0829_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0829_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0829_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0830" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0830_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0830_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0830_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0830_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0831" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0831_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0831_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0831_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0831_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0832_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0832_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0832_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0832_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0832" pos="-0.0175 -0.0303109 0.0492333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0832_free" type="free"/>
      <geom name="seg_0832_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0833" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0833_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0833_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0833_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0833_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0834" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0834_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0834_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0834_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0834_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_34" size="0.00375" rgba="0.95 0.095 0.752692 1"/>
          <body name="seg_0835" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0835_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0835_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0835_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0835_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0836_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0836_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0836_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0836_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0836" pos="0.0175 -0.0303109 0.0494667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0836_free" type="free"/>
      <geom name="seg_0836_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0837" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0837_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0837_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0837_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0837_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0838" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0838_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0838_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0838_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0838_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0839" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0839_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0839_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0839_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0839_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0840_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0840_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0840_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0840_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0840" pos="0.035 0 0.0497" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0840_free" type="free"/>
      <geom name="seg_0840_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0841" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0841_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0841_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0841_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0841_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0842" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0842_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0842_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0842_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0842_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0843" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0843_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0843_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0843_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0843_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0844_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0844_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0844_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0844_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0844" pos="0.0175 0.0303109 0.0499333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0844_free" type="free"/>
      <geom name="seg_0844_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0845" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0845_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0845_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0845_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0845_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0846" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0846_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0846_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0846_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0846_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0847" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0847_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0847_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0847_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0847_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0848_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0848_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0848_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0848_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0848" pos="-0.0175 0.0303109 0.0501667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0848_free" type="free"/>
      <geom name="seg_0848_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0849" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0849_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0849_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0849_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0849_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0850" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0850_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0850_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0850_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0850_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0851" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0851_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0851_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0851_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0851_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0852_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0852_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0852_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0852_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0852" pos="-0.035 0 0.0504" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0852_free" type="free"/>
      <geom name="seg_0852_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0853" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0853_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0853_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0853_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0853_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0854" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0854_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0854_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0854_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0854_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0855" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0855_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0855_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0855_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0855_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0856_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0856_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0856_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0856_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0856" pos="-0.0175 -0.0303109 0.0506333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0856_free" type="free"/>
      <geom name="seg_0856_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0857" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0857_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0857_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0857_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0857_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0858" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0858_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0858_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0858_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0858_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_35" size="0.00375" rgba="0.95 0.095 0.621154 1"/>
          <body name="seg_0859" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0859_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0859_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0859_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0859_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0860_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0860_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0860_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0860_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0860" pos="0.0175 -0.0303109 0.0508667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0860_free" type="free"/>
      <geom name="seg_0860_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0861" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0861_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0861_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0861_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0861_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0862" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0862_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0862_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0862_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0862_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0863" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0863_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0863_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0863_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0863_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0864_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0864_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0864_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0864_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0864" pos="0.035 0 0.0511" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0864_free" type="free"/>
      <geom name="seg_0864_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0865" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0865_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0865_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0865_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0865_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0866" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0866_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0866_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0866_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0866_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0867" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0867_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0867_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0867_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0867_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0868_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0868_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0868_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0868_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0868" pos="0.0175 0.0303109 0.0513333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0868_free" type="free"/>
      <geom name="seg_0868_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0869" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0869_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0869_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0869_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0869_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0870" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0870_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0870_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0870_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0870_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0871" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0871_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0871_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0871_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0871_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0872_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0872_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0872_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0872_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0872" pos="-0.0175 0.0303109 0.0515667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0872_free" type="free"/>
      <geom name="seg_0872_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0873" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0873_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0873_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0873_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0873_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0874" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0874_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0874_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0874_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0874_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0875" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0875_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0875_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0875_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0875_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0876_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0876_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0876_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0876_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0876" pos="-0.035 0 0.0518" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0876_free" type="free"/>
      <geom name="seg_0876_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0877" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0877_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0877_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0877_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0877_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0878" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0878_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0878_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0878_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0878_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0879" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0879_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0879_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0879_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0879_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0880_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0880_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0880_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0880_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0880" pos="-0.0175 -0.0303109 0.0520333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0880_free" type="free"/>
      <geom name="seg_0880_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0881" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0881_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0881_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0881_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0881_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0882" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0882_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0882_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0882_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0882_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_36" size="0.00375" rgba="0.95 0.095 0.489615 1"/>
          <body name="seg_0883" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0883_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0883_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0883_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0883_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0884_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0884_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0884_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0884_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0884" pos="0.0175 -0.0303109 0.0522667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0884_free" type="free"/>
      <geom name="seg_0884_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0885" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0885_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0885_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0885_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0885_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0886" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0886_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0886_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0886_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0886_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0887" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0887_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0887_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0887_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0887_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0888_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0888_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0888_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0888_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0888" pos="0.035 0 0.0525" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0888_free" type="free"/>
      <geom name="seg_0888_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0889" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0889_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0889_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0889_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0889_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0890" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0890_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0890_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0890_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0890_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0891" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0891_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0891_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0891_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0891_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0892_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0892_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0892_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0892_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0892" pos="0.0175 0.0303109 0.0527333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0892_free" type="free"/>
      <geom name="seg_0892_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0893" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0893_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0893_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0893_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0893_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0894" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0894_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0894_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0894_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0894_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0895" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0895_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0895_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0895_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0895_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0896_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0896_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0896_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0896_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0896" pos="-0.0175 0.0303109 0.0529667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0896_free" type="free"/>
      <geom name="seg_0896_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0897" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0897_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0897_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0897_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0897_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0898" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0898_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0898_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0898_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0898_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0899" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0899_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0899_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0899_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0899_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0900_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0900_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0900_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0900_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0900" pos="-0.035 0 0.0532" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0900_free" type="free"/>
      <geom name="seg_0900_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0901" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0901_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0901_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0901_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0901_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0902" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0902_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0902_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0902_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0902_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0903" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0903_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0903_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0903_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0903_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0904_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0904_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0904_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0904_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0904" pos="-0.0175 -0.0303109 0.0534333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0904_free" type="free"/>
      <geom name="seg_0904_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0905" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0905_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0905_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0905_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0905_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0906" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0906_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0906_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0906_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0906_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_37" size="0.00375" rgba="0.95 0.095 0.358077 1"/>
          <body name="seg_0907" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0907_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0907_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0907_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0907_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0908_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0908_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0908_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0908_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0908" pos="0.0175 -0.0303109 0.0536667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0908_free" type="free"/>
      <geom name="seg_0908_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0909" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0909_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0909_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0909_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0909_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0910" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0910_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0910_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0910_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0910_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0911" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0911_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0911_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0911_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0911_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0912_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0912_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0912_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0912_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0912" pos="0.035 0 0.0539" quat="0.659342 0.00239999 -0.00210474 0.751836">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0912_free" type="free"/>
      <geom name="seg_0912_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0913" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0913_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0913_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0913_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0913_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0914" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0914_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0914_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0914_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0914_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0915" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0915_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0915_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0915_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0915_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0916_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0916_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0916_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0916_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0916" pos="0.0175 0.0303109 0.0541333" quat="0.195089 0.00313082 -0.000622759 0.98078">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0916_free" type="free"/>
      <geom name="seg_0916_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0917" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0917_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0917_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0917_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0917_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0918" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0918_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0918_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0918_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0918_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0919" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0919_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0919_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0919_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0919_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0920_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0920_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0920_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0920_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0920" pos="-0.0175 0.0303109 0.0543667" quat="-0.321438 0.00302275 0.00102609 0.946925">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0920_free" type="free"/>
      <geom name="seg_0920_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0921" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0921_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0921_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0921_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0921_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0922" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0922_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0922_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0922_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0922_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0923" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0923_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0923_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0923_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0923_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0924_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0924_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0924_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0924_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0924" pos="-0.035 0 0.0546" quat="0.751836 -0.00210474 -0.00239999 -0.659342">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0924_free" type="free"/>
      <geom name="seg_0924_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0925" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0925_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0925_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0925_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0925_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0926" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0926_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0926_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0926_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0926_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0927" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0927_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0927_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0927_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0927_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0928_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0928_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0928_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0928_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0928" pos="-0.0175 -0.0303109 0.0548333" quat="0.98078 -0.000622759 -0.00313082 -0.195089">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0928_free" type="free"/>
      <geom name="seg_0928_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0929" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0929_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0929_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0929_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0929_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0930" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0930_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0930_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0930_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0930_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <site name="marker_38" size="0.00375" rgba="0.95 0.095 0.226538 1"/>
          <body name="seg_0931" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0931_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0931_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0931_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0931_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
            <body name="seg_0932_dummy" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
              <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
              <joint name="seg_0932_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
              <joint name="seg_0932_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
              <joint name="seg_0932_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="seg_0932" pos="0.0175 -0.0303109 0.0550667" quat="0.946925 0.00102609 -0.00302275 0.321438">
      <inertial pos="0.00456851 -0.000199563 0" mass="3.23918e-05" diaginertia="7.30318e-11 2.3115e-10 2.93601e-10"/>
      <joint name="seg_0932_free" type="free"/>
      <geom name="seg_0932_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
      <body name="seg_0933" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
        <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
        <joint name="seg_0933_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
        <joint name="seg_0933_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
        <joint name="seg_0933_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
        <geom name="seg_0933_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
        <body name="seg_0934" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
          <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
          <joint name="seg_0934_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
          <joint name="seg_0934_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
          <joint name="seg_0934_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
          <geom name="seg_0934_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
          <body name="seg_0935" pos="0.00913702 0 0" quat="0.991445 0.000833316 0 0.130524">
            <inertial pos="0.00456851 -0.000199563 0" mass="6.47836e-05" diaginertia="1.46064e-10 4.62301e-10 5.87201e-10"/>
            <joint name="seg_0935_twist" stiffness="0.267188" armature="1.04196e-09" damping="0.000794974" axis="1 0 0"/>
            <joint name="seg_0935_bend_out" stiffness="0.224595" armature="5.3433e-10" damping="0.000668245" axis="0 1 0"/>
            <joint name="seg_0935_bend_in" stiffness="2.86473" armature="1.21439e-08" damping="0.00852353"/>
            <geom name="seg_0935_geom" size="0.00456851 0.0025 0.0007" pos="0.00456851 0 0" type="box" friction="0.3 0 0" solref="-8.16327e+08 -10334.8" solimp="0.1 0.1" rgba="0.72 0.74 0.78 1"/>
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
    <exclude body1="seg_0467" body2="seg_0468"/>
    <exclude body1="seg_0471" body2="seg_0472"/>
    <exclude body1="seg_0475" body2="seg_0476"/>
    <exclude body1="seg_0479" body2="seg_0480"/>
    <exclude body1="seg_0483" body2="seg_0484"/>
    <exclude body1="seg_0487" body2="seg_0488"/>
    <exclude body1="seg_0491" body2="seg_0492"/>
    <exclude body1="seg_0495" body2="seg_0496"/>
    <exclude body1="seg_0499" body2="seg_0500"/>
    <exclude body1="seg_0503" body2="seg_0504"/>
    <exclude body1="seg_0507" body2="seg_0508"/>
    <exclude body1="seg_0511" body2="seg_0512"/>
    <exclude body1="seg_0515" body2="seg_0516"/>
    <exclude body1="seg_0519" body2="seg_0520"/>
    <exclude body1="seg_0523" body2="seg_0524"/>
    <exclude body1="seg_0527" body2="seg_0528"/>
    <exclude body1="seg_0531" body2="seg_0532"/>
    <exclude body1="seg_0535" body2="seg_0536"/>
    <exclude body1="seg_0539" body2="seg_0540"/>
    <exclude body1="seg_0543" body2="seg_0544"/>
    <exclude body1="seg_0547" body2="seg_0548"/>
    <exclude body1="seg_0551" body2="seg_0552"/>
    <exclude body1="seg_0555" body2="seg_0556"/>
    <exclude body1="seg_0559" body2="seg_0560"/>
    <exclude body1="seg_0563" body2="seg_0564"/>
    <exclude body1="seg_0567" body2="seg_0568"/>
    <exclude body1="seg_0571" body2="seg_0572"/>
    <exclude body1="seg_0575" body2="seg_0576"/>
    <exclude body1="seg_0579" body2="seg_0580"/>
    <exclude body1="seg_0583" body2="seg_0584"/>
    <exclude body1="seg_0587" body2="seg_0588"/>
    <exclude body1="seg_0591" body2="seg_0592"/>
    <exclude body1="seg_0595" body2="seg_0596"/>
    <exclude body1="seg_0599" body2="seg_0600"/>
    <exclude body1="seg_0603" body2="seg_0604"/>
    <exclude body1="seg_0607" body2="seg_0608"/>
    <exclude body1="seg_0611" body2="seg_0612"/>
    <exclude body1="seg_0615" body2="seg_0616"/>
    <exclude body1="seg_0619" body2="seg_0620"/>
    <exclude body1="seg_0623" body2="seg_0624"/>
    <exclude body1="seg_0627" body2="seg_0628"/>
    <exclude body1="seg_0631" body2="seg_0632"/>
    <exclude body1="seg_0635" body2="seg_0636"/>
    <exclude body1="seg_0639" body2="seg_0640"/>
    <exclude body1="seg_0643" body2="seg_0644"/>
    <exclude body1="seg_0647" body2="seg_0648"/>
    <exclude body1="seg_0651" body2="seg_0652"/>
    <exclude body1="seg_0655" body2="seg_0656"/>
    <exclude body1="seg_0659" body2="seg_0660"/>
    <exclude body1="seg_0663" body2="seg_0664"/>
    <exclude body1="seg_0667" body2="seg_0668"/>
    <exclude body1="seg_0671" body2="seg_0672"/>
    <exclude body1="seg_0675" body2="seg_0676"/>
    <exclude body1="seg_0679" body2="seg_0680"/>
    <exclude body1="seg_0683" body2="seg_0684"/>
    <exclude body1="seg_0687" body2="seg_0688"/>
    <exclude body1="seg_0691" body2="seg_0692"/>
    <exclude body1="seg_0695" body2="seg_0696"/>
    <exclude body1="seg_0699" body2="seg_0700"/>
    <exclude body1="seg_0703" body2="seg_0704"/>
    <exclude body1="seg_0707" body2="seg_0708"/>
    <exclude body1="seg_0711" body2="seg_0712"/>
    <exclude body1="seg_0715" body2="seg_0716"/>
    <exclude body1="seg_0719" body2="seg_0720"/>
    <exclude body1="seg_0723" body2="seg_0724"/>
    <exclude body1="seg_0727" body2="seg_0728"/>
    <exclude body1="seg_0731" body2="seg_0732"/>
    <exclude body1="seg_0735" body2="seg_0736"/>
    <exclude body1="seg_0739" body2="seg_0740"/>
    <exclude body1="seg_0743" body2="seg_0744"/>
    <exclude body1="seg_0747" body2="seg_0748"/>
    <exclude body1="seg_0751" body2="seg_0752"/>
    <exclude body1="seg_0755" body2="seg_0756"/>
    <exclude body1="seg_0759" body2="seg_0760"/>
    <exclude body1="seg_0763" body2="seg_0764"/>
    <exclude body1="seg_0767" body2="seg_0768"/>
    <exclude body1="seg_0771" body2="seg_0772"/>
    <exclude body1="seg_0775" body2="seg_0776"/>
    <exclude body1="seg_0779" body2="seg_0780"/>
    <exclude body1="seg_0783" body2="seg_0784"/>
    <exclude body1="seg_0787" body2="seg_0788"/>
    <exclude body1="seg_0791" body2="seg_0792"/>
    <exclude body1="seg_0795" body2="seg_0796"/>
    <exclude body1="seg_0799" body2="seg_0800"/>
    <exclude body1="seg_0803" body2="seg_0804"/>
    <exclude body1="seg_0807" body2="seg_0808"/>
    <exclude body1="seg_0811" body2="seg_0812"/>
    <exclude body1="seg_0815" body2="seg_0816"/>
    <exclude body1="seg_0819" body2="seg_0820"/>
    <exclude body1="seg_0823" body2="seg_0824"/>
    <exclude body1="seg_0827" body2="seg_0828"/>
    <exclude body1="seg_0831" body2="seg_0832"/>
    <exclude body1="seg_0835" body2="seg_0836"/>
    <exclude body1="seg_0839" body2="seg_0840"/>
    <exclude body1="seg_0843" body2="seg_0844"/>
    <exclude body1="seg_0847" body2="seg_0848"/>
    <exclude body1="seg_0851" body2="seg_0852"/>
    <exclude body1="seg_0855" body2="seg_0856"/>
    <exclude body1="seg_0859" body2="seg_0860"/>
    <exclude body1="seg_0863" body2="seg_0864"/>
    <exclude body1="seg_0867" body2="seg_0868"/>
    <exclude body1="seg_0871" body2="seg_0872"/>
    <exclude body1="seg_0875" body2="seg_0876"/>
    <exclude body1="seg_0879" body2="seg_0880"/>
    <exclude body1="seg_0883" body2="seg_0884"/>
    <exclude body1="seg_0887" body2="seg_0888"/>
    <exclude body1="seg_0891" body2="seg_0892"/>
    <exclude body1="seg_0895" body2="seg_0896"/>
    <exclude body1="seg_0899" body2="seg_0900"/>
    <exclude body1="seg_0903" body2="seg_0904"/>
    <exclude body1="seg_0907" body2="seg_0908"/>
    <exclude body1="seg_0911" body2="seg_0912"/>
    <exclude body1="seg_0915" body2="seg_0916"/>
    <exclude body1="seg_0919" body2="seg_0920"/>
    <exclude body1="seg_0923" body2="seg_0924"/>
    <exclude body1="seg_0927" body2="seg_0928"/>
    <exclude body1="seg_0931" body2="seg_0932"/>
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
    <weld name="cut_seg_0240" body1="seg_0240_dummy" body2="seg_0240" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0244" body1="seg_0244_dummy" body2="seg_0244" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0248" body1="seg_0248_dummy" body2="seg_0248" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0252" body1="seg_0252_dummy" body2="seg_0252" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0256" body1="seg_0256_dummy" body2="seg_0256" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0260" body1="seg_0260_dummy" body2="seg_0260" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0264" body1="seg_0264_dummy" body2="seg_0264" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0268" body1="seg_0268_dummy" body2="seg_0268" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0272" body1="seg_0272_dummy" body2="seg_0272" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0276" body1="seg_0276_dummy" body2="seg_0276" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0280" body1="seg_0280_dummy" body2="seg_0280" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0284" body1="seg_0284_dummy" body2="seg_0284" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0288" body1="seg_0288_dummy" body2="seg_0288" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0292" body1="seg_0292_dummy" body2="seg_0292" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0296" body1="seg_0296_dummy" body2="seg_0296" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0300" body1="seg_0300_dummy" body2="seg_0300" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0304" body1="seg_0304_dummy" body2="seg_0304" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0308" body1="seg_0308_dummy" body2="seg_0308" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0312" body1="seg_0312_dummy" body2="seg_0312" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0316" body1="seg_0316_dummy" body2="seg_0316" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0320" body1="seg_0320_dummy" body2="seg_0320" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0324" body1="seg_0324_dummy" body2="seg_0324" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0328" body1="seg_0328_dummy" body2="seg_0328" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0332" body1="seg_0332_dummy" body2="seg_0332" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0336" body1="seg_0336_dummy" body2="seg_0336" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0340" body1="seg_0340_dummy" body2="seg_0340" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0344" body1="seg_0344_dummy" body2="seg_0344" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0348" body1="seg_0348_dummy" body2="seg_0348" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0352" body1="seg_0352_dummy" body2="seg_0352" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0356" body1="seg_0356_dummy" body2="seg_0356" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0360" body1="seg_0360_dummy" body2="seg_0360" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0364" body1="seg_0364_dummy" body2="seg_0364" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0368" body1="seg_0368_dummy" body2="seg_0368" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0372" body1="seg_0372_dummy" body2="seg_0372" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0376" body1="seg_0376_dummy" body2="seg_0376" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0380" body1="seg_0380_dummy" body2="seg_0380" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0384" body1="seg_0384_dummy" body2="seg_0384" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0388" body1="seg_0388_dummy" body2="seg_0388" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0392" body1="seg_0392_dummy" body2="seg_0392" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0396" body1="seg_0396_dummy" body2="seg_0396" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0400" body1="seg_0400_dummy" body2="seg_0400" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0404" body1="seg_0404_dummy" body2="seg_0404" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0408" body1="seg_0408_dummy" body2="seg_0408" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0412" body1="seg_0412_dummy" body2="seg_0412" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0416" body1="seg_0416_dummy" body2="seg_0416" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0420" body1="seg_0420_dummy" body2="seg_0420" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0424" body1="seg_0424_dummy" body2="seg_0424" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0428" body1="seg_0428_dummy" body2="seg_0428" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0432" body1="seg_0432_dummy" body2="seg_0432" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0436" body1="seg_0436_dummy" body2="seg_0436" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0440" body1="seg_0440_dummy" body2="seg_0440" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0444" body1="seg_0444_dummy" body2="seg_0444" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0448" body1="seg_0448_dummy" body2="seg_0448" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0452" body1="seg_0452_dummy" body2="seg_0452" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0456" body1="seg_0456_dummy" body2="seg_0456" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0460" body1="seg_0460_dummy" body2="seg_0460" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0464" body1="seg_0464_dummy" body2="seg_0464" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0468" body1="seg_0468_dummy" body2="seg_0468" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0472" body1="seg_0472_dummy" body2="seg_0472" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0476" body1="seg_0476_dummy" body2="seg_0476" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0480" body1="seg_0480_dummy" body2="seg_0480" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0484" body1="seg_0484_dummy" body2="seg_0484" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0488" body1="seg_0488_dummy" body2="seg_0488" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0492" body1="seg_0492_dummy" body2="seg_0492" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0496" body1="seg_0496_dummy" body2="seg_0496" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0500" body1="seg_0500_dummy" body2="seg_0500" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0504" body1="seg_0504_dummy" body2="seg_0504" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0508" body1="seg_0508_dummy" body2="seg_0508" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0512" body1="seg_0512_dummy" body2="seg_0512" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0516" body1="seg_0516_dummy" body2="seg_0516" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0520" body1="seg_0520_dummy" body2="seg_0520" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0524" body1="seg_0524_dummy" body2="seg_0524" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0528" body1="seg_0528_dummy" body2="seg_0528" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0532" body1="seg_0532_dummy" body2="seg_0532" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0536" body1="seg_0536_dummy" body2="seg_0536" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0540" body1="seg_0540_dummy" body2="seg_0540" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0544" body1="seg_0544_dummy" body2="seg_0544" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0548" body1="seg_0548_dummy" body2="seg_0548" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0552" body1="seg_0552_dummy" body2="seg_0552" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0556" body1="seg_0556_dummy" body2="seg_0556" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0560" body1="seg_0560_dummy" body2="seg_0560" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0564" body1="seg_0564_dummy" body2="seg_0564" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0568" body1="seg_0568_dummy" body2="seg_0568" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0572" body1="seg_0572_dummy" body2="seg_0572" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0576" body1="seg_0576_dummy" body2="seg_0576" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0580" body1="seg_0580_dummy" body2="seg_0580" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0584" body1="seg_0584_dummy" body2="seg_0584" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0588" body1="seg_0588_dummy" body2="seg_0588" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0592" body1="seg_0592_dummy" body2="seg_0592" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0596" body1="seg_0596_dummy" body2="seg_0596" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0600" body1="seg_0600_dummy" body2="seg_0600" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0604" body1="seg_0604_dummy" body2="seg_0604" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0608" body1="seg_0608_dummy" body2="seg_0608" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0612" body1="seg_0612_dummy" body2="seg_0612" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0616" body1="seg_0616_dummy" body2="seg_0616" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0620" body1="seg_0620_dummy" body2="seg_0620" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0624" body1="seg_0624_dummy" body2="seg_0624" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0628" body1="seg_0628_dummy" body2="seg_0628" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0632" body1="seg_0632_dummy" body2="seg_0632" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0636" body1="seg_0636_dummy" body2="seg_0636" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0640" body1="seg_0640_dummy" body2="seg_0640" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0644" body1="seg_0644_dummy" body2="seg_0644" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0648" body1="seg_0648_dummy" body2="seg_0648" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0652" body1="seg_0652_dummy" body2="seg_0652" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0656" body1="seg_0656_dummy" body2="seg_0656" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0660" body1="seg_0660_dummy" body2="seg_0660" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0664" body1="seg_0664_dummy" body2="seg_0664" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0668" body1="seg_0668_dummy" body2="seg_0668" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0672" body1="seg_0672_dummy" body2="seg_0672" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0676" body1="seg_0676_dummy" body2="seg_0676" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0680" body1="seg_0680_dummy" body2="seg_0680" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0684" body1="seg_0684_dummy" body2="seg_0684" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0688" body1="seg_0688_dummy" body2="seg_0688" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0692" body1="seg_0692_dummy" body2="seg_0692" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0696" body1="seg_0696_dummy" body2="seg_0696" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0700" body1="seg_0700_dummy" body2="seg_0700" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0704" body1="seg_0704_dummy" body2="seg_0704" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0708" body1="seg_0708_dummy" body2="seg_0708" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0712" body1="seg_0712_dummy" body2="seg_0712" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0716" body1="seg_0716_dummy" body2="seg_0716" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0720" body1="seg_0720_dummy" body2="seg_0720" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0724" body1="seg_0724_dummy" body2="seg_0724" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0728" body1="seg_0728_dummy" body2="seg_0728" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0732" body1="seg_0732_dummy" body2="seg_0732" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0736" body1="seg_0736_dummy" body2="seg_0736" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0740" body1="seg_0740_dummy" body2="seg_0740" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0744" body1="seg_0744_dummy" body2="seg_0744" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0748" body1="seg_0748_dummy" body2="seg_0748" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0752" body1="seg_0752_dummy" body2="seg_0752" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0756" body1="seg_0756_dummy" body2="seg_0756" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0760" body1="seg_0760_dummy" body2="seg_0760" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0764" body1="seg_0764_dummy" body2="seg_0764" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0768" body1="seg_0768_dummy" body2="seg_0768" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0772" body1="seg_0772_dummy" body2="seg_0772" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0776" body1="seg_0776_dummy" body2="seg_0776" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0780" body1="seg_0780_dummy" body2="seg_0780" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0784" body1="seg_0784_dummy" body2="seg_0784" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0788" body1="seg_0788_dummy" body2="seg_0788" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0792" body1="seg_0792_dummy" body2="seg_0792" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0796" body1="seg_0796_dummy" body2="seg_0796" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0800" body1="seg_0800_dummy" body2="seg_0800" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0804" body1="seg_0804_dummy" body2="seg_0804" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0808" body1="seg_0808_dummy" body2="seg_0808" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0812" body1="seg_0812_dummy" body2="seg_0812" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0816" body1="seg_0816_dummy" body2="seg_0816" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0820" body1="seg_0820_dummy" body2="seg_0820" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0824" body1="seg_0824_dummy" body2="seg_0824" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0828" body1="seg_0828_dummy" body2="seg_0828" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0832" body1="seg_0832_dummy" body2="seg_0832" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0836" body1="seg_0836_dummy" body2="seg_0836" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0840" body1="seg_0840_dummy" body2="seg_0840" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0844" body1="seg_0844_dummy" body2="seg_0844" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0848" body1="seg_0848_dummy" body2="seg_0848" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0852" body1="seg_0852_dummy" body2="seg_0852" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0856" body1="seg_0856_dummy" body2="seg_0856" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0860" body1="seg_0860_dummy" body2="seg_0860" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0864" body1="seg_0864_dummy" body2="seg_0864" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0868" body1="seg_0868_dummy" body2="seg_0868" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0872" body1="seg_0872_dummy" body2="seg_0872" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0876" body1="seg_0876_dummy" body2="seg_0876" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0880" body1="seg_0880_dummy" body2="seg_0880" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0884" body1="seg_0884_dummy" body2="seg_0884" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0888" body1="seg_0888_dummy" body2="seg_0888" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0892" body1="seg_0892_dummy" body2="seg_0892" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0896" body1="seg_0896_dummy" body2="seg_0896" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0900" body1="seg_0900_dummy" body2="seg_0900" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0904" body1="seg_0904_dummy" body2="seg_0904" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0908" body1="seg_0908_dummy" body2="seg_0908" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0912" body1="seg_0912_dummy" body2="seg_0912" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0916" body1="seg_0916_dummy" body2="seg_0916" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0920" body1="seg_0920_dummy" body2="seg_0920" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0924" body1="seg_0924_dummy" body2="seg_0924" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0928" body1="seg_0928_dummy" body2="seg_0928" torquescale="100" solref="1e-06"/>
    <weld name="cut_seg_0932" body1="seg_0932_dummy" body2="seg_0932" torquescale="100" solref="1e-06"/>
  </equality>
</mujoco>
