# The seed's rig (docs/model.md, Table of parameters) as a datasheet for nhms-model
# (docs/identification.md): every figure with its unit. `nhms-model config/datasheets/seed.yaml`
# gives models/nhms.xml's plant, value for value (tests/datasheet/datasheet_model_test.cc).
model: nhms

cylinder:
  rod: double                       # double rod: one area both sides
  area: 946 mm^2                    # seed Table 1 (annulus, each side)
  stroke: 100 mm                    # y in -50 .. 50 mm
  volume_a_at_mid_stroke: 1.2 L     # dead volume + half the swept volume + hoses: reconstruction
  volume_b_at_mid_stroke: 1.2 L

valve:
  # The shipped K_v = 3.56e-7 m^3/(s sqrt(Pa)) is "40 L/min at 35 bar per land" rounded to three
  # digits; 40 L/min would give 3.56348e-7. The figure that gives the shipped value to MuJoCo's six
  # digits is 39.9609 L/min (docs/identification.md says what 40 L/min changes in the paper run).
  rated_flow: 39.9609 L/min
  rated_pressure_drop: 35 bar       # per land
  natural_frequency: 80 Hz          # the spool's second order: reconstruction
  damping: 0.7
  overlap: 2 %                      # of the spool stroke
  rated_voltage: 10 V
  transition_pressure: 1 bar        # laminar-turbulent transition of the orifice

supply:
  supply_pressure: 100 bar
  tank_pressure: 0 bar

oil:
  effective_bulk_modulus: 7000 bar  # with hoses and entrained air: reconstruction
  leakage: 0.012 L/(min bar)        # 2e-12 m^3/(s Pa), across the piston: reconstruction

load:
  mass: 41 kg                       # seed Table 1
  spring: 65 N/mm                   # seed Table 1 (65000 N/m)
  damping: 500 N s/m                # seed Table 1

friction:
  lugre:                            # seed Table 1
    sigma0: 5880 N/m
    sigma1: 108 N s/m
    sigma2: 500 N s/m
    coulomb: 100 N
    static: 200 N
    stribeck_velocity: 1 mm/s
