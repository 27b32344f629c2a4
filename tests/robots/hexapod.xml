<!-- A hexapod written for the tests (issue 29: N legs): a 0.6 m trunk, six three-hinge legs
     (HAA about x, HFE and KFE about y) in three pairs, L1 R1 front to L3 R3 hind, 16 cm thigh and
     shank, 20 mm sphere feet, 20 N m motors. 11.4 kg in all. -->
<mujoco model="hexapod">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.3">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="5.1" diaginertia="0.03 0.16 0.18"/>
      <geom type="box" size="0.3 0.1 0.04" contype="0" conaffinity="0"/>
      <body name="L1_hip" pos="0.25 0.1 0">
        <joint name="L1_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="L1_thigh" pos="0 0.06 0">
          <joint name="L1_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="L1_shank" pos="0 0 -0.16">
            <joint name="L1_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="L1_foot" pos="0 0 -0.16"/>
            <geom name="L1_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
      <body name="R1_hip" pos="0.25 -0.1 0">
        <joint name="R1_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 -0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 -0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="R1_thigh" pos="0 -0.06 0">
          <joint name="R1_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="R1_shank" pos="0 0 -0.16">
            <joint name="R1_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="R1_foot" pos="0 0 -0.16"/>
            <geom name="R1_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
      <body name="L2_hip" pos="0.0 0.1 0">
        <joint name="L2_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="L2_thigh" pos="0 0.06 0">
          <joint name="L2_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="L2_shank" pos="0 0 -0.16">
            <joint name="L2_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="L2_foot" pos="0 0 -0.16"/>
            <geom name="L2_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
      <body name="R2_hip" pos="0.0 -0.1 0">
        <joint name="R2_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 -0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 -0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="R2_thigh" pos="0 -0.06 0">
          <joint name="R2_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="R2_shank" pos="0 0 -0.16">
            <joint name="R2_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="R2_foot" pos="0 0 -0.16"/>
            <geom name="R2_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
      <body name="L3_hip" pos="-0.25 0.1 0">
        <joint name="L3_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="L3_thigh" pos="0 0.06 0">
          <joint name="L3_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="L3_shank" pos="0 0 -0.16">
            <joint name="L3_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="L3_foot" pos="0 0 -0.16"/>
            <geom name="L3_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
      <body name="R3_hip" pos="-0.25 -0.1 0">
        <joint name="R3_haa" axis="1 0 0" range="-0.8 0.8"/>
        <inertial pos="0 -0.04 0" mass="0.4" diaginertia="4e-4 4e-4 4e-4"/>
        <geom type="capsule" fromto="0 0 0 0 -0.06 0" size="0.02" contype="0" conaffinity="0"/>
        <body name="R3_thigh" pos="0 -0.06 0">
          <joint name="R3_hfe" axis="0 1 0" range="-2.5 2.5"/>
          <inertial pos="0 0 -0.08" mass="0.5" diaginertia="1.2e-3 1.2e-3 1e-4"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.015" contype="0" conaffinity="0"/>
          <body name="R3_shank" pos="0 0 -0.16">
            <joint name="R3_kfe" axis="0 1 0" range="-2.8 0"/>
            <inertial pos="0 0 -0.08" mass="0.15" diaginertia="4e-4 4e-4 2e-5"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.16" size="0.01" contype="0" conaffinity="0"/>
            <site name="R3_foot" pos="0 0 -0.16"/>
            <geom name="R3_foot" type="sphere" size="0.02" pos="0 0 -0.16"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="L1_haa" joint="L1_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L1_hfe" joint="L1_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L1_kfe" joint="L1_kfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R1_haa" joint="R1_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R1_hfe" joint="R1_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R1_kfe" joint="R1_kfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L2_haa" joint="L2_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L2_hfe" joint="L2_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L2_kfe" joint="L2_kfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R2_haa" joint="R2_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R2_hfe" joint="R2_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R2_kfe" joint="R2_kfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L3_haa" joint="L3_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L3_hfe" joint="L3_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="L3_kfe" joint="L3_kfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R3_haa" joint="R3_haa" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R3_hfe" joint="R3_hfe" ctrllimited="true" ctrlrange="-20 20"/>
    <motor name="R3_kfe" joint="R3_kfe" ctrllimited="true" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
