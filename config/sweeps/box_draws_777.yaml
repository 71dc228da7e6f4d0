# 60 draws from the box of config/sweeps/box_draws.yaml with a seed no tuning was chosen on
# (README, Robustness). Run: nhms-sweep config/sweeps/box_draws_777.yaml
controllers: [casc-lugre, casc, casc-ff]
scenarios: [paper]
random:
  count: 60
  seed: 777
  box:
    mass: {factor: [0.5, 4]}
    stiffness: {factor: [0.5, 2]}
    bulk_modulus: {factor: [0.5, 1.5]}
    flow_gain: {factor: [0.7, 1.4]}
    spool_omega: {factor: [0.5, 1]}
    supply_pressure: {value: [70e5, 140e5]}
