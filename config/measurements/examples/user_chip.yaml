# Sidecar of user_chip.csv (docs/modelling/measurements.md)
description: 'Synthetic user chip: crowded30 with the omega_01^a drive''s couplings
  perturbed by lambda1_b -10%, lambda2_b +15%, lambda2_a -10%; SPAM-corrected populations
  with Gaussian noise, seed 2026'
populations: corrected
device: config/devices/crowded30.yaml
