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
        <geom type="capsule" size="0.015" fromto="0 0 0 0.043337942682475178 0 -0.036295424086321547" rgba="0.7 0.7 0.7 1"/>
        <body name="HL_femur" pos="0 0 0">
          <joint name="HL_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.11313648489319084" mass="0.90000000000000002" fullinertia="0.0030900000000000007 0.0030900000000000007 0.00018000000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.3855223409122903e-17 0 -0.22627296978638167" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 0.10013273880043083 0 -0.22627296978638167" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_tibia" pos="1.3855223409122903e-17 0 -0.22627296978638167">
            <joint name="HL_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.057235285683533241" mass="0.59999999999999998" fullinertia="0.00134 0.00134 0.00012 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 7.009300941062331e-18 0 -0.11447057136706648" rgba="0.7 0.7 0.7 1"/>
            <site name="HL_knee_lever" pos="7.1057087443067668e-18 0 0.11604503027736712" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 7.1057087443067668e-18 0 0.11604503027736712" rgba="0.8 0.6 0.3 1"/>
            <body name="HL_foot" pos="7.009300941062331e-18 0 -0.11447057136706648">
              <joint name="HL_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.10962822942327595" mass="0.40000000000000002" fullinertia="0.0013733333333333338 0.0013733333333333338 8.0000000000000007e-05 0 0 0"/>
              <site name="HL_ankle_lever" pos="0.17664432953219825 0 0" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 0.17664432953219825 0 0" rgba="0.8 0.6 0.3 1"/>
              <site name="HL_foot" pos="1.3425586025940658e-17 0 -0.2192564588465519" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 1.3425586025940658e-17 0 -0.2192564588465519" rgba="0.8 0.6 0.3 1"/>
              <geom name="HL_foot" type="sphere" size="0.02" pos="1.3425586025940658e-17 0 -0.2192564588465519" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HL_lower_coupler" pos="0.10013273880043083 0 -0.22627296978638167">
            <joint name="HL_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.083171115715345995" mass="0.17000000000000001" fullinertia="0.00037966666666666666 0.00037966666666666666 3.4000000000000007e-05 0 0 0"/>
            <site name="HL_lower_coupler_end" pos="1.0185524064231261e-17 0 -0.16634223143069199" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0185524064231261e-17 0 -0.16634223143069199" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HL_crank" pos="0.043337942682475178 0 -0.036295424086321547">
          <joint name="HL_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.05683079455300722" mass="0.10000000000000001" fullinertia="4.0000000000000003e-05 4.0000000000000003e-05 2.0000000000000002e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 6.9597650642341123e-18 0 -0.11366158910601444" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_upper_coupler" pos="6.9597650642341123e-18 0 -0.11366158910601444">
            <joint name="HL_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.087365282723647505" mass="0.20000000000000001" fullinertia="0.00068666666666666691 0.00068666666666666691 4.0000000000000003e-05 0 0 0"/>
            <site name="HL_upper_coupler_end" pos="1.0699161384411848e-17 0 -0.17473056544729501" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0699161384411848e-17 0 -0.17473056544729501" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
      </body>
      <body name="HR_hip" pos="-0.29999999999999999 -0.10000000000000001 3.6739403974420595e-17">
        <joint name="HR_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0" mass="9.9999999999999995e-07" fullinertia="1.0000000000000001e-09 1.0000000000000001e-09 1.0000000000000001e-09 0 0 0"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0.043337942682475178 0 -0.036295424086321547" rgba="0.7 0.7 0.7 1"/>
        <body name="HR_femur" pos="0 0 0">
          <joint name="HR_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.11313648489319084" mass="0.90000000000000002" fullinertia="0.0030900000000000007 0.0030900000000000007 0.00018000000000000001 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.3855223409122903e-17 0 -0.22627296978638167" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 0.10013273880043083 0 -0.22627296978638167" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_tibia" pos="1.3855223409122903e-17 0 -0.22627296978638167">
            <joint name="HR_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.057235285683533241" mass="0.59999999999999998" fullinertia="0.00134 0.00134 0.00012 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 7.009300941062331e-18 0 -0.11447057136706648" rgba="0.7 0.7 0.7 1"/>
            <site name="HR_knee_lever" pos="7.1057087443067668e-18 0 0.11604503027736712" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 7.1057087443067668e-18 0 0.11604503027736712" rgba="0.8 0.6 0.3 1"/>
            <body name="HR_foot" pos="7.009300941062331e-18 0 -0.11447057136706648">
              <joint name="HR_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.10962822942327595" mass="0.40000000000000002" fullinertia="0.0013733333333333338 0.0013733333333333338 8.0000000000000007e-05 0 0 0"/>
              <site name="HR_ankle_lever" pos="0.17664432953219825 0 0" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 0.17664432953219825 0 0" rgba="0.8 0.6 0.3 1"/>
              <site name="HR_foot" pos="1.3425586025940658e-17 0 -0.2192564588465519" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 1.3425586025940658e-17 0 -0.2192564588465519" rgba="0.8 0.6 0.3 1"/>
              <geom name="HR_foot" type="sphere" size="0.02" pos="1.3425586025940658e-17 0 -0.2192564588465519" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HR_lower_coupler" pos="0.10013273880043083 0 -0.22627296978638167">
            <joint name="HR_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.083171115715345995" mass="0.17000000000000001" fullinertia="0.00037966666666666666 0.00037966666666666666 3.4000000000000007e-05 0 0 0"/>
            <site name="HR_lower_coupler_end" pos="1.0185524064231261e-17 0 -0.16634223143069199" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0185524064231261e-17 0 -0.16634223143069199" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HR_crank" pos="0.043337942682475178 0 -0.036295424086321547">
          <joint name="HR_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.05683079455300722" mass="0.10000000000000001" fullinertia="4.0000000000000003e-05 4.0000000000000003e-05 2.0000000000000002e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 6.9597650642341123e-18 0 -0.11366158910601444" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_upper_coupler" pos="6.9597650642341123e-18 0 -0.11366158910601444">
            <joint name="HR_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.087365282723647505" mass="0.20000000000000001" fullinertia="0.00068666666666666691 0.00068666666666666691 4.0000000000000003e-05 0 0 0"/>
            <site name="HR_upper_coupler_end" pos="1.0699161384411848e-17 0 -0.17473056544729501" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0699161384411848e-17 0 -0.17473056544729501" rgba="0.8 0.6 0.3 1"/>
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
    <key name="home" qpos="0 0 0.47999999999999998 1 0 0 0 0 -0.6068849106766957 1.2137698213533912 0 -0.6068849106766957 1.2137698213533912 0 0.66221409156121125 -1.6046307215713351 0.7286074443314231 -0.65590409775614711 2.2289805597394747 -1.6214092206590056 0 0.66221409156121125 -1.6046307215713351 0.7286074443314231 -0.65590409775614711 2.2289805597394747 -1.6214092206590056" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
