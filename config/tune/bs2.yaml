# Robust tuning of bs2 (docs/control.md "Robust tuning: nhms-tune"): its five step gains and the
# rate of its Lyapunov weights, for the worst MPA 0-9 s of the paper scenario over the thirteen
# cases of config/tune/cases.yaml, every run stable and never saturated, checked on the fourteen
# held-out cases of config/tune/held_out.yaml. The same cases, objective, constraints and seed for
# every controller; only the keys differ.
# Run: nice -n 10 build/bin/nhms-tune config/tune/bs2.yaml --out results/tune/bs2 --jobs 2
controller: bs2
sweep: config/tune/cases.yaml
held_out: config/tune/held_out.yaml
keys:
  bs2.gains.l1: {lo: 20, hi: 200, scale: log}             # 1/s
  bs2.gains.l2: {lo: 20, hi: 200, scale: log}             # 1/s
  bs2.gains.l3: {lo: 40, hi: 600, scale: log}             # 1/s
  bs2.gains.l4: {lo: 80, hi: 1200, scale: log}            # 1/s
  bs2.gains.l5: {lo: 150, hi: 2000, scale: log}           # 1/s
  bs2.gains.lyapunov_rate: {lo: 50, hi: 800, scale: log}  # 1/s
objective: {metric: mpa, window: 0-9, over_cases: worst}
constraints: {saturated_share: 0}
optimizer: {seed: 1, evaluations: 96, population: 8, sigma: 0.25}
