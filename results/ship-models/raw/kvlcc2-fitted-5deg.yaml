# Nomoto ship fitted by fit-nomoto 0.1.0 from '/work/main/results/ship-models/raw/kvlcc2-step-5.csv' (6001 samples, t = 0.0 .. 600.0 s).
# Standard errors (1 sigma, from the Jacobian at the solution):
#   K_per_s: +- 3.164e-05 1/s
#   T_s: +- 0.2501 s
#   correlation of K and T: 0.7008
# Rudder bias -0.0 +- 0.0 deg (not part of the ship: the log's rudder that holds r = 0 is minus this).
# rms yaw-rate residual 0.007532 deg/s; solver converged.
# K and T hold at the speed of the log. Not fitted (from the flags): length_m (--length-m), speed_mps
# (--speed-mps), rudder_max_deg (--rudder-max-deg), rudder_rate_max_degps (--rudder-rate-max-degps).
name: "fitted"
model: nomoto
length_m: 320.0
speed_mps: 7.97
K_per_s: 0.05412841719    # +- 3.164e-05
T_s: 102.5949522    # +- 0.2501
rudder_max_deg: 35.0
rudder_rate_max_degps: 2.32
