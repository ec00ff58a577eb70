# CI smoke target: the whole DAG on a reduced problem (deep-merged onto config/config.yaml).
bias_points: [1]
gate_times_ns: [16]
decoherence:
  coherence: {points: 41}
  virtual_z: {n_max: 3, coupling_scan: {points: 3}}
  idling: {points: 11}
