<!--
  The nonlinear hydraulic-mechanical system (NHMS) of docs/model.md: a load on a
  double-rod hydraulic cylinder, driven by a proportional servo valve, with LuGre friction.

  MuJoCo steps the load (body "load" on slide joint "piston"). MuJoCo 2.2.2 has no plugin API, so
  the valve, chambers and friction live in nhms's C++ plugins (src/plant/): their five states are
  the activations of dyntype="user" actuators, so RK4 integrates all seven states together. The
  actuators only hold those states: MuJoCo's actuator stage is off, and the plugins write the
  states' rates (act_dot) and add their forces on the load to its passive force, in one
  mjcb_passive call per evaluation. Without that callback installed (e.g. in mujoco-simulate) the
  model still loads and steps, as a bare spring-damper load.

  Every value below is a default, not a constant: change it here, no recompiling.
-->
<mujoco model="nhms">
  <compiler angle="radian"/>

  <!-- The cylinder lies horizontal: gravity (default -z) is normal to the stroke. Nothing can
       touch anything (one geom, contype="0" conaffinity="0"), so collision detection is off:
       it found no contact ever and cost a sixth of every step. The actuator stage is off too:
       it computed nothing but zeros and the plugins' rates, which the plugins now write
       themselves, a fifth of the step (docs/profile.md). The step, 0.25 ms, is the largest that
       keeps the paper run and an open-loop run within 1e-7 m and 100 Pa of a 1e-6 s reference
       (docs/step_size.md). -->
  <option timestep="2.5e-4" integrator="RK4">
    <flag contact="disable" actuation="disable"/>
  </option>

  <custom>
    <!-- Cylinder and chambers -->
    <numeric name="area" data="946e-6"/>            <!-- A, m^2, both sides: seed Table 1 (946 mm^2) -->
    <numeric name="volume_a0" data="1.2e-3"/>       <!-- V_A0, m^3 at y = 0: reconstruction (dead volume + hoses) -->
    <numeric name="volume_b0" data="1.2e-3"/>       <!-- V_B0, m^3 at y = 0: reconstruction (dead volume + hoses) -->
    <numeric name="bulk_modulus" data="7.0e8"/>     <!-- beta, Pa: reconstruction (effective, incl. hoses and air) -->
    <numeric name="leakage" data="2e-12"/>          <!-- C_l, m^3/(s Pa), internal leakage: reconstruction -->

    <!-- Servo valve -->
    <numeric name="u_max" data="10"/>               <!-- u_max, V, input saturation: reconstruction -->
    <numeric name="spool_omega" data="502.655"/>     <!-- w_sp, rad/s: 2 pi 80 Hz (to the 6 digits MuJoCo writes back): reconstruction -->
    <numeric name="spool_zeta" data="0.7"/>         <!-- zeta_sp, 1: reconstruction -->
    <numeric name="overlap" data="0.02"/>           <!-- x_ov, fraction of spool stroke (2 %): reconstruction -->
    <numeric name="flow_gain" data="3.56e-7"/>      <!-- K_v, m^3/(s sqrt(Pa)): reconstruction, 40 L/min at 35 bar per land -->
    <numeric name="supply_pressure" data="100e5"/>  <!-- p_S, Pa (gauge): reconstruction -->
    <numeric name="tank_pressure" data="0"/>        <!-- p_T, Pa (gauge): reconstruction -->
    <numeric name="transition_pressure" data="1e5"/>  <!-- p_tr, Pa, laminar-turbulent transition: reconstruction -->

    <!-- LuGre friction (seed eqs. 1-3) -->
    <numeric name="sigma0" data="5880"/>            <!-- sigma_0, N/m, bristle stiffness: seed Table 1 -->
    <numeric name="sigma1" data="108"/>             <!-- sigma_1, N s/m, bristle damping: seed Table 1 -->
    <numeric name="sigma2" data="500"/>             <!-- sigma_2, N s/m, viscous friction: seed Table 1 -->
    <numeric name="f_coulomb" data="100"/>          <!-- F_c, N: seed Table 1 -->
    <numeric name="f_static" data="200"/>           <!-- F_s, N: seed Table 1 -->
    <numeric name="v_stribeck" data="0.001"/>       <!-- v_s, m/s: seed Table 1 -->

    <!-- Sensors (docs/model.md, Sensors): Gaussian noise of standard deviation *_std added, then
         rounded to whole *_quantum; 0 = off, so by default the sensors read the truth. The
         pressure values apply to p_A and p_B each. The noise repeats for a given sensor_seed (a
         whole number). Realistic values, e.g. for a robustness case: position quantum 1e-6 m
         (1 um, a typical incremental encoder or magnetostrictive transducer), velocity noise
         1e-3 m/s (1 mm/s, a velocity differentiated from that position), pressure noise 5e3 Pa
         (0.05 bar, 0.1 % of a 250 bar transducer's range class). These are optional: a model
         without them has ideal sensors. -->
    <numeric name="sensor_position_std" data="0"/>      <!-- m -->
    <numeric name="sensor_velocity_std" data="0"/>      <!-- m/s -->
    <numeric name="sensor_pressure_std" data="0"/>      <!-- Pa -->
    <numeric name="sensor_position_quantum" data="0"/>  <!-- m -->
    <numeric name="sensor_velocity_quantum" data="0"/>  <!-- m/s -->
    <numeric name="sensor_pressure_quantum" data="0"/>  <!-- Pa -->
    <numeric name="sensor_seed" data="1"/>              <!-- whole number -->
  </custom>

  <worldbody>
    <body name="load">
      <!-- y: load position, m. k = 65000 N/m and d = 500 N s/m: seed Table 1. The range is the
           cylinder stroke, +-0.05 m; the end stop is stiffer than MuJoCo's default limit
           (time constant 2 ms instead of 20 ms) so that full supply pressure presses the piston
           only tens of micrometres into it. -->
      <joint name="piston" type="slide" axis="1 0 0" stiffness="65000" damping="500"
             limited="true" range="-0.05 0.05" solreflimit="0.002 1"/>
      <!-- M = 41 kg: seed Table 1. Only the mass matters on a slide joint. -->
      <inertial pos="0 0 0" mass="41" diaginertia="0.1 0.1 0.1"/>
      <geom type="box" size="0.05 0.04 0.04" contype="0" conaffinity="0" mass="0" rgba="0.6 0.6 0.7 1"/>
    </body>
  </worldbody>

  <!-- The plugin states, held in activations. The forces, -F_f (LuGreFriction) and A p_L
       (HydraulicActuator), need no actuator: they are added to the joint's passive force, and
       nhms reports them itself (PlantState). ctrllimited is false everywhere: the valve
       saturates at u_max inside the plugin, one source of truth. -->
  <actuator>
    <!-- z, m: LuGre bristle deflection -->
    <general name="lugre_bristle" joint="piston" dyntype="user" gainprm="0" ctrllimited="false"/>
    <!-- x_v, normalised spool position; its ctrl is the valve voltage u, V -->
    <general name="spool_position" joint="piston" dyntype="user" gainprm="0" ctrllimited="false"/>
    <!-- w_v = dx_v/dt, 1/s -->
    <general name="spool_rate" joint="piston" dyntype="user" gainprm="0" ctrllimited="false"/>
    <!-- p_A, Pa (gauge), chamber A (pushes +y) -->
    <general name="pressure_a" joint="piston" dyntype="user" gainprm="0" ctrllimited="false"/>
    <!-- p_B, Pa (gauge), chamber B (pushes -y) -->
    <general name="pressure_b" joint="piston" dyntype="user" gainprm="0" ctrllimited="false"/>
  </actuator>
</mujoco>
