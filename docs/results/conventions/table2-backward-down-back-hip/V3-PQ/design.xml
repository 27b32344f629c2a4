<mujoco model="dog-v3:xi=backward-down,levers=back,mass=hip">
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
        <inertial pos="0.020121043774167506 0 0.014905726380061502" mass="1.2324010000000003" fullinertia="0.00027381713524003042 0.00077276338032726088 0.00049894724508723048 0 -0.00036962079557610183 0"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0.040242120201765354 0 0.029811476949876955" rgba="0.7 0.7 0.7 1"/>
        <body name="HL_femur" pos="0 0 0">
          <joint name="HL_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.099671286365988515" mass="0.432" fullinertia="0.0014832000000000003 0.0014832000000000003 8.6399999999999999e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.2206212181500707e-17 0 -0.19934257273197703" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 -0.060075442419776318 0 -0.19934257273197703" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_tibia" pos="1.2206212181500707e-17 0 -0.19934257273197703">
            <joint name="HL_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.08038478230461496" mass="0.28799999999999998" fullinertia="0.00064320000000000002 0.00064320000000000002 5.7599999999999997e-05 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 9.8442966349503506e-18 0 -0.16076956460922992" rgba="0.7 0.7 0.7 1"/>
            <site name="HL_knee_lever" pos="4.2694907576411068e-18 0 0.069726075479292354" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 4.2694907576411068e-18 0 0.069726075479292354" rgba="0.8 0.6 0.3 1"/>
            <body name="HL_foot" pos="9.8442966349503506e-18 0 -0.16076956460922992">
              <joint name="HL_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.099943931329396551" mass="0.192" fullinertia="0.00065920000000000019 0.00065920000000000019 3.8400000000000005e-05 0 0 0"/>
              <site name="HL_ankle_lever" pos="-0.061020269693595378 0 -7.4728277963369816e-18" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 -0.061020269693595378 0 -7.4728277963369816e-18" rgba="0.8 0.6 0.3 1"/>
              <site name="HL_foot" pos="1.2239601559674835e-17 0 -0.1998878626587931" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 1.2239601559674835e-17 0 -0.1998878626587931" rgba="0.8 0.6 0.3 1"/>
              <geom name="HL_foot" type="sphere" size="0.02" pos="1.2239601559674835e-17 0 -0.1998878626587931" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HL_lower_coupler" pos="-0.060075442419776318 0 -0.19934257273197703">
            <joint name="HL_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.079882794695354448" mass="0.081600000000000006" fullinertia="0.00018223999999999999 0.00018223999999999999 1.6320000000000003e-05 0 0 0"/>
            <site name="HL_lower_coupler_end" pos="9.7828208830610996e-18 0 -0.1597655893907089" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 9.7828208830610996e-18 0 -0.1597655893907089" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HL_crank" pos="0.040242120201765354 0 0.029811476949876955">
          <joint name="HL_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.035630032711371086" mass="0.048000000000000001" fullinertia="1.9200000000000003e-05 1.9200000000000003e-05 9.6000000000000013e-06 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 4.3634205513496089e-18 0 -0.071260065422742172" rgba="0.7 0.7 0.7 1"/>
          <body name="HL_upper_coupler" pos="4.3634205513496089e-18 0 -0.071260065422742172">
            <joint name="HL_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.10036374272242624" mass="0.096000000000000002" fullinertia="0.0003296000000000001 0.0003296000000000001 1.9200000000000003e-05 0 0 0"/>
            <site name="HL_upper_coupler_end" pos="1.2291013627546776e-17 0 -0.20072748544485247" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.2291013627546776e-17 0 -0.20072748544485247" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
      </body>
      <body name="HR_hip" pos="-0.29999999999999999 -0.10000000000000001 3.6739403974420595e-17">
        <joint name="HR_HAA" type="hinge" axis="1 0 0"/>
        <inertial pos="0.020121043774167506 0 0.014905726380061502" mass="1.2324010000000003" fullinertia="0.00027381713524003042 0.00077276338032726088 0.00049894724508723048 0 -0.00036962079557610183 0"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0.040242120201765354 0 0.029811476949876955" rgba="0.7 0.7 0.7 1"/>
        <body name="HR_femur" pos="0 0 0">
          <joint name="HR_H" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.099671286365988515" mass="0.432" fullinertia="0.0014832000000000003 0.0014832000000000003 8.6399999999999999e-05 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.2206212181500707e-17 0 -0.19934257273197703" rgba="0.7 0.7 0.7 1"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 -0.060075442419776318 0 -0.19934257273197703" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_tibia" pos="1.2206212181500707e-17 0 -0.19934257273197703">
            <joint name="HR_K" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.08038478230461496" mass="0.28799999999999998" fullinertia="0.00064320000000000002 0.00064320000000000002 5.7599999999999997e-05 0 0 0"/>
            <geom type="capsule" size="0.015" fromto="0 0 0 9.8442966349503506e-18 0 -0.16076956460922992" rgba="0.7 0.7 0.7 1"/>
            <site name="HR_knee_lever" pos="4.2694907576411068e-18 0 0.069726075479292354" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 4.2694907576411068e-18 0 0.069726075479292354" rgba="0.8 0.6 0.3 1"/>
            <body name="HR_foot" pos="9.8442966349503506e-18 0 -0.16076956460922992">
              <joint name="HR_P" type="hinge" axis="0 -1 0"/>
              <inertial pos="0 0 -0.099943931329396551" mass="0.192" fullinertia="0.00065920000000000019 0.00065920000000000019 3.8400000000000005e-05 0 0 0"/>
              <site name="HR_ankle_lever" pos="-0.061020269693595378 0 -7.4728277963369816e-18" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 -0.061020269693595378 0 -7.4728277963369816e-18" rgba="0.8 0.6 0.3 1"/>
              <site name="HR_foot" pos="1.2239601559674835e-17 0 -0.1998878626587931" size="0.01"/>
              <geom type="capsule" size="0.012" fromto="0 0 0 1.2239601559674835e-17 0 -0.1998878626587931" rgba="0.8 0.6 0.3 1"/>
              <geom name="HR_foot" type="sphere" size="0.02" pos="1.2239601559674835e-17 0 -0.1998878626587931" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
            </body>
          </body>
          <body name="HR_lower_coupler" pos="-0.060075442419776318 0 -0.19934257273197703">
            <joint name="HR_E" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.079882794695354448" mass="0.081600000000000006" fullinertia="0.00018223999999999999 0.00018223999999999999 1.6320000000000003e-05 0 0 0"/>
            <site name="HR_lower_coupler_end" pos="9.7828208830610996e-18 0 -0.1597655893907089" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 9.7828208830610996e-18 0 -0.1597655893907089" rgba="0.8 0.6 0.3 1"/>
          </body>
        </body>
        <body name="HR_crank" pos="0.040242120201765354 0 0.029811476949876955">
          <joint name="HR_T" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.035630032711371086" mass="0.048000000000000001" fullinertia="1.9200000000000003e-05 1.9200000000000003e-05 9.6000000000000013e-06 0 0 0"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 4.3634205513496089e-18 0 -0.071260065422742172" rgba="0.7 0.7 0.7 1"/>
          <body name="HR_upper_coupler" pos="4.3634205513496089e-18 0 -0.071260065422742172">
            <joint name="HR_C" type="hinge" axis="0 -1 0"/>
            <inertial pos="0 0 -0.10036374272242624" mass="0.096000000000000002" fullinertia="0.0003296000000000001 0.0003296000000000001 1.9200000000000003e-05 0 0 0"/>
            <site name="HR_upper_coupler_end" pos="1.2291013627546776e-17 0 -0.20072748544485247" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.2291013627546776e-17 0 -0.20072748544485247" rgba="0.8 0.6 0.3 1"/>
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
    <key name="home" qpos="0 0 0.47999999999999998 1 0 0 0 0 -0.6068849106766957 1.2137698213533912 0 -0.6068849106766957 1.2137698213533912 0 0.43538397488664443 -1.4405989461842106 1.2666251514813434 -1.5062179526800301 1.9192698801521091 -1.7403467264340045 0 0.43538397488664365 -1.4405989461842101 1.2666251514813447 -1.5062179526800292 1.9192698801521075 -1.7403467264340036" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
