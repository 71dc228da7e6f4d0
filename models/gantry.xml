<!--
  A small gantry of two hydraulic axes (docs/model.md, "Cylinders"): a carriage on the horizontal
  slide joint "x" carries a head on the vertical slide joint "z". Each axis is one cylinder of
  nhms's valve, chambers and LuGre friction: cylinder "x_axis" on joint "x", cylinder "z_axis"
  on joint "z". Each cylinder's parts are named after it, "x_axis/spool_position", ..., and so are
  its parameters, "x_axis/area", ...; its load is its joint's (the x axis moves carriage and head,
  150 kg; the z axis the head, 50 kg, against gravity).

  The cylinders are those of models/nhms.xml but for what an axis of a machine needs: no spring
  (stiffness 0), a longer stroke, and on the vertical axis a tight piston (no leakage: with
  leakage C_l a load held by closed valve lands sinks at C_l p_L / A) with low-friction seals.

  It runs open loop (README, "A machine of your own"): input columns t,x_axis,z_axis (V), output
  columns x_axis/y, ..., z_axis/y, ... The closed-loop programs drive one cylinder and refuse it.
-->
<mujoco model="gantry">
  <compiler angle="radian"/>

  <!-- As models/nhms.xml: RK4 at 0.25 ms, nothing collides, MuJoCo's actuator stage off (the
       plugins write their states' rates). Gravity is MuJoCo's default, -9.81 m/s^2 along z. -->
  <option timestep="2.5e-4" integrator="RK4">
    <flag contact="disable" actuation="disable"/>
  </option>

  <custom>
    <!-- Cylinder x_axis: the horizontal axis -->
    <numeric name="x_axis/area" data="946e-6"/>             <!-- A, m^2 -->
    <numeric name="x_axis/volume_a0" data="1.2e-3"/>        <!-- V_A0, m^3 at y = 0 -->
    <numeric name="x_axis/volume_b0" data="1.2e-3"/>        <!-- V_B0, m^3 at y = 0 -->
    <numeric name="x_axis/bulk_modulus" data="7.0e8"/>      <!-- beta, Pa -->
    <numeric name="x_axis/leakage" data="2e-12"/>           <!-- C_l, m^3/(s Pa) -->
    <numeric name="x_axis/u_max" data="10"/>                <!-- V -->
    <numeric name="x_axis/spool_omega" data="502.655"/>     <!-- w_sp, rad/s -->
    <numeric name="x_axis/spool_zeta" data="0.7"/>
    <numeric name="x_axis/overlap" data="0.02"/>            <!-- x_ov, fraction of spool stroke -->
    <numeric name="x_axis/flow_gain" data="3.56e-7"/>       <!-- K_v, m^3/(s sqrt(Pa)) -->
    <numeric name="x_axis/supply_pressure" data="100e5"/>   <!-- p_S, Pa -->
    <numeric name="x_axis/tank_pressure" data="0"/>         <!-- p_T, Pa -->
    <numeric name="x_axis/transition_pressure" data="1e5"/> <!-- p_tr, Pa -->
    <numeric name="x_axis/sigma0" data="5880"/>             <!-- N/m -->
    <numeric name="x_axis/sigma1" data="108"/>              <!-- N s/m -->
    <numeric name="x_axis/sigma2" data="500"/>              <!-- N s/m -->
    <numeric name="x_axis/f_coulomb" data="100"/>           <!-- F_c, N -->
    <numeric name="x_axis/f_static" data="200"/>            <!-- F_s, N -->
    <numeric name="x_axis/v_stribeck" data="0.001"/>        <!-- v_s, m/s -->

    <!-- Cylinder z_axis: the vertical axis, tight piston and low-friction seals -->
    <numeric name="z_axis/area" data="946e-6"/>
    <numeric name="z_axis/volume_a0" data="1.2e-3"/>
    <numeric name="z_axis/volume_b0" data="1.2e-3"/>
    <numeric name="z_axis/bulk_modulus" data="7.0e8"/>
    <numeric name="z_axis/leakage" data="0"/>
    <numeric name="z_axis/u_max" data="10"/>
    <numeric name="z_axis/spool_omega" data="502.655"/>
    <numeric name="z_axis/spool_zeta" data="0.7"/>
    <numeric name="z_axis/overlap" data="0.02"/>
    <numeric name="z_axis/flow_gain" data="3.56e-7"/>
    <numeric name="z_axis/supply_pressure" data="100e5"/>
    <numeric name="z_axis/tank_pressure" data="0"/>
    <numeric name="z_axis/transition_pressure" data="1e5"/>
    <numeric name="z_axis/sigma0" data="5880"/>
    <numeric name="z_axis/sigma1" data="108"/>
    <numeric name="z_axis/sigma2" data="500"/>
    <numeric name="z_axis/f_coulomb" data="20"/>
    <numeric name="z_axis/f_static" data="30"/>
    <numeric name="z_axis/v_stribeck" data="0.001"/>
  </custom>

  <worldbody>
    <body name="carriage">
      <!-- Stroke +-0.25 m, no spring, a little damping in the guides. -->
      <joint name="x" type="slide" axis="1 0 0" stiffness="0" damping="200"
             limited="true" range="-0.25 0.25" solreflimit="0.002 1"/>
      <inertial pos="0 0 0" mass="100" diaginertia="1 1 1"/>
      <geom type="box" size="0.1 0.3 0.05" contype="0" conaffinity="0" mass="0" rgba="0.6 0.6 0.7 1"/>
      <body name="head" pos="0 0 -0.2">
        <!-- Chamber A below the piston (pushes +z, up), stroke +-0.1 m. -->
        <joint name="z" type="slide" axis="0 0 1" stiffness="0" damping="200"
               limited="true" range="-0.1 0.1" solreflimit="0.002 1"/>
        <inertial pos="0 0 0" mass="50" diaginertia="0.1 0.1 0.1"/>
        <geom type="box" size="0.05 0.05 0.1" contype="0" conaffinity="0" mass="0" rgba="0.7 0.5 0.4 1"/>
      </body>
    </body>
  </worldbody>

  <!-- Each cylinder's five plugin states, on its joint (docs/model.md, States). -->
  <actuator>
    <general name="x_axis/lugre_bristle" joint="x" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="x_axis/spool_position" joint="x" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="x_axis/spool_rate" joint="x" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="x_axis/pressure_a" joint="x" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="x_axis/pressure_b" joint="x" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="z_axis/lugre_bristle" joint="z" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="z_axis/spool_position" joint="z" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="z_axis/spool_rate" joint="z" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="z_axis/pressure_a" joint="z" dyntype="user" gainprm="0" ctrllimited="false"/>
    <general name="z_axis/pressure_b" joint="z" dyntype="user" gainprm="0" ctrllimited="false"/>
  </actuator>
</mujoco>
