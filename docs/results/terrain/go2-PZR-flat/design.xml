<mujoco model="go2">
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
      <geom name="torso" type="box" size="0.19786773233606858 0.085429834822330533 0.057375479082092701" rgba="0.3 0.4 0.6 1"/>
      <inertial pos="0.020079174385048779 0 -0.0051034885254912727" mass="7.2770000000000019" fullinertia="0.025715177423716526 0.10295388328826093 0.11264519436454472 0.00012166000000000336 0.001523257166511083 -3.1200000000090612e-05"/>
      <site name="FL_hip_rotor" pos="0.11215 0.04675 0" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 0.11215 0.04675 0" rgba="0.8 0.6 0.3 1"/>
      <site name="FR_hip_rotor" pos="0.11215 -0.04675 0" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 0.11215 -0.04675 0" rgba="0.8 0.6 0.3 1"/>
      <site name="RL_hip_rotor" pos="-0.11215 0.04675 1.3734413852437566e-17" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 -0.11215 0.04675 1.3734413852437566e-17" rgba="0.8 0.6 0.3 1"/>
      <site name="RR_hip_rotor" pos="-0.11215 -0.04675 1.3734413852437566e-17" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 -0.11215 -0.04675 1.3734413852437566e-17" rgba="0.8 0.6 0.3 1"/>
      <site name="imu" pos="-0.025569999999999999 0 0.042320000000000003" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 -0.025569999999999999 0 0.042320000000000003" rgba="0.8 0.6 0.3 1"/>
      <site name="radar" pos="0.28944999999999999 0 -0.046824999999999992" size="0.01"/>
      <geom type="capsule" size="0.012" fromto="0 0 0 0.28944999999999999 0 -0.046824999999999992" rgba="0.8 0.6 0.3 1"/>
      <body name="FL_hip" pos="0.19339999999999999 0.0465 0">
        <joint name="FL_hip_joint" type="hinge" axis="1 0 0" range="-1.0471999999999999 1.0471999999999999" limited="true"/>
        <inertial pos="-0.0047734028683181122 0.001697483702737938 -9.2816166883963517e-05" mass="0.76700000000000002" fullinertia="0.00053999151781062822 0.00099813696478559728 0.00065828474786206262 -2.1220993324640983e-06 1.0653925501955743e-06 -1.4027352647979431e-06"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0 0.095500000000000015 0" rgba="0.7 0.7 0.7 1"/>
        <site name="FL_thigh_rotor" pos="0 -0.00014999999999999736 0" size="0.01"/>
        <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.00014999999999999736 0" rgba="0.8 0.6 0.3 1"/>
        <body name="FL_thigh" pos="0 0.095500000000000015 0">
          <joint name="FL_thigh_joint" type="hinge" axis="0 1 0" range="-1.5708 3.4906999999999999" limited="true"/>
          <inertial pos="-0.0034131010080492067 -0.023178431783183271 -0.024071235333814799" mass="1.0182350150841386" fullinertia="0.0033401312517154814 0.0033529937226350675 0.00089981303977142819 7.3390776421768255e-05 -0.00019604965602923631 0.00054725419168968111"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0520431350048012e-17 0 -0.17181168247649439" rgba="0.7 0.7 0.7 1"/>
          <site name="FL_calf_rotor" pos="0 -0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="FL_calf" pos="1.0520431350048012e-17 0 -0.17181168247649439">
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041645137919352621 -0.00074094907794468746 -0.11390579139799377" mass="0.16663040528754158" fullinertia="0.00080918721903980035 0.00082651669062915284 3.7594617748661543e-05 4.4198965994877895e-07 -1.7940057517908115e-06 7.9867279655445759e-06"/>
            <site name="FL_foot" pos="1.0724516840472575e-17 0 -0.17514465146913219" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0724516840472575e-17 0 -0.17514465146913219" rgba="0.8 0.6 0.3 1"/>
            <geom name="FL_foot" type="sphere" size="0.021999999999999999" pos="1.0724516840472575e-17 0 -0.17514465146913219" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.19339999999999999 -0.0465 0">
        <joint name="FR_hip_joint" type="hinge" axis="1 0 0" range="-1.0471999999999999 1.0471999999999999" limited="true"/>
        <inertial pos="-0.0047734028683181122 -0.001697483702737938 -9.2816166883963517e-05" mass="0.76700000000000002" fullinertia="0.00053999151781062822 0.00099813696478559728 0.00065828474786206262 2.1220993324640983e-06 1.0653925501955743e-06 1.4027352647979431e-06"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0 -0.095500000000000015 0" rgba="0.7 0.7 0.7 1"/>
        <site name="FR_thigh_rotor" pos="0 0.00014999999999999736 0" size="0.01"/>
        <geom type="capsule" size="0.012" fromto="0 0 0 0 0.00014999999999999736 0" rgba="0.8 0.6 0.3 1"/>
        <body name="FR_thigh" pos="0 -0.095500000000000015 0">
          <joint name="FR_thigh_joint" type="hinge" axis="0 1 0" range="-1.5708 3.4906999999999999" limited="true"/>
          <inertial pos="-0.0034131010080492067 0.023178431783183271 -0.024071235333814799" mass="1.0182350150841386" fullinertia="0.0033401312517154814 0.0033529937226350675 0.00089981303977142819 -7.3390776421768255e-05 -0.00019604965602923631 -0.00054725419168968111"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0520431350048012e-17 0 -0.17181168247649439" rgba="0.7 0.7 0.7 1"/>
          <site name="FR_calf_rotor" pos="0 0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="FR_calf" pos="1.0520431350048012e-17 0 -0.17181168247649439">
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041645137919352621 0.00074094907794468746 -0.11390579139799377" mass="0.16663040528754158" fullinertia="0.00080918721903980035 0.00082651669062915284 3.7594617748661543e-05 -4.4198965994877895e-07 -1.7940057517908115e-06 -7.9867279655445759e-06"/>
            <site name="FR_foot" pos="1.0724516840472575e-17 0 -0.17514465146913219" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0724516840472575e-17 0 -0.17514465146913219" rgba="0.8 0.6 0.3 1"/>
            <geom name="FR_foot" type="sphere" size="0.021999999999999999" pos="1.0724516840472575e-17 0 -0.17514465146913219" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.19339999999999999 0.0465 2.3684669095509809e-17">
        <joint name="RL_hip_joint" type="hinge" axis="1 0 0" range="-1.0471999999999999 1.0471999999999999" limited="true"/>
        <inertial pos="0.0047734028683181122 0.001697483702737938 -9.2816166883963517e-05" mass="0.76700000000000002" fullinertia="0.00053999151781062822 0.00099813696478559728 0.00065828474786206262 2.1220993324640983e-06 -1.0653925501955743e-06 -1.4027352647979431e-06"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0 0.095500000000000015 0" rgba="0.7 0.7 0.7 1"/>
        <site name="RL_thigh_rotor" pos="0 -0.00014999999999999736 0" size="0.01"/>
        <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.00014999999999999736 0" rgba="0.8 0.6 0.3 1"/>
        <body name="RL_thigh" pos="0 0.095500000000000015 0">
          <joint name="RL_thigh_joint" type="hinge" axis="0 1 0" range="-0.52359999999999995 4.5378999999999996" limited="true"/>
          <inertial pos="-0.0034083479062098827 -0.023191204155772895 -0.023660219660589996" mass="1.0036420882982666" fullinertia="0.0032023822950606974 0.0032157613069581995 0.00088675253810194688 7.2281921523953033e-05 -0.00019005325494165964 0.00053050403605033503"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0355216004139914e-17 0 -0.16911351111764827" rgba="0.7 0.7 0.7 1"/>
          <site name="RL_calf_rotor" pos="0 -0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="RL_calf" pos="1.0355216004139914e-17 0 -0.16911351111764827">
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041877320279156399 -0.0007450800597112692 -0.11624931147444266" mass="0.16962426117118756" fullinertia="0.00086325262648079683 0.00088097583885160882 3.8239464778510821e-05 4.4950498284317774e-07 -1.6315777685541777e-06 8.3246738840169989e-06"/>
            <site name="RL_foot" pos="1.0978070935709035e-17 0 -0.17928550408742172" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0978070935709035e-17 0 -0.17928550408742172" rgba="0.8 0.6 0.3 1"/>
            <geom name="RL_foot" type="sphere" size="0.021999999999999999" pos="1.0978070935709035e-17 0 -0.17928550408742172" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.19339999999999999 -0.0465 2.3684669095509809e-17">
        <joint name="RR_hip_joint" type="hinge" axis="1 0 0" range="-1.0471999999999999 1.0471999999999999" limited="true"/>
        <inertial pos="0.0047734028683181122 -0.001697483702737938 -9.2816166883963517e-05" mass="0.76700000000000002" fullinertia="0.00053999151781062822 0.00099813696478559728 0.00065828474786206262 -2.1220993324640983e-06 -1.0653925501955743e-06 1.4027352647979431e-06"/>
        <geom type="capsule" size="0.015" fromto="0 0 0 0 -0.095500000000000015 0" rgba="0.7 0.7 0.7 1"/>
        <site name="RR_thigh_rotor" pos="0 0.00014999999999999736 0" size="0.01"/>
        <geom type="capsule" size="0.012" fromto="0 0 0 0 0.00014999999999999736 0" rgba="0.8 0.6 0.3 1"/>
        <body name="RR_thigh" pos="0 -0.095500000000000015 0">
          <joint name="RR_thigh_joint" type="hinge" axis="0 1 0" range="-0.52359999999999995 4.5378999999999996" limited="true"/>
          <inertial pos="-0.0034083479062098827 0.023191204155772895 -0.023660219660589996" mass="1.0036420882982666" fullinertia="0.0032023822950606974 0.0032157613069581995 0.00088675253810194688 -7.2281921523953033e-05 -0.00019005325494165964 -0.00053050403605033503"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0355216004139914e-17 0 -0.16911351111764827" rgba="0.7 0.7 0.7 1"/>
          <site name="RR_calf_rotor" pos="0 0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="RR_calf" pos="1.0355216004139914e-17 0 -0.16911351111764827">
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041877320279156399 0.0007450800597112692 -0.11624931147444266" mass="0.16962426117118756" fullinertia="0.00086325262648079683 0.00088097583885160882 3.8239464778510821e-05 -4.4950498284317774e-07 -1.6315777685541777e-06 -8.3246738840169989e-06"/>
            <site name="RR_foot" pos="1.0978070935709035e-17 0 -0.17928550408742172" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.0978070935709035e-17 0 -0.17928550408742172" rgba="0.8 0.6 0.3 1"/>
            <geom name="RR_foot" type="sphere" size="0.021999999999999999" pos="1.0978070935709035e-17 0 -0.17928550408742172" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>

  </equality>
  <actuator>
    <motor name="FL_hip_joint" joint="FL_hip_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="FL_thigh_joint" joint="FL_thigh_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="FL_calf_joint" joint="FL_calf_joint" ctrlrange="-45.43 45.43" ctrllimited="true"/>
    <motor name="FR_hip_joint" joint="FR_hip_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="FR_thigh_joint" joint="FR_thigh_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="FR_calf_joint" joint="FR_calf_joint" ctrlrange="-45.43 45.43" ctrllimited="true"/>
    <motor name="RL_hip_joint" joint="RL_hip_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="RL_thigh_joint" joint="RL_thigh_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="RL_calf_joint" joint="RL_calf_joint" ctrlrange="-45.43 45.43" ctrllimited="true"/>
    <motor name="RR_hip_joint" joint="RR_hip_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="RR_thigh_joint" joint="RR_thigh_joint" ctrlrange="-23.699999999999999 23.699999999999999" ctrllimited="true"/>
    <motor name="RR_calf_joint" joint="RR_calf_joint" ctrlrange="-45.43 45.43" ctrllimited="true"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0 0.32000000000000001 1 0 0 0 0 0.54343874993443597 -1.0754207297306866 0 0.54343874993443597 -1.0754207297306866 0 0.56253796191672689 -1.0896915046740487 0 0.56253796191672689 -1.0896915046740487" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
