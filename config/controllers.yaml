# Controller configuration for nhms-ctrl / nhms-run (CONTROL.md). SI units throughout.
# Every key is required; an unknown, missing, non-numeric, non-finite or out-of-range value is
# refused with one line naming the key (exit code 2).

control_period: 0.005   # s, T: 200 Hz, the sensor-to-command period of the whole loop
bessel_cutoff: 150      # rad/s, trajectory initialisation: 12th-order Bessel, phase-normalised

# The setpoint scenario accepts targets with |target| <= stroke - margin; others are refused and
# counted in the controller state (CONTROL.md "Setpoints"). nhms-ctrl does not load the model, so
# the stroke is given here; nhms-run --scenario setpoint, which loads both, refuses a stroke beyond
# the model's.
setpoint:
  stroke: 0.05         # m, half-width of the piston's joint range (models/nhms.xml: -0.05 .. 0.05)
  margin: 0.002        # m, kept clear of each end stop

# What the controller designer knows of the plant: the defaults of MODEL.md (models/nhms.xml).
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
  u_max: 10            # V, valve input range; the inner loop and pi clamp to +-u_max

# The controller's model is nominal x factor (seed section 4: M* = 0.9 M, A* = 1.1 A, ...).
model_error:
  mass: 0.9
  area: 1.1
  stiffness: 0.8
  damping: 0.8
  sigma0: 0.8
  sigma1: 1.2
  sigma2: 0.9

# CASC: casc-lugre and casc share these. Tuned in a throwaway prototype of MODEL.md's plant
# (RK4 at 1e-4 s, zero-order hold at 5 ms, the real nhms_control code) on the paper scenario;
# figures of merit as CONTROL.md defines them (MPA = mean|e|, APA = |mean e|, metres).
casc:
  backstepping:
    l1: 70                    # 1/s, seed section 4
    l2: 70                    # 1/s, seed section 4
    gamma_theta: [50, 50]     # Gamma = diag(50, 50), seed section 4
    gamma_beta0: 50           # gamma_0, seed section 4
    gamma_beta1: 50           # gamma_1, seed section 4
    # gamma, adaptation of rho = M/A (kg s^2/m^4). Not in the seed. Scanned 0 .. 1e7 with the
    # PID below: MPA(0-9 s) of casc-lugre, real inner loop
    #   gamma   0: 3.94e-4   1e3: 3.46e-4   1e4: 1.92e-4   3e4: diverges (rho_hat drifts to
    #   6.7e6 and the outer loop outruns the inner one)
    # and the friction-compensation ratio APA(casc-lugre)/APA(casc), 0-9 s:
    #   gamma   0: 0.40      1e3: 0.44      1e4: 0.75
    # 1e3 keeps a factor 30 to the real loop's stability limit (the ideal loop, Lyapunov-stable
    # for every gamma > 0, runs to 3e6), moves rho_hat from 35460 to 38800 (true 43340) over
    # the 12 s run, and leaves the friction terms to do the friction's work.
    gamma_rho: 1.0e3
  # Inner loop: u = k_v v + K_P e + K_I int e + K_D de/dt, e = p_Ld - p_L (Pa).
  # Method: grid search over K_P (2.5e-7 .. 6e-6), K_I (0 .. 1e-3), K_D (0 .. 2e-8) and the
  # derivative filter (0 .. 10 ms), then a robustness check of the chosen point: each gain x2
  # and x0.5, and the plant's beta x0.7/x1.3, K_v x0.8/x1.25, M x1.25, spool bandwidth x0.7.
  # - Pure PID (k_v = 0) is at best casc-lugre MPA(0-9 s) = 6.3e-4 (K_P 2.5e-7, K_I 2e-4,
  #   K_D 1e-8) but with no margin: it goes unstable (u saturated > 40 % of the time) for
  #   K_P or K_I x2, beta x1.3, K_v x1.25 or a slower spool. The loop sees the load flow A v
  #   as a disturbance it has to integrate out through a 5 ms hold and a 500 rad/s spool,
  #   next to the 160 rad/s hydraulic resonance.
  # - Deviation from the seed's plain PID, with that reason: velocity feedforward k_v v, the
  #   voltage whose flow matches the load flow A v at p_L = 0, from the nominal area and the
  #   valve's rated flow (40 L/min at 35 bar per land at 10 V -> 7.97e-5 m^3/s/V at the
  #   50 bar drop of p_L = 0): k_v = A u_max / Q_rated = 11.9 V s/m. The PID is then left
  #   with the compressibility and gain errors only.
  # - With it: K_P = 1e-6 (0.1 V/bar), K_I = 1.5e-4 (PI zero at 150 rad/s) give
  #   casc-lugre MPA 3.46e-4 (0-9 s) / 3.6e-5 (9-11 s), casc 5.14e-4 / 6.1e-5,
  #   APA ratio 0.44, |u| <= 5.2 V (never saturated); ideal inner loop 3.21e-4. All 12
  #   robustness cases stay within 4.5e-4 (0-9 s), none saturates.
  # - K_D = 0: no K_D > 0 tried improved MPA by more than 1 %, and it costs margin (with
  #   K_P 1.5e-6, K_D 5e-9: MPA x3.5 and saturation at beta x1.3); the lead it adds at
  #   150-300 rad/s is eaten by the hold and the spool.
  pid:
    kp: 1.0e-6                 # V/Pa
    ki: 1.5e-4                 # V/(Pa s)
    kd: 0                      # V s/Pa
    derivative_filter: 0.0025  # s, time constant of the derivative's low-pass (with kd > 0)
    velocity_feedforward: 11.9 # V s/m, k_v

# pi: u = K_P (y_r - y) + K_I int (y_r - y). Scanned K_P 200 .. 800, K_I 0 .. 1e4: the loop
# limit-cycles from K_P ~ 750 V/m (valve-cylinder integrator against the lightly damped
# 160 rad/s resonance). K_P = 400 keeps gain margin ~2; K_I = 3000 (PI zero at 7.5 rad/s, a
# decade below crossover) removes the offset: MPA 1.47e-3 (0-9 s) / 1.15e-4 (9-11 s), APA
# 6.8e-6 / 2.8e-6, |u| <= 3.3 V; MPA within 12 % for the plant variations above.
pi:
  kp: 400                      # V/m
  ki: 3000                     # V/(m s)
