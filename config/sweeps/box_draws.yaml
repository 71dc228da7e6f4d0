# Seeded draws from the box the robustness cases span (config/sweeps/robustness.yaml), six
# parameters at once, for casc-ff against casc-lugre (README, casc-ff).
# Run: nhms-sweep config/sweeps/box_draws.yaml --csv box_draws.csv
controllers: [casc-lugre, casc-ff]
scenarios: [paper]
random:
  count: 30
  seed: 13
  box:
    mass: {factor: [0.5, 4]}
    stiffness: {factor: [0.5, 2]}
    bulk_modulus: {factor: [0.5, 1.5]}
    flow_gain: {factor: [0.7, 1.4]}
    spool_omega: {factor: [0.5, 1]}
    supply_pressure: {value: [70e5, 140e5]}
