# Controller configuration for nhms-ctrl / nhms-run (docs/control.md). SI units throughout.
# Every key is required; an unknown, missing, non-numeric, non-finite or out-of-range value is
# refused with one line naming the key (exit code 2).

control_period: 0.005   # s, T: 200 Hz, the sensor-to-command period of the whole loop
bessel_cutoff: 150      # rad/s, trajectory initialisation: 12th-order Bessel, phase-normalised

# The setpoint scenario accepts targets with |target| <= stroke - margin; others are refused and
# counted in the controller state (docs/control.md "Setpoints"). nhms-ctrl does not load the model, so
# the stroke is given here; nhms-run --scenario setpoint, which loads both, refuses a stroke beyond
# the model's.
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

# CASC: casc-lugre and casc share these. Tuned on the real plant with nhms-run (in process,
# 200 Hz, real inner loop) on the paper scenario over the 15 robustness cases of docs/control.md;
# figures of merit as docs/control.md defines them (MPA = mean|e|, APA = |mean e|, metres).
#
# Method (2026-12-15): a grid over K_P, K_I, L1, L2 and the rho gain, then a seeded random
# search (about 150 points) over those and the theta, beta gains and the rho box, keeping the
# points stable (docs/control.md "Stability, as judged") on the hard cases beta x0.5 and x1.5, spool
# omega x0.5, k x2, M x2 and x4, K_v x0.7 and x1.4, then checking the winner on all 15 and on
# points between and beyond them. What binds is the inner loop: a PID at 200 Hz behind a
# 5 ms hold and the spool (about 5.3 ms of delay) keeps its margin over a factor ~3 of
# pressure-loop gain, and beta x0.5 halves that gain while beta x1.5 and K_v x1.4 raise it.
# With the rho box [0.5, 2] every point with nominal MPA(0-9 s) < 2.5e-4 lost beta x0.5: rho_hat
# climbs on the inner loop's lag until the outer loop outruns a half-speed inner loop (beta
# x0.5 is unstable even with rho_hat held at the true M/A). The box [0.8, 1.25], the seed's
# +-20 % model error, caps that gain and lets rho adapt 10x faster. The point below: nominal
# 1.81e-4 (9-11 s: 2.0e-5), APA ratio 0.53, |u| <= 5.3 V; all 15 cases stable, worst M x4
# 9.7e-4. Beyond the box: beta x0.4 and spool x0.4 were unstable, and so were corners where two
# cases move the pressure loop the same way (beta x0.5 with M x2 or spool x0.5; beta x1.5 with
# K_v x1.4 or spool x0.5); the pressure-gain estimator below (2026-12-21) makes them stable.
# Bias (2026-12-21, issue 9: casc settling each step of config/scenarios/steps.csv to 0.1 mm in
# 1 s): the outer loop's force at rest, A rho_hat (1 + L1 L2) |z1|, is below F_s = 200 N within
# ~0.8 mm, and casc stopped 0.17-0.19 mm off. An adaptive constant force (adaptation.gains.bias,
# docs/control.md "The bias") removes that offset. Measured with nhms-run in process: steps =
# worst max |y - r| over [t_i + 1 s, t_i+1); paper nominal; the 15 cases + sensors; hunting =
# 20 s holds after steps of 45/5, -40/0, 10/-1, 5/5.3, 1, 0.5, 0.2 and 0.1 mm, a limit cycle
# being u p-p > 1 mV over the hold's last 5 s (the settled loops move u by < 1e-5 V).
# - casc alone, gain 1 .. 30 (no dead zone): casc's APA(0-9) falls from 1.25e-4 to 3e-6 .. 2e-8
#   (the bias removes casc's mean error, on the sine as on the steps), casc-lugre's stays
#   6.66e-5: APA ratio 19 .. 2800 (bound 0.6). So the bias is in both variants (and casc-ff).
# - Both, no dead zone: gain 1: casc steps 0.23 mm; 3: 0.099 mm; 5: 0.046 mm, ratio 0.085;
#   10: 0.005 mm but beta x0.5 unstable for casc-lugre (9 is stable); 20: casc-lugre 9-11 s
#   6.6e-5 (bound 6e-5). But from gain 2 on casc hunts after 0.1-0.2 mm steps (23 um, u 0.43 V
#   p-p at ~25 Hz, below the `stable` flag's 1 V), and at 5 casc-lugre also after 1 mm.
#   The shipped config before the bias already had casc-lugre and casc-ff hunting after 0.1 and
#   0.2 mm steps (11 um, u 0.41 V p-p; casc, stuck, did not): the Stribeck drop from F_s to F_c
#   within v_s = 1 mm/s is a negative damping the loop cannot hold still against.
# - So a dead zone (bias_dead_zone): the bias holds while |z1| <= it. Scan gain 4 .. 10 x dead
#   zone 1e-5 .. 6e-5 m: casc stops hunting from 3e-5 at gain 4 .. 7 (at 10, from 6e-5);
#   steps grow with it (gain 5: 0.045, 0.045, 0.054 mm at 1e-5, 4e-5, 6e-5). The APA ratio is
#   no guide there: both means are ~1e-6 m or less and the ratio jumps between neighbouring
#   points (gain 4: 0.72, 1.17, 0.022 at 3e-5, 4e-5, 6e-5; gain 5: 0.73, 0.64, 2.2; gain 7:
#   2.0, 1.6, 2.5). The point below (gain 4, 6e-5 m): casc steps 0.073 mm (0.024, 0.073, 0.029,
#   0.055), casc-lugre 0.030 mm; paper casc-lugre 1.67e-4 (9-11 s: 2.6e-5, APA 2.2e-8), casc
#   1.80e-4 (APA 9.7e-7), ratio 0.022; all 16 cases stable, worst M x4 9.6e-4; casc hunts in no
#   probe, casc-lugre and casc-ff as before the bias (0.1, 0.2 mm) and after 0.5 mm (11 um,
#   0.41 V). The ratio meets its bound here by chance, not by margin: see docs/control.md.
casc:
  backstepping:
    l1: 100                   # 1/s (seed: 70); 110 with L2 85 loses beta x0.5
    l2: 70                    # 1/s, seed section 4
  # Adaptation (docs/control.md "Adaptation as built"). The update laws' regressors are
  # in metres: with the seed's Gamma = 50 theta_hat moves by 1e-3 of itself over the run. So
  # the gains are normalised: g (1/s) is the relative rate of change of an estimate while its
  # regressor and z2 sit at their scales, d(theta/|theta_0|)/dt = g (phi/s_phi)(z2/s_v); the
  # update law's SI gain is g |theta_0| / (s_phi s_v). The seed's gains are theta [3.5e-5,
  # 0.019], beta0 1.2e-3, beta1 0.14 in these units; the old gamma_rho = 1e3 is rho 0.028.
  adaptation:
    scales:                   # what "large" is for each regressor and for z2
      position: 0.01          # m: the paper's steps and sine
      velocity: 0.1           # m/s: the sine's peak is 0.17 m/s
      acceleration: 10        # m/s^2: the sine's peak is 5.4 m/s^2
      bristle: 0.03           # m: F_s / sigma_0, the bristle's largest deflection
      # the bias: regressor 1, its scale F_s*/M* (5.4 m/s^2), fixed, not a key
    gains:                    # normalised, 1/s
      # theta: 0.05 .. 0.3 lower MPA by 1-10 % but raise casc-lugre's APA (0.1: ratio 0.58,
      # 0.3: 0.74); 3 and more drift (the inner loop's lag looks like a stiffness).
      theta: [0.05, 0.03]
      # rho: 0.28 (1e4 SI); 0.1: nominal 2.1e-4, 0.028 (the old 1e3 SI): 2.6e-4.
      rho: 0.28
      beta0: 3                # 0.3 .. 3 alike within 1 %
      beta1: 1.42             # 500 in SI (the seed's 50: 0.14); 0.14 .. 14 within 5 % MPA
      # bias: F_bias/M*, a constant force (friction's mean, load offsets); from 0, SI gain
      # 4 F_s*/(M* s_v) = 217 1/s. 3: casc steps 0.099 mm; 10: beta x0.5 lost (scan above).
      bias: 4
    # Boxes, [lower, upper] x the prior (docs/control.md "Adaptation as built"): rho = M/A within the
    # seed's +-20 % model error of M* and A* (the true nominal rho is 1.22 x the prior; M x2
    # and x4 sit on the upper face: stable, slower); theta and beta over the stiffness,
    # damping and mass ranges of the robustness cases.
    bounds:
      theta_stiffness: [0.1, 5]
      theta_damping: [0.1, 5]
      rho: [0.8, 1.25]
      beta0: [0.2, 3]
      beta1: [0.2, 3]
      bias: 1.5               # |F_bias| <= 1.5 F_s* (x F_s*/M*, symmetric about 0)
    bias_dead_zone: 6.0e-5    # m: the bias holds while |z1| <= 60 um (casc hunts below 3e-5)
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
  #   voltage whose flow matches the load flow A v at p_L = 0. Not a key: the config reader
  #   derives it from nominal_plant.area and nominal_hydraulics (src/nhms/control/
  #   velocity_feedforward.h), k_v = A u_max / (K_v sqrt(p_S / 2)) = 11.88 V s/m, rounded to
  #   three significant figures, 11.9 V s/m, the value tuned with (the 0.2 % would move every
  #   trace for nothing). The PID is then left with the compressibility and gain errors only.
  # - With it, first round: K_P = 1e-6, K_I = 1.5e-4 (casc-lugre 3.46e-4, beta x0.5
  #   unstable). Retuned with the outer loop above (2026-12-15): K_P = 1.35e-6 puts the
  #   pressure loop's crossover near 125 rad/s, where beta x1.5 and spool x0.5 keep about
  #   30 degrees of phase margin and beta x0.5 still runs at ~60 rad/s.
  # - K_D = 0: no K_D > 0 tried improved MPA by more than 1 %, and it costs margin (with
  #   K_P 1.5e-6, K_D 5e-9: MPA x3.5 and saturation at beta x1.3); the lead it adds at
  #   150-300 rad/s is eaten by the hold and the spool.
  pid:
    kp: 1.35e-6                # V/Pa (was 1e-6: pressure-loop crossover ~125 rad/s)
    ki: 1.0e-4                 # V/(Pa s) (was 1.5e-4; 1.5e-4 loses beta x1.5 and spool x0.5)
    kd: 0                      # V s/Pa
    derivative_filter: 0.0025  # s, time constant of the derivative's low-pass (with kd > 0)
  # The pressure loop's gain and the spool's lag estimated online (docs/control.md "Inner loop:
  # the gain it knows"): K_P, K_D / (g (1 + lag_proportional lag)), g = theta_q above 1 and
  # theta_q^raise_exponent below, K_I / (max(theta_q, 1) (1 + lag_integral lag)), k_v x theta_b /
  # theta_q; theta_q = beta K_v / (beta K_v)*, theta_b = beta / beta*, lag in s.
  # initial_covariance 0 switches it off (the fixed PID).
  # Method (2026-12-21, nhms-sweep, paper scenario, the 16 cases, the points of corners.yaml and
  # between_and_beyond.yaml, then the 64 corners of M, k, beta, K_v, spool, p_S):
  # - Oracle first (the PID scaled by the true beta K_v): K_P and K_I both / (beta K_v) lose
  #   beta x0.5 (K_I does it: ki x1.5 loses it, kp x1.5 improves it to 2.2e-4); K_P / g with
  #   K_I / max(g, 1) and the true k_v keeps every case and fixes beta x0.5 with M x2, beta x1.5
  #   with K_v x1.4 or spool x0.5, K_v x1.4 with spool x0.5, beta x0.4. The spool corners need K_I
  #   halved (M x2 with spool x0.5: ki x0.5 or kp x0.75); halved everywhere it costs the nominal
  #   plant 2.8e-4.
  # - Estimated, gain and beta only: with A v_k held the nominal plant read 0.81 (the load flow
  #   from A (y_k+1 - y_k) fixed it), without the overlap small openings biased it low; P_0 = 1
  #   left beta's direction unmoved (1.38 / 1.0 at beta x1.5 K_v x1.4; 1e4: 2.03 / 1.45); and a
  #   slower spool read as a lower gain (spool x0.5: theta_q 0.56, K_P raised, spool x0.5 lost).
  # - Hence the lag parameter: spool x0.5 reads lag 2.8-3.0 ms (2 zeta (1/w - 1/w*) = 2.8 ms)
  #   and theta_q 1.00. Lag factors (per 5 ms period of lag) scanned on nominal and the spool corners (spool
  #   x0.5, x0.4, with beta x0.5, x1.5, K_v x1.4, M x2): (kp 0, ki 1) and (0, 2) lose beta x0.5
  #   with spool x0.5 and spool x0.4; (0.5, 1) loses casc on beta x0.5 with spool x0.5; (0.5, 2),
  #   i.e. 100 and 400 1/s, keeps all, nominal unchanged.
  # - k_v: not scaled (k_v x1), or x (theta_b / theta_q)^0.5, loses 36 and 24 of the 128 runs
  #   on the 64 six-way corners, against 14 with the full ratio. K_P raised in full for theta_q <
  #   1 loses M x0.5 with beta x0.5 (the fixed PID: stable, 1.7e-4); not raised (exponent 0) it
  #   loses beta x0.5 with M x2, p_S 70 bar or K_v x0.7, and 24 of the 128; exponent 0.5 keeps
  #   every listed point and loses 11 of the 128. The rho box [0.5, 1.25] instead: 13 of 128.
  # - As shipped: nominal casc-lugre 1.80e-4 (9-11 s: 1.99e-5), APA ratio 0.53; all 16 cases
  #   stable, worst M x4 9.7e-4; every point of corners.yaml, between_and_beyond.yaml,
  #   mass_bulk.yaml and box_draws.yaml stable (beta x0.4 3.7e-4, spool x0.4 7.0e-4, M x5
  #   1.3e-3); 11 of the 128 runs on the 64 six-way corners unstable (the fixed PID: 53): M x4
  #   with k x0.5 (casc-lugre), M x0.5 with beta x0.5, K_v x1.4 and p_S 140 bar.
  # - With the outer loop's bias estimate above (both merged, 2026-12-21): nominal casc-lugre
  #   1.66e-4 (9-11 s: 2.6e-5, APA 2.9e-7), casc 1.80e-4 (APA 9.8e-7), ratio 0.29, |u| <= 5.2 V;
  #   all 16 cases, corners.yaml, between_and_beyond.yaml, mass_bulk.yaml and box_draws.yaml
  #   stable, worst M x4 9.7e-4; 12 of the 128 six-way corners unstable.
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

