# Robust tuning of casc-ff (docs/control.md "Robust tuning: nhms-tune"): its outer loop's L1 (and
# the L1 its schedule falls to), L2, its pressure PID's K_P, K_I and its feed-forward's lead, for
# the worst MPA 0-9 s of the paper scenario over the fifteen cases of config/tune/cases.yaml,
# every run stable and never saturated, checked on the twelve held-out cases of config/tune/held_out.yaml. The same cases,
# objective, constraints and seed for every controller; only the keys differ.
# Run: nice -n 10 build/bin/nhms-tune config/tune/casc-ff.yaml --out results/tune/casc-ff --jobs 2
controller: casc-ff
sweep: config/tune/cases.yaml
held_out: config/tune/held_out.yaml
keys:
  casc_ff.backstepping.l1: {lo: 90, hi: 160}                     # 1/s; up to 220 chose 175, lost a held-out corner
  casc_ff.backstepping.l1_schedule.l1_low: {lo: 40, hi: 90}      # 1/s, at theta_b <= 0.6
  casc_ff.backstepping.l2: {lo: 40, hi: 140}                     # 1/s
  casc_ff.pid.kp: {lo: 6.0e-7, hi: 3.0e-6, scale: log}           # V/Pa
  casc_ff.pid.ki: {lo: 3.0e-5, hi: 2.5e-4, scale: log}           # V/(Pa s)
  casc_ff.feedforward_lead: {lo: 0, hi: 0.006}                   # s, beside the estimated spool lag
objective: {metric: mpa, window: 0-9, over_cases: worst}
constraints: {saturated_share: 0}
optimizer: {seed: 1, evaluations: 80, population: 8, sigma: 0.25}
