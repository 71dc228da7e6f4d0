# The cases config/tune/casc.yaml tunes casc on: eight of the robustness cases
# (config/sweeps/robustness.yaml), one per way the plant moves the loops, on the paper scenario.
# The other eight and the box's corners are its held-out cases (casc_held_out.yaml).
controllers: [casc]
scenarios: [paper]
duration: 12
cases:
  - name: nominal
  - name: M x4
    set: {mass: {factor: 4}}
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
