# nhms-tune config/tune/casc-lugre.yaml: casc-lugre, worst MPA 0-9 over the cases, seed 1, 64 evaluations after the start;
# best objective 0.0005325150431194053 (feasible). Use: nhms-run --config THIS, nhms-sweep with controller_config: THIS.
# Controller configuration for nhms-ctrl / nhms-run (docs/control.md). SI units throughout.
# Every key is required; an unknown, missing, non-numeric, non-finite or out-of-range value is
# refused with one line naming the key (exit code 2).

control_period: 0.005   # s, T: 200 Hz, the sensor-to-command period of the whole loop
bessel_cutoff: 150      # rad/s, trajectory initialisation: 12th-order Bessel, phase-normalised

# The setpoint scenario accepts targets with |target| <= stroke - margin; others are refused and
# counted (docs/control.md "Setpoints"). nhms-ctrl loads no model, so the stroke is given here;
# nhms-run --scenario setpoint, which loads both, refuses a stroke beyond the model's.
setpoint:
  stroke: 0.05         # m, half-width of the piston's joint range (models/nhms.xml: -0.05 .. 0.05)
  margin: 0.002        # m, kept clear of each end stop; no adaptation (casc, bs2) beyond either

# What the controller designer knows of the plant: the defaults of docs/model.md (models/nhms.xml).
nominal_plant:
  mass: 41             # M, kg
  area: 946.0e-6       # A, m^2
  stiffness: 65000     # k, N/m
  damping: 500         # d, N s/m
  sigma0: 5880         # N/m
  sigma1: 108          # N s/m
  sigma2: 500          # N s/m
  f_coulomb: 100       # F_c, N
  f_static: 200        # F_s, N
  v_stribeck: 0.001    # v_s, m/s

# What the controller designer knows of the valve and the chambers, the defaults of docs/model.md
# (models/nhms.xml), symmetric chambers at mid stroke (V0 = V_A0 = V_B0). One section for every
# controller: casc's velocity feed-forward is derived from it, casc-ff's feed-forward inverts it,
# bs2's law is built on it. The seed gives no model error for these.
nominal_hydraulics:
  u_max: 10                 # V, valve input range; the controllers clamp to +-u_max. The sim's
                            # command gate uses the model's: nhms-run refuses another value (exit 2)
  flow_gain: 3.56e-7        # K_v, m^3/(s sqrt(Pa)) at full opening
  supply_pressure: 100e5    # p_S, Pa
  volume: 1.2e-3            # V0, m^3
  bulk_modulus: 7.0e8       # beta, Pa
  leakage: 2e-12            # C_l, m^3/(s Pa)
  spool_omega: 502.655      # w_sp, rad/s (2 pi 80 Hz)
  spool_zeta: 0.7           # zeta_sp
  overlap: 0.02             # x_ov, share of the spool stroke with no flow (casc's gain estimator)

# The controller's model is nominal x factor (seed section 4: M* = 0.9 M, A* = 1.1 A, ...).
model_error:
  mass: 0.9
  area: 1.1
  stiffness: 0.8
  damping: 0.8
  sigma0: 0.8
  sigma1: 1.2
  sigma2: 0.9

