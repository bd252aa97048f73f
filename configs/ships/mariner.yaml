# Mariner class cargo ship (seed 001, Table 2): 16 622 dwt, first-order Nomoto model.
# Rudder limits are the usual steering-gear values (the paper gives none).
name: mariner
length_m: 161.0          # Lpp
speed_mps: 7.7           # u, constant surge speed through the water
K_per_s: 0.185           # Nomoto gain K
T_s: 107.3               # Nomoto time constant T
rudder_max_deg: 35.0     # |delta| limit
rudder_rate_max_degps: 2.32   # |delta'| limit; 0 turns the rate limit off
