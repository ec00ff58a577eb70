# CI smoke target: the whole DAG on a reduced problem (deep-merged onto config/config.yaml).
bias_points: [1]
gate_times_ns: [16]
decoherence:
  coherence: {points: 41}
  virtual_z: {n_max: 3, coupling_scan: {points: 3}}
  idling: {points: 11}
landscape:                      # coarse Fig. S3 grid: 9 x 9 points, 50 phases
  n_Am: 9
  n_fm: 9
  n_phases: 50
  optimiser_starts: 1
  optimiser_max_evals: 40
