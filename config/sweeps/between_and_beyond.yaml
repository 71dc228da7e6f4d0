# Points between and beyond the public robustness cases (config/sweeps/robustness.yaml): single
# parameters past the box, and corners of the box where two cases act together.
# Run: nhms-sweep config/sweeps/between_and_beyond.yaml --csv between_and_beyond.csv
controllers: [casc-lugre, casc, casc-ff]
scenarios: [paper]
cases:
  - name: beta x0.4
    set: {bulk_modulus: {factor: 0.4}}
  - name: beta x0.6
    set: {bulk_modulus: {factor: 0.6}}
  - name: M x3
    set: {mass: {factor: 3}}
  - name: M x5
    set: {mass: {factor: 5}}
  - name: spool omega x0.4
    set: {spool_omega: {factor: 0.4}}
  - name: K_v x0.6
    set: {flow_gain: {factor: 0.6}}
  - name: k x2, M x0.5
    set: {stiffness: {factor: 2}, mass: {factor: 0.5}}
  - name: p_S 70 bar, K_v x0.7
    set: {supply_pressure: {value: 70e5}, flow_gain: {factor: 0.7}}
  - name: beta x0.5, K_v x0.7
    set: {bulk_modulus: {factor: 0.5}, flow_gain: {factor: 0.7}}
  - name: beta x0.5, M x2
    set: {bulk_modulus: {factor: 0.5}, mass: {factor: 2}}
  - name: beta x0.5, M x4
    set: {bulk_modulus: {factor: 0.5}, mass: {factor: 4}}
  - name: beta x0.5, spool omega x0.5
    set: {bulk_modulus: {factor: 0.5}, spool_omega: {factor: 0.5}}
  - name: beta x1.5, K_v x1.4
    set: {bulk_modulus: {factor: 1.5}, flow_gain: {factor: 1.4}}
  - name: beta x1.5, spool omega x0.5
    set: {bulk_modulus: {factor: 1.5}, spool_omega: {factor: 0.5}}
