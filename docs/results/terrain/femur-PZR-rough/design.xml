<mujoco model="dog-v2-femur">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" gravity="0 0 -9.81" cone="pyramidal"/>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="ground" type="plane" size="0 0 0.05" contype="1" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.8 0.85 0.8 1"/>
    <body name="base" pos="0 0 0.5">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="0.34999999999999998 0.13 0.070000000000000007" rgba="0.3 0.4 0.6 1"/>
      <inertial pos="0 0 0" mass="12" fullinertia="0.087200000000000014 0.50959999999999994 0.55759999999999998 0 0 0"/>
      <body name="FL_hip" pos="0.29999999999999999 0.10000000000000001 0">
        <joint name="FL_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <body name="FL_thigh" pos="0 0 0">
          <joint name="FL_HFE" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.23578947368421052" mass="1.8012000000000001" fullinertia="0.011400947368421056 0.011400947368421056 0.00011376 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.7 0.7 0.7 1"/>
          <body name="FL_shank" pos="1.7145055188062947e-17 0 -0.28000000000000003">
            <joint name="FL_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.14000000000000001" mass="0.56879999999999997" fullinertia="0.0037730400000000005 0.0037730400000000005 0.00011376 0 0 0"/>
            <site name="FL_foot" pos="1.7145055188062947e-17 0 -0.28000000000000003" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.8 0.6 0.3 1"/>
            <geom name="FL_foot" type="sphere" size="0.02" pos="1.7145055188062947e-17 0 -0.28000000000000003" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.29999999999999999 -0.10000000000000001 0">
        <joint name="FR_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <body name="FR_thigh" pos="0 0 0">
          <joint name="FR_HFE" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.23578947368421052" mass="1.8012000000000001" fullinertia="0.011400947368421056 0.011400947368421056 0.00011376 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.7 0.7 0.7 1"/>
          <body name="FR_shank" pos="1.7145055188062947e-17 0 -0.28000000000000003">
            <joint name="FR_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.14000000000000001" mass="0.56879999999999997" fullinertia="0.0037730400000000005 0.0037730400000000005 0.00011376 0 0 0"/>
            <site name="FR_foot" pos="1.7145055188062947e-17 0 -0.28000000000000003" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.8 0.6 0.3 1"/>
            <geom name="FR_foot" type="sphere" size="0.02" pos="1.7145055188062947e-17 0 -0.28000000000000003" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="HL_hip" pos="-0.29999999999999999 0.10000000000000001 3.6739403974420595e-17">
        <joint name="HL_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <body name="HL_thigh" pos="0 0 0">
          <joint name="HL_HFE" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.33201908031236982" mass="2.0793657998447235" fullinertia="0.0341688170235461 0.0341688170235461 0.00016939315996894466 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 2.5529668390892505e-17 0 -0.41693112509937158" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_shank" pos="2.5529668390892505e-17 0 -0.41693112509937158">
            <joint name="HL_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.071534437450314237" mass="0.29063420015527663" fullinertia="0.00052480551289428698 0.00052480551289428698 5.8126840031055328e-05 0 0 0"/>
            <site name="HL_foot" pos="8.7604419852333877e-18 0 -0.14306887490062847" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 8.7604419852333877e-18 0 -0.14306887490062847" rgba="0.8 0.6 0.3 1"/>
            <geom name="HL_foot" type="sphere" size="0.02" pos="8.7604419852333877e-18 0 -0.14306887490062847" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="HR_hip" pos="-0.29999999999999999 -0.10000000000000001 3.6739403974420595e-17">
        <joint name="HR_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <body name="HR_thigh" pos="0 0 0">
          <joint name="HR_HFE" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.33201908031236982" mass="2.0793657998447235" fullinertia="0.0341688170235461 0.0341688170235461 0.00016939315996894466 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 2.5529668390892505e-17 0 -0.41693112509937158" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_shank" pos="2.5529668390892505e-17 0 -0.41693112509937158">
            <joint name="HR_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.071534437450314237" mass="0.29063420015527663" fullinertia="0.00052480551289428698 0.00052480551289428698 5.8126840031055328e-05 0 0 0"/>
            <site name="HR_foot" pos="8.7604419852333877e-18 0 -0.14306887490062847" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 8.7604419852333877e-18 0 -0.14306887490062847" rgba="0.8 0.6 0.3 1"/>
            <geom name="HR_foot" type="sphere" size="0.02" pos="8.7604419852333877e-18 0 -0.14306887490062847" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>

  </equality>
  <actuator>
    <motor name="FL_HAA" joint="FL_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FL_HFE" joint="FL_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FL_KFE" joint="FL_KFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_HAA" joint="FR_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_HFE" joint="FR_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_KFE" joint="FR_KFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_HAA" joint="HL_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_HFE" joint="HL_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_KFE" joint="HL_KFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_HAA" joint="HR_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_HFE" joint="HR_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_KFE" joint="HR_KFE" ctrlrange="-60 60" ctrllimited="true"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0 0.47999999999999998 1 0 0 0 0 -0.6068849106766957 1.2137698213533912 0 -0.6068849106766957 1.2137698213533912 0 -0.31280827847374815 1.4252725736514649 0 -0.31280827847374815 1.4252725736514649" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
