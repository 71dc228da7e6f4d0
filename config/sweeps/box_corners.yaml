# The 64 corners of the box the robustness cases span (config/sweeps/robustness.yaml) in the six
# parameters that move the loops most, all at once, for casc-lugre and casc (docs/control.md
# "Inner loop: the gain it knows": 4 of the 128 runs unstable as shipped, 53 with the fixed PID).
# Run: nhms-sweep config/sweeps/box_corners.yaml --csv box_corners.csv
controllers: [casc-lugre, casc]
scenarios: [paper]
grid:
  mass: {factor: [0.5, 4]}
  stiffness: {factor: [0.5, 2]}
  bulk_modulus: {factor: [0.5, 1.5]}
  flow_gain: {factor: [0.7, 1.4]}
  spool_omega: {factor: [0.5, 1]}
  supply_pressure: {value: [70e5, 140e5]}
