# Robust tuning of bs2's five step gains and its Lyapunov rate (docs/control.md "Robust tuning:
# nhms-tune"): the worst MPA 0-9 s of the paper scenario over six cases, three of which the shipped
# gains lose, every run stable and never saturated; checked on the 16 robustness cases.
# Run: nice -n 10 build/bin/nhms-tune config/tune/bs2.yaml --out results/tune/bs2 --jobs 2
controller: bs2
sweep: config/tune/bs2_tuning.yaml
held_out: config/sweeps/robustness.yaml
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