# CASC: casc-lugre and casc share these; tuned on the real plant at 200 Hz on the paper
# scenario and the robustness cases (docs/control.md "Tuning history": methods, scans, numbers).
casc:
  backstepping:
    l1: 126.14457640420244  # nhms-tune (was 100); 1/s (seed: 70); 110 with L2 85 loses beta x0.5
    l2: 108.30248601527806  # nhms-tune (was 70); 1/s, seed section 4
    # L1 scheduled on the estimated beta ratio theta_b (docs/control.md "L1 on the estimated beta")
    l1_schedule:
      l1_low: 60              # 1/s
      bulk_ratio: [0.6, 0.9]  # theta_b where L1 leaves l1_low, where it reaches l1
  # Hold at rest, casc-lugre, casc and casc-ff (docs/control.md "Quiet at rest")
  rest_hold:
    zone: 5.0e-6              # m: holds engage within 5 um
    release: 1.0e-5           # m: ... and release beyond 10 um (hysteresis)
    reference_rate: 1.0e-5    # m/s: the Bessel-filtered reference counts as still
    approach: 1.0e-4          # m: observers hold within 0.1 mm (zf0 integrates -L1 z1 at v = 0)
    integral_share: 0         # K_I x 0 holding: the valve rests in its overlap, nothing ramps
    overlap_blend: 2000       # Pa: within approach, not holding, u steps the overlap's rest by
                              # tanh((p_Ld - p_L) / 2 kPa) instead of K_I ramping through it
    # Settled (within approach for settle_time), the velocity from the position's difference over
    # the period (its share) and the PID's p_L from an observer on the chamber model: with the
    # realistic sensors their noise, not the load, had moved a held load 40-60 um
    settle_time: 0.2          # s
    difference_velocity: 1
    pressure_observer_rate: 10  # 1/s: the estimate's error decays as exp(-10 t)
  # Adaptation, gains normalised by the regressors' scales (docs/control.md "Adaptation as built")
  adaptation:
    scales:                   # what "large" is for each regressor and for z2
      position: 0.01          # m: the paper's steps and sine
      velocity: 0.1           # m/s: the sine's peak is 0.17 m/s
      acceleration: 10        # m/s^2: the sine's peak is 5.4 m/s^2
      bristle: 0.03           # m: F_s / sigma_0, the bristle's largest deflection
      # the bias: regressor 1, its scale F_s*/M* (5.4 m/s^2), fixed, not a key
    gains:                    # normalised, 1/s
      # theta: 3 and more drift (the inner loop's lag looks like a stiffness)
      theta: [0.05, 0.03]
      # rho: 2.1e4 in SI (0.28: rho_hat took the paper scenario's 9 s from its prior to M/A; 0.7
      # and more: casc-lugre loses two 45 mm holds of steps.csv)
      rho: 0.6
      beta0: 3                # 0.3 .. 3 alike within 1 %
      beta1: 1.42             # 500 in SI (the seed's 50: 0.14); 0.14 .. 14 within 5 % MPA
      # bias: F_bias/M*, a constant force (friction's mean, load offsets), from 0
      bias: 4
    # Boxes, [lower, upper] x the prior: rho within the seed's +-20 % model error
    bounds:
      theta_stiffness: [0.1, 5]
      theta_damping: [0.1, 5]
      rho: [0.8, 1.25]
      beta0: [0.2, 3]
      # beta1 above 1.5 cancels damping a heavy load needs (docs/control.md "Tuning history")
      beta1: [0.2, 1.5]
      bias: 1.5               # |F_bias| <= 1.5 F_s* (x F_s*/M*, symmetric about 0)
    bias_dead_zone: 1.0e-5    # m: with rest_hold (60 um before it: casc stopped 20 um off)
  # Inner loop: u = k_v v + K_P e + K_I int e + K_D de/dt, e = p_Ld - p_L (Pa); k_v derived
  pid:
    kp: 1.3638753875880356e-06  # nhms-tune (was 1.35e-6); V/Pa (was 1e-6: pressure-loop crossover ~125 rad/s)
    ki: 6.653053946980826e-05  # nhms-tune (was 1.0e-4); V/(Pa s) (was 1.5e-4; 1.5e-4 loses beta x1.5 and spool x0.5)
    kd: 0                      # V s/Pa
    derivative_filter: 0.0025  # s, time constant of the derivative's low-pass (with kd > 0)
  # The pressure loop's gain and the spool's lag estimated online (docs/control.md "Inner loop:
  # the gain it knows"); initial_covariance 0 switches it off (the fixed PID).
  pressure_gain_estimator:
    filter_rate: 50           # 1/s, lambda of the filter on both sides of the chamber equation
    forgetting_time: 2        # s, RLS forgetting factor exp(-T / 2 s)
    initial_covariance: 1e4   # P_0 on theta (dimensionless); its trace caps P's
    bounds: [0.3, 3]          # theta_q and theta_b, x nominal
    lag_bounds: [-0.005, 0.02]  # s, the spool's lag behind the model's
    raise_exponent: 0.5       # theta_q < 1 raises K_P, K_D by theta_q^-0.5 only (K_I not)
    lag_proportional: 100     # 1/s: K_P, K_D / (1 + 100 lag), the lag in s (>= 0)
    lag_integral: 400         # 1/s: K_I / (1 + 400 lag)
    min_opening: 0.05         # filtered |x_v| (share of full opening) below which theta holds

