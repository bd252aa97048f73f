# Ocean passage (seed 001, Fig. 7): the same ship and current, no corridor; the tuner
# fixes K1 = 1 and adjusts K2 for economy. Keys left out come from coastal.yaml.
name: ocean
mode: ocean
guidance:
  law: paper
  K1: 1.0                # fixed in ocean mode
  K2: 72.0               # the paper's ocean optimum (Delta = 554.4 m)
