# CI smoke target: the whole DAG on a reduced problem (deep-merged onto config/config.yaml).
bias_points: [1]
gate_times_ns: [16]
