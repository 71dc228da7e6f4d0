# Robust tuning of pi (docs/control.md "Robust tuning: nhms-tune"): its K_P and K_I, for the worst
# MPA 0-9 s of the paper scenario over the fifteen cases of config/tune/cases.yaml, every run stable
# and never saturated, checked on the twelve held-out cases of config/tune/held_out.yaml. The same
# cases, objective, constraints and seed for every controller; only the keys differ.
# Run: nice -n 10 build/bin/nhms-tune config/tune/pi.yaml --out results/tune/pi --jobs 2
controller: pi
sweep: config/tune/cases.yaml
held_out: config/tune/held_out.yaml
keys:
  pi.kp: {lo: 50, hi: 1600, scale: log}     # V/m
  pi.ki: {lo: 30, hi: 30000, scale: log}    # V/(m s)
objective: {metric: mpa, window: 0-9, over_cases: worst}
constraints: {saturated_share: 0}
optimizer: {seed: 1, evaluations: 96, population: 8, sigma: 0.25}
