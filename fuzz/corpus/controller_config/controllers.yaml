control_period: 0.005
bessel_cutoff: 150
nominal_plant:
  mass: 41
  area: 946.0e-6
  stiffness: 65000
  damping: 500
  sigma0: 5880
  sigma1: 108
  sigma2: 500
  f_coulomb: 100
  f_static: 200
  v_stribeck: 0.001
nominal_hydraulics:
  u_max: 10
  flow_gain: 3.56e-7
  supply_pressure: 100e5
  volume: 1.2e-3
  bulk_modulus: 7.0e8
  leakage: 2e-12
  spool_omega: 502.655
  spool_zeta: 0.7
model_error:
  mass: 0.9
  area: 1.1
  stiffness: 0.8
  damping: 0.8
  sigma0: 0.8
  sigma1: 1.2
  sigma2: 0.9
casc:
  backstepping:
    l1: 70
    l2: 70
    gamma_theta: [50, 50]
    gamma_beta0: 50
    gamma_beta1: 50
    gamma_rho: 1.0e3
  pid:
    kp: 1.0e-6
    ki: 1.5e-4
    kd: 0
    derivative_filter: 0.0025
pi:
  kp: 400
  ki: 3000
