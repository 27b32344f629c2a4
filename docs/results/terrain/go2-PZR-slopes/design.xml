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
          <inertial pos="-0.0034168778935990004 -0.023168282665596254 -0.024406523638606268" mass="1.0301368844969132" fullinertia="0.0034555479218041016 0.0034679893126649758 0.00091046480320499138 7.4295060050098553e-05 -0.00020100896342999141 0.00056110753078166225"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.065517960862821e-17 0 -0.17401228853979386" rgba="0.7 0.7 0.7 1"/>
          <site name="FL_calf_rotor" pos="0 -0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="FL_calf" pos="1.065517960862821e-17 0 -0.17401228853979386">
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041744369859607914 -0.0007427146097284265 -0.11489765340524317" mass="0.16789691316532301" fullinertia="0.00083177682682571412 0.00084927288626602648 3.7867433906057577e-05 4.4517285073944687e-07 -1.7267766561685699e-06 8.1289090483675251e-06"/>
            <site name="FL_foot" pos="1.08317792711109e-17 0 -0.17689637989749218" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.08317792711109e-17 0 -0.17689637989749218" rgba="0.8 0.6 0.3 1"/>
            <geom name="FL_foot" type="sphere" size="0.021999999999999999" pos="1.08317792711109e-17 0 -0.17689637989749218" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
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
          <inertial pos="-0.0034168778935990004 0.023168282665596254 -0.024406523638606268" mass="1.0301368844969132" fullinertia="0.0034555479218041016 0.0034679893126649758 0.00091046480320499138 -7.4295060050098553e-05 -0.00020100896342999141 -0.00056110753078166225"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.065517960862821e-17 0 -0.17401228853979386" rgba="0.7 0.7 0.7 1"/>
          <site name="FR_calf_rotor" pos="0 0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="FR_calf" pos="1.065517960862821e-17 0 -0.17401228853979386">
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0041744369859607914 0.0007427146097284265 -0.11489765340524317" mass="0.16789691316532301" fullinertia="0.00083177682682571412 0.00084927288626602648 3.7867433906057577e-05 -4.4517285073944687e-07 -1.7267766561685699e-06 -8.1289090483675251e-06"/>
            <site name="FR_foot" pos="1.08317792711109e-17 0 -0.17689637989749218" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.08317792711109e-17 0 -0.17689637989749218" rgba="0.8 0.6 0.3 1"/>
            <geom name="FR_foot" type="sphere" size="0.021999999999999999" pos="1.08317792711109e-17 0 -0.17689637989749218" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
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
          <inertial pos="-0.0034122359451149394 -0.023180756350693797 -0.023995536331406012" mass="1.0155476021210827" fullinertia="0.0033144537494737133 0.003327411324607967 0.00089740786415193796 7.3186580434995383e-05 -0.00019493839741893692 0.00054415002028165176"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0490005523289323e-17 0 -0.17131479101717939" rgba="0.7 0.7 0.7 1"/>
          <site name="RL_calf_rotor" pos="0 -0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 -0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="RL_calf" pos="1.0490005523289323e-17 0 -0.17131479101717939">
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0042019949376915942 -0.0007476177124542537 -0.11772920848568202" mass="0.17151731746982826" fullinertia="0.00089864127188520287 0.00091661336318473688 3.8647115840591207e-05 4.5424071126948942e-07 -1.5225888028203381e-06 8.5416674028875991e-06"/>
            <site name="RL_foot" pos="1.1138396681398901e-17 0 -0.18190382221476245" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.1138396681398901e-17 0 -0.18190382221476245" rgba="0.8 0.6 0.3 1"/>
            <geom name="RL_foot" type="sphere" size="0.021999999999999999" pos="1.1138396681398901e-17 0 -0.18190382221476245" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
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
          <inertial pos="-0.0034122359451149394 0.023180756350693797 -0.023995536331406012" mass="1.0155476021210827" fullinertia="0.0033144537494737133 0.003327411324607967 0.00089740786415193796 -7.3186580434995383e-05 -0.00019493839741893692 -0.00054415002028165176"/>
          <geom type="capsule" size="0.015" fromto="0 0 0 1.0490005523289323e-17 0 -0.17131479101717939" rgba="0.7 0.7 0.7 1"/>
          <site name="RR_calf_rotor" pos="0 0.03234999999999999 0" size="0.01"/>
          <geom type="capsule" size="0.012" fromto="0 0 0 0 0.03234999999999999 0" rgba="0.8 0.6 0.3 1"/>
          <body name="RR_calf" pos="1.0490005523289323e-17 0 -0.17131479101717939">
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227000000000001 -0.83775999999999995" limited="true"/>
            <inertial pos="0.0042019949376915942 0.0007476177124542537 -0.11772920848568202" mass="0.17151731746982826" fullinertia="0.00089864127188520287 0.00091661336318473688 3.8647115840591207e-05 -4.5424071126948942e-07 -1.5225888028203381e-06 -8.5416674028875991e-06"/>
            <site name="RR_foot" pos="1.1138396681398901e-17 0 -0.18190382221476245" size="0.01"/>
            <geom type="capsule" size="0.012" fromto="0 0 0 1.1138396681398901e-17 0 -0.18190382221476245" rgba="0.8 0.6 0.3 1"/>
            <geom name="RR_foot" type="sphere" size="0.021999999999999999" pos="1.1138396681398901e-17 0 -0.18190382221476245" contype="0" conaffinity="1" condim="3" friction="0.7 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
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
    <key name="home" qpos="0 0 0.32000000000000001 1 0 0 0 0 0.56141430517700175 -1.1126074450695356 0 0.56141430517700175 -1.1126074450695356 0 0.58608565598981477 -1.1339985011681113 0 0.58608565598981477 -1.1339985011681113" qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
