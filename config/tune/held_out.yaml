# Held-out cases for every config/tune/<controller>.yaml, never seen while tuning: the other four
# robustness cases (config/sweeps/robustness.yaml) and the eight corners of
# config/sweeps/corners.yaml. nhms-tune replaces the controllers below by the one it tunes.
controllers: [casc-lugre, casc, casc-ff, bs2, pi]
scenarios: [paper]
duration: 12
cases:
  - name: p_S 70 bar
    set: {supply_pressure: {value: 70e5}}
  - name: p_S 140 bar
    set: {supply_pressure: {value: 140e5}}
  - name: K_v x1.4
    set: {flow_gain: {factor: 1.4}}
  - name: leakage x10
    set: {leakage: {factor: 10}}
  - name: M x4, K_v x0.7
    set: {mass: {factor: 4}, flow_gain: {factor: 0.7}}
  - name: M x0.5, beta x1.5
    set: {mass: {factor: 0.5}, bulk_modulus: {factor: 1.5}}
  - name: k x0.5, M x4
    set: {stiffness: {factor: 0.5}, mass: {factor: 4}}
  - name: p_S 140 bar, K_v x1.4
    set: {supply_pressure: {value: 140e5}, flow_gain: {factor: 1.4}}
  - name: p_S 70 bar, beta x0.5
    set: {supply_pressure: {value: 70e5}, bulk_modulus: {factor: 0.5}}
  - name: spool omega x0.5, K_v x1.4
    set: {spool_omega: {factor: 0.5}, flow_gain: {factor: 1.4}}
  - name: M x2, spool omega x0.5
    set: {mass: {factor: 2}, spool_omega: {factor: 0.5}}
  - name: leakage x10, beta x0.5
    set: {leakage: {factor: 10}, bulk_modulus: {factor: 0.5}}
