# Robust tuning of casc's outer and pressure loops (docs/control.md "Robust tuning: nhms-tune"):
# the worst MPA 0-9 s of the paper scenario over eight of the robustness cases, every run stable
# and never saturated, checked on sixteen plant cases it never sees.
# Run: nice -n 10 build/bin/nhms-tune config/tune/casc.yaml --out results/tune/casc --jobs 2
controller: casc
sweep: config/tune/casc_tuning.yaml
held_out: config/tune/casc_held_out.yaml
keys:
  casc.backstepping.l1: {lo: 70, hi: 160}               # 1/s; l1_schedule.l1_low (60) below
  casc.backstepping.l2: {lo: 40, hi: 120}               # 1/s
  casc.pid.kp: {lo: 6.0e-7, hi: 3.0e-6, scale: log}     # V/Pa
  casc.pid.ki: {lo: 4.0e-5, hi: 2.5e-4, scale: log}     # V/(Pa s)
objective: {metric: mpa, window: 0-9, over_cases: worst}
constraints: {saturated_share: 0}
optimizer: {seed: 1, evaluations: 64, population: 8, sigma: 0.25}