# pi: u = K_P (y_r - y) + K_I int (y_r - y); K_P 400 keeps gain margin ~2 (docs/control.md)
pi:
  kp: 400                      # V/m
  ki: 3000                     # V/(m s)

# bs2: full adaptive backstepping to the voltage (docs/bs2.md), five steps:
# position, velocity, load pressure, valve flow, spool rate. Its mechanical model is
# model_error x nominal_plant (M*, A*, k*, d*, sigma2*; viscous friction only); valve, chambers
# and spool are nominal_hydraulics'. The spool is not measured: it is propagated with the exact
# ZOH model of nominal_hydraulics' spool.
bs2:
  control_period: 0.005       # s, its own (nhms-run and nhms-ctrl run it at this period)
  sign_width: 0.01            # eps of the smooth sign tanh(x_v / eps) in the flow (spool units)
  gains:                      # 1/s; L1 = L2 = 70 as the seed, L3..L5 near the hydraulic and
    l1: 70                    # spool scales (docs/bs2.md)
    l2: 70
    l3: 150
    l4: 300
    l5: 500
    lyapunov_rate: 200        # 1/s, lambda of the weights c3 = (b / lambda)^2, ... (docs/bs2.md)
  # theta = k/M by Krstic's tuning functions, the gain normalised as CASC's: the SI gain is
  # theta x (k*/M*) / (position_scale velocity_scale).
  adaptation:
    position_scale: 0.01      # m
    velocity_scale: 0.1       # m/s
    theta: 0.5                # 1/s
    theta_bounds: [0.5, 2]    # x k*/M* (docs/bs2.md)

# casc-ff: casc-lugre with the model-based pressure feed-forward (docs/control.md "casc-ff");
# the adaptation, the gain estimator and the hydraulic data are casc's.
casc_ff:
  backstepping:
    # 1/s, scheduled on theta_b as casc's
    l1: 140
    l2: 70                    # 1/s
    l1_schedule:              # as casc's (its comment); l1_low 80: 1 of the 64 corners lost
      l1_low: 70              # 1/s
      bulk_ratio: [0.6, 0.9]
  pid:                        # e = p_Ld - p_L, Pa; no k_v v: u_ff carries the load flow
    kp: 1.35e-6               # V/Pa
    ki: 1.0e-4                # V/(Pa s)
    kd: 0                     # V s/Pa
    derivative_filter: 0.0025 # s
  # s: u_ff asks for the flow needed this long ahead (docs/control.md "One spool lag ahead"), plus
  # the spool lag the gain estimator sees beyond the model's; the nominal spool's is 2.8 ms
  feedforward_lead: 0.0035
  # L2 raised on a load heavier than the model's, from a mass estimated on the measured p_L, and
  # not on soft oil: gated by L1's schedule on theta_b (docs/control.md "A heavy load")
  heavy_load:
    l2: 110                 # 1/s, L2 from mass_ratio's upper end (the paper's M x4: 5.6e-4 m at 70)
    mass_ratio: [1.5, 3.5]  # M_hat / M*: where L2 leaves casc_ff's l2, where it reaches this
    filter_rate: 30         # 1/s, lambda of the estimate's filter lambda^2 / (s + lambda)^2
    forgetting_time: 5      # s
