# The couplings that made user_chip.csv (make_user_chip.py): crowded30's design values changed by
# the perturbation (relative); `wahwah calibrate` should recover them within its intervals.
device: config/devices/crowded30.yaml
seed: 2026
design:
  lambda1_b: 0.5
  lambda2_b: 1.2
  lambda2_a: 2.4
perturbation:
  lambda1_b: -0.1
  lambda2_b: 0.15
  lambda2_a: -0.1
truth:
  lambda1_b: 0.45
  lambda2_b: 1.38
  lambda2_a: 2.16
