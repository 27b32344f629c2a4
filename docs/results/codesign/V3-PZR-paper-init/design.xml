<mujoco model="dog-v3">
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
          <inertial pos="0 0 -0.14000000000000001" mass="1.1850000000000001" fullinertia="0.0078605000000000012 0.0078605000000000012 0.00023700000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.7 0.7 0.7 1"/>
          <body name="FL_shank" pos="1.7145055188062947e-17 0 -0.28000000000000003">
            <joint name="FL_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.14000000000000001" mass="1.1850000000000001" fullinertia="0.0078605000000000012 0.0078605000000000012 0.00023700000000000001 0 0 0"/>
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
          <inertial pos="0 0 -0.14000000000000001" mass="1.1850000000000001" fullinertia="0.0078605000000000012 0.0078605000000000012 0.00023700000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.7 0.7 0.7 1"/>
          <body name="FR_shank" pos="1.7145055188062947e-17 0 -0.28000000000000003">
            <joint name="FR_KFE" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.14000000000000001" mass="1.1850000000000001" fullinertia="0.0078605000000000012 0.0078605000000000012 0.00023700000000000001 0 0 0"/>
            <site name="FR_foot" pos="1.7145055188062947e-17 0 -0.28000000000000003" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.7145055188062947e-17 0 -0.28000000000000003" rgba="0.8 0.6 0.3 1"/>
            <geom name="FR_foot" type="sphere" size="0.02" pos="1.7145055188062947e-17 0 -0.28000000000000003" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="HL_hip" pos="-0.29999999999999999 0.10000000000000001 3.6739403974420595e-17">
        <joint name="HL_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0.03232591988855079 0 -0.050284067693167789" rgba="0.7 0.7 0.7 1"/>
        <body name="HL_femur" pos="0 0 0">
          <joint name="HL_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.050656901564694233" mass="0.90000000000000002" fullinertia="0.0030900000000000007 0.0030900000000000007 0.00018000000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 6.203681235592534e-18 0 -0.10131380312938847" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 0.095241722282067662 0 -0.10131380312938849" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_tibia" pos="6.203681235592534e-18 0 -0.10131380312938847">
            <joint name="HL_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.0572353445989425" mass="0.59999999999999998" fullinertia="0.00134 0.00134 0.00012 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 7.0093081561190684e-18 0 -0.114470689197885" rgba="0.7 0.7 0.7 1"/>
            <site name="HL_knee_lever" pos="9.1826745430889052e-18 0 0.14996445586567883" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 9.1826745430889052e-18 0 0.14996445586567883" rgba="0.8 0.6 0.3 1"/>
            <body name="HL_foot" pos="7.0093081561190684e-18 0 -0.114470689197885">
              <joint name="HL_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.17210775383636329" mass="0.40000000000000002" fullinertia="0.0013733333333333338 0.0013733333333333338 8.0000000000000007e-05 0 0 0"/>
              <site name="HL_ankle_lever" pos="0.18785644697503304 0 0" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 0.18785644697503304 0 0" rgba="0.8 0.6 0.3 1"/>
              <site name="HL_foot" pos="2.1077120984414291e-17 0 -0.34421550767272657" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 2.1077120984414291e-17 0 -0.34421550767272657" rgba="0.8 0.6 0.3 1"/>
              <geom name="HL_foot" type="sphere" size="0.02" pos="2.1077120984414291e-17 0 -0.34421550767272657" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HL_lower_coupler" pos="0.095241722282067662 0 -0.10131380312938849">
            <joint name="HL_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.068660029021212543" mass="0.17000000000000001" fullinertia="0.00037966666666666666 0.00037966666666666666 3.4000000000000007e-05 0 0 0"/>
            <site name="HL_lower_coupler_end" pos="8.4084284770192321e-18 0 -0.13732005804242509" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 8.4084284770192321e-18 0 -0.13732005804242509" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HL_crank" pos="0.03232591988855079 0 -0.050284067693167789">
          <joint name="HL_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.061538967129687011" mass="0.10000000000000001" fullinertia="4.0000000000000003e-05 4.0000000000000003e-05 2.0000000000000002e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 7.5363499118205386e-18 0 -0.12307793425937402" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_upper_coupler" pos="7.5363499118205386e-18 0 -0.12307793425937402">
            <joint name="HL_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.084697987525055779" mass="0.20000000000000001" fullinertia="0.00068666666666666691 0.00068666666666666691 4.0000000000000003e-05 0 0 0"/>
            <site name="HL_upper_coupler_end" pos="1.0372511931678202e-17 0 -0.16939597505011156" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0372511931678202e-17 0 -0.16939597505011156" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
      </body>
      <body name="HR_hip" pos="-0.29999999999999999 -0.10000000000000001 3.6739403974420595e-17">
        <joint name="HR_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0.03232591988855079 0 -0.050284067693167789" rgba="0.7 0.7 0.7 1"/>
        <body name="HR_femur" pos="0 0 0">
          <joint name="HR_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.050656901564694233" mass="0.90000000000000002" fullinertia="0.0030900000000000007 0.0030900000000000007 0.00018000000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 6.203681235592534e-18 0 -0.10131380312938847" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 0.095241722282067662 0 -0.10131380312938849" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_tibia" pos="6.203681235592534e-18 0 -0.10131380312938847">
            <joint name="HR_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.0572353445989425" mass="0.59999999999999998" fullinertia="0.00134 0.00134 0.00012 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 7.0093081561190684e-18 0 -0.114470689197885" rgba="0.7 0.7 0.7 1"/>
            <site name="HR_knee_lever" pos="9.1826745430889052e-18 0 0.14996445586567883" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 9.1826745430889052e-18 0 0.14996445586567883" rgba="0.8 0.6 0.3 1"/>
            <body name="HR_foot" pos="7.0093081561190684e-18 0 -0.114470689197885">
              <joint name="HR_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.17210775383636329" mass="0.40000000000000002" fullinertia="0.0013733333333333338 0.0013733333333333338 8.0000000000000007e-05 0 0 0"/>
              <site name="HR_ankle_lever" pos="0.18785644697503304 0 0" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 0.18785644697503304 0 0" rgba="0.8 0.6 0.3 1"/>
              <site name="HR_foot" pos="2.1077120984414291e-17 0 -0.34421550767272657" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 2.1077120984414291e-17 0 -0.34421550767272657" rgba="0.8 0.6 0.3 1"/>
              <geom name="HR_foot" type="sphere" size="0.02" pos="2.1077120984414291e-17 0 -0.34421550767272657" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HR_lower_coupler" pos="0.095241722282067662 0 -0.10131380312938849">
            <joint name="HR_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.068660029021212543" mass="0.17000000000000001" fullinertia="0.00037966666666666666 0.00037966666666666666 3.4000000000000007e-05 0 0 0"/>
            <site name="HR_lower_coupler_end" pos="8.4084284770192321e-18 0 -0.13732005804242509" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 8.4084284770192321e-18 0 -0.13732005804242509" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HR_crank" pos="0.03232591988855079 0 -0.050284067693167789">
          <joint name="HR_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.061538967129687011" mass="0.10000000000000001" fullinertia="4.0000000000000003e-05 4.0000000000000003e-05 2.0000000000000002e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 7.5363499118205386e-18 0 -0.12307793425937402" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_upper_coupler" pos="7.5363499118205386e-18 0 -0.12307793425937402">
            <joint name="HR_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.084697987525055779" mass="0.20000000000000001" fullinertia="0.00068666666666666691 0.00068666666666666691 4.0000000000000003e-05 0 0 0"/>
            <site name="HR_upper_coupler_end" pos="1.0372511931678202e-17 0 -0.16939597505011156" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0372511931678202e-17 0 -0.16939597505011156" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="HL_upper_five_bar" site1="HL_upper_coupler_end" site2="HL_knee_lever"/>
    <connect name="HL_lower_four_bar" site1="HL_lower_coupler_end" site2="HL_ankle_lever"/>
    <connect name="HR_upper_five_bar" site1="HR_upper_coupler_end" site2="HR_knee_lever"/>
    <connect name="HR_lower_four_bar" site1="HR_lower_coupler_end" site2="HR_ankle_lever"/>
  </equality>
  <actuator>
    <motor name="FL_HAA" joint="FL_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FL_HFE" joint="FL_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FL_KFE" joint="FL_KFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_HAA" joint="FR_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_HFE" joint="FR_HFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="FR_KFE" joint="FR_KFE" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_HAA" joint="HL_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_H" joint="HL_H" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HL_T" joint="HL_T" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_HAA" joint="HR_HAA" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_H" joint="HR_H" ctrlrange="-60 60" ctrllimited="true"/>
    <motor name="HR_T" joint="HR_T" ctrlrange="-60 60" ctrllimited="true"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0 0.47999999999999998 1 0 0 0 0 -0.6068849106766957 1.2137698213533912 0 -0.6068849106766957 1.2137698213533912 0 0.98419309761073004 -2.0037372724763753 1.0577194598599524 -0.70770212100004026 2.9975794418812578 -1.7205854011322064 0 0.98419309761072982 -2.0037372724763749 1.0577194598599522 -0.70770212100004037 2.9975794418812578 -1.7205854011322064" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
