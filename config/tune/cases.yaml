# The cases every controller is tuned on (config/tune/<controller>.yaml, docs/control.md "Robust
# tuning: nhms-tune"), on the paper scenario: twelve of the robustness cases
# (config/sweeps/robustness.yaml), one per way the plant moves the loops, and the three plants
# where bs2's shipped gains fall into a bang-bang cycle (issue 25). The other four robustness
# cases and the corners of config/sweeps/corners.yaml are the held-out cases (held_out.yaml).
# nhms-tune replaces the controllers below by the one it tunes.
controllers: [casc-lugre, casc, casc-ff, bs2, pi]
scenarios: [paper]
duration: 12
cases:
  - name: nominal
  - name: M x0.5
    set: {mass: {factor: 0.5}}
  - name: M x2
    set: {mass: {factor: 2}}
  - name: M x4
    set: {mass: {factor: 4}}
  - name: k x0.5
    set: {stiffness: {factor: 0.5}}
  - name: k x2
    set: {stiffness: {factor: 2}}
  - name: beta x0.5
    set: {bulk_modulus: {factor: 0.5}}
  - name: beta x1.5
    set: {bulk_modulus: {factor: 1.5}}
  - name: K_v x0.7
    set: {flow_gain: {factor: 0.7}}
  - name: spool omega x0.5
    set: {spool_omega: {factor: 0.5}}
  - name: F_c and F_s x2
    set: {f_coulomb: {factor: 2}, f_static: {factor: 2}}
  - name: realistic sensors
    set:
      sensor_position_quantum: {value: 1e-6}  # m
      sensor_velocity_std: {value: 1e-3}      # m/s
      sensor_pressure_std: {value: 5e3}       # Pa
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
