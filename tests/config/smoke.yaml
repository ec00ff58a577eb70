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
rb:                             # reduced RB: 8 sequences, 3 + 2 step times, short sequences
  gate_times_ns: [16]
  span_us: 1.5
  trains: 2
  randomisations: 4
  pauli_sets: [experiment]
  data_points: 8
  standard: {points: 3, tb_step_ns: 8.0}
  alternating: {points: 2, tb_step_ns: 8.0}
  bootstrap_resamples: 20
  extrapolation_points: 3
  noise_fit: {correlation_times_us: [0.95, 1.0, 1.25, 2.0], target_eps: 0.005}   # inside the reduced scan
protocol:                       # two repeats, every rule of the target protocol in rule all
  repeats: 2
  shots: [100]
  bootstrap_resamples: 10
  full: {enabled: true, repeats: 2, pauli_sets: [experiment], shots: [100, 400]}
  anatomy:                      # the anatomy of the alternating-DRAG error: coarse phase grid, short searches
    phases: 12
    phase_search: {points: 3, closed_evaluations: 6, open_evaluations: 2}
    first_points: 4
    extremes: 2
    crossed: {qa_sequences: 3, qb_sequences: 3}
qpt:                            # reduced tomography: 4 sequences, 3 idle times
  gate_times_ns: [16]
  t_idle_us: [0.0, 0.2, 0.4]
  trains: 2
  randomisations: 2
  bootstrap_resamples: 20
  wahwah_parameters: [optimised]
  heatmap_t_idle_us: 0.2
  budget: {t_idle_us: [0.2, 0.4]}
  distribution: {repeats: 2}    # issue 19 §4: two repeats of the 4-sequence tomography
readout:                        # the readout stage is cheap (seconds); fewer shots exercise the key
  shots: 2000
inference:                      # reduced fit, profile and predictive ensemble
  fit: {sobol_points: 4, starts: 1, max_nfev: 4, importance_draws: 8}
  profile: {points: 3, max_nfev: 2}
  predictive: {draws: 2, rb_sequences: 4, standard_tb_points: 2, qpt_sequences: 2, qpt_t_idle_us: [0.2, 0.4]}
  loo:                          # issue 20 §1 (target adequacy): two groups, tiny counts
    enabled: true
    groups: [phase_qb, beta]
    predictive: {draws: 2, rb_sequences: 2, standard_tb_points: 2, qpt_sequences: 1, qpt_t_idle_us: [0.2, 0.4]}
    profile: {points: 3, max_nfev: 1}
  model_comparison:             # issue 20 §2 (target adequacy): the bus variant, the LOO stage's tiny counts
    enabled: true
    line_bandwidths_MHz: [100.0]  # line_sensitivity: one bandwidth beside no line
beyond_rwa:                     # issue 20 §2 (target adequacy): the RB pulses without the RWA, coarse steps (seconds)
  enabled: true
  dt_ps: 8.0
  check_dt_ps: 16.0
  carrier_phases: 2
beyond:                         # robustness and AWG realism: one gate time, seconds (CI exercises the stage)
  enabled: true
  width: {max_MHz: 5.0, step_MHz: 0.5}
  bound:                        # the bound at one delta, a few t_g, one angle and threshold (seconds)
    thresholds: [1.0e-3]
    delta_MHz: {min: 57.0, max: 57.0, step: 30.0}
    tg_ns: {min: 12.0, max: 16.0, step: 2.0}
    thetas: [pi]
    chunks: 1
    max_iterations: 15
speed_map:
  bias_point_deltas: false      # the bound's smoke delta only (the map itself is not built here)
optimal:                        # the exported optimal pulses (beyond): one cheap start per seed
  random_starts: 0
  max_iterations: 40
chip:                           # the chip stage, reduced (seconds): CI builds it and the report shows it
  enabled: true
  collisions:                   # collision map and multi-spectator design: one theta, tiny searches
    thetas: [pi]
  design:
    grid: {n_Am: 5, n_fm: 5}
    optimiser_max_evals: 15
    multi_valleys: 1
    multi_starts: 1
    multi_max_evals: 30
    optimal_max_iterations: 5
  simultaneous:                 # simultaneous gates and RB: few relative phases, a short joint optimisation
    relative_phases: 8
    phase_points: 5             # the pair's relative-phase interpolant: exact enough for a smoke run
    joint: {basis: 4, phases: 3, max_iterations: 10}
