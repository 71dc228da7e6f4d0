# The cases config/tune/bs2.yaml tunes bs2 on (issue 25, item 3): the three where the shipped gains
# go to a bang-bang cycle (beta x1.5 with K_v x1.3, beta x2, the hot corner), the nominal plant
# and two it holds (M x3, beta x0.5). Its held-out cases: config/sweeps/robustness.yaml.
controllers: [bs2]
scenarios: [paper]
duration: 12
cases:
  - name: nominal
  - name: beta x1.5, K_v x1.3
    set: {bulk_modulus: {factor: 1.5}, flow_gain: {factor: 1.3}}
  - name: beta x2
    set: {bulk_modulus: {factor: 2}}
  - name: hot corner  # light, stiff oil, a big valve at 140 bar, a third of LuGre's friction
    set:
      mass: {value: 20.5}                  # kg
      bulk_modulus: {value: 10.5e8}        # Pa
      flow_gain: {value: 4.628e-7}         # m^3/(s sqrt(Pa))
      supply_pressure: {value: 140e5}      # Pa
      sigma0: {factor: 0.3}
      sigma1: {factor: 0.3}
      sigma2: {factor: 0.3}
      f_coulomb: {factor: 0.3}
      f_static: {factor: 0.3}
  - name: M x3
    set: {mass: {factor: 3}}
  - name: beta x0.5
    set: {bulk_modulus: {factor: 0.5}}
