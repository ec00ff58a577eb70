# The calibrated model (config/README.md, "Inference"): every stage on the inference stage's posterior-mean
# device, results/inference/calibrated_device.yaml (written by a default run first).
#
#   snakemake --cores 2 --configfile config/calibrated.yaml
#
# Bias point 1 only: the inference calibrates the couplings where Table S2 and the stroboscopic,
# virtual-Z and RB data were taken. The omega_01^b drive's fitted 1-2 coupling on Q_b (2.0, from
# Table S3's Q_b DRAG beta of 0.7 ns at bias point 1) cannot play Table S3's Q_b DRAG rows at bias
# points 2 and 3 (beta = -0.1 ns: no amplitude reaches pi), which says the couplings move with Q_b's
# bias (the readout resonators' filter functions), something one device file per chip cannot express.
model: calibrated
bias_points: [1]
protocol:
  full: {models: [calibrated]}   # the run's device is the posterior mean itself
