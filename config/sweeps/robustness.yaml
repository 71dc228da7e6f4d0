# The public robustness cases of docs/control.md (plant edited, controller config unchanged), plus one
# with realistic sensors (models/nhms.xml says where the values come from).
# Run: nhms-sweep config/sweeps/robustness.yaml --csv robustness.csv
controllers: [casc-lugre, casc, pi, casc-ff]
scenarios: [paper]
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
  - name: p_S 70 bar
    set: {supply_pressure: {value: 70e5}}
  - name: p_S 140 bar
    set: {supply_pressure: {value: 140e5}}
  - name: K_v x0.7
    set: {flow_gain: {factor: 0.7}}
  - name: K_v x1.4
    set: {flow_gain: {factor: 1.4}}
  - name: spool omega x0.5
    set: {spool_omega: {factor: 0.5}}
  - name: F_c and F_s x2
    set: {f_coulomb: {factor: 2}, f_static: {factor: 2}}
  - name: leakage x10
    set: {leakage: {factor: 10}}
  - name: realistic sensors
    set:
      sensor_position_quantum: {value: 1e-6}  # m: 1 um encoder / magnetostrictive resolution
      sensor_velocity_std: {value: 1e-3}      # m/s
      sensor_pressure_std: {value: 5e3}       # Pa: 0.05 bar, 0.1 % of a 250 bar transducer