# pi: u = K_P (y_r - y) + K_I int (y_r - y). Scanned K_P 200 .. 800, K_I 0 .. 1e4: the loop
# limit-cycles from K_P ~ 750 V/m (valve-cylinder integrator against the lightly damped
# 160 rad/s resonance). K_P = 400 keeps gain margin ~2; K_I = 3000 (PI zero at 7.5 rad/s, a
# decade below crossover) removes the offset: MPA 1.47e-3 (0-9 s) / 1.15e-4 (9-11 s), APA
# 6.8e-6 / 2.8e-6, |u| <= 3.3 V; MPA within 12 % for the plant variations above.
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

# casc-ff: casc-lugre with the model-based pressure feed-forward (docs/control.md "casc-ff"):
# u = u_ff + PID(p_Ld - p_L), u_ff = (A v + (V0 / 2 beta) dp_Ld/dt + C_l p_L) / (flow per volt at
# p_L), dp_Ld/dt the law's analytic derivative along the reference. The adaptation is casc's.
# Tuned as casc (nhms-run and nhms-sweep, in process, 200 Hz, real inner loop, paper scenario,
# the 16 cases of config/sweeps/robustness.yaml; a point counts only if all 16 are stable and
# never saturated), 2026-12-15:
# - dp_Ld/dt along the measured state (x1 = y, x2 = v, dx2/dt from the design model and the
#   measured p_L) was built and scanned first: L1 70 .. 200, L2 70 .. 100, K_P 0 .. 1.7e-6,
#   K_I 5e-5 .. 5e-4 (about 120 points). Its term d p_Ld/d x2 * p_L / rho is a pressure feedback
#   of ~1.5e-6 V/Pa, more than K_P itself, behind the 5 ms hold and the spool: the nominal plant
#   reaches MPA(0-9 s) 8.3e-5 (L1 150, K_P 4e-7, K_I 2e-4) but loses 5 of the 16 cases (beta
#   x0.5 and x1.5, p_S 140 bar, K_v x1.4, spool x0.5); the best point stable on all 16 (L1 100,
#   L2 70, K_P 4e-7, K_I 1e-4) has nominal 2.0e-4 and M x4 1.7e-3. With dx2/dt from p_Ld
#   instead every point diverged (u_ff then carries -1.5e-6 V/Pa x p_Ld against the PID).
# - Along the reference the feed-forward is a function of time and the estimates only, so it
#   cannot destabilise the pressure loop: the scan L1 100 .. 150, L2 70 .. 100, K_P 1.0e-6 ..
#   1.7e-6, K_I 8e-5 .. 1.5e-4 (about 70 points). What binds is beta x0.5 as for casc: every point
#   with nominal MPA(0-9 s) <= 1.2e-4 loses it (L1 150, K_P 1.35e-6, K_I 1e-4: nominal 9.8e-5,
#   5 cases lost), and the stable points sit at casc's gains or next to them. The point below:
#   nominal 1.50e-4 (9-11 s: 2.0e-5), |u| <= 4.6 V; all 16 stable, worst M x4 9.1e-4; its
#   neighbours K_P 1.2e-6 with K_I 8e-5 or 1e-4, K_P 1.35e-6 or 1.5e-6 with K_I 8e-5 stay stable
#   on all 16. (L1 110, L2 80, K_I 8e-5: nominal
#   1.44e-4 but an isolated point, and it loses beta x0.5 with M x4.)
# - The flow per volt at p_Ld instead of p_L: nominal 1.46e-4, worst case alike; kept at p_L.
# - Beyond the box (config/sweeps/between_and_beyond.yaml): unstable at beta x0.4 and at the
#   corners beta x0.5 with M x2 or spool x0.5, beta x1.5 with K_v x1.4 or spool x0.5, as casc;
#   stable at spool x0.4, where casc was not (both before the gain estimator below).
# - With casc's pressure-gain estimator (2026-12-21; the PID normalised as casc's, u_ff on the
#   estimated beta and K_v): nominal 1.49e-4, stable on all 16, corners.yaml,
#   between_and_beyond.yaml, mass_bulk.yaml and the 30 box draws; 5 of the 64 six-way corners
#   unstable. L1 150 with it: nominal 1.007e-4 but beta x0.5 and 12 more points lost.
# The feed-forward inverts nominal_hydraulics (A is nominal_plant's): no hydraulic data of its own;
# the gain estimator and its use are casc's (casc.pressure_gain_estimator).
casc_ff:
  backstepping:
    l1: 100                   # 1/s; 150 reaches nominal 9.8e-5 but loses beta x0.5 and x1.5
    l2: 70                    # 1/s
  pid:                        # e = p_Ld - p_L, Pa; no k_v v: u_ff carries the load flow
    kp: 1.35e-6               # V/Pa
    ki: 1.0e-4                # V/(Pa s)
    kd: 0                     # V s/Pa
    derivative_filter: 0.0025 # s
