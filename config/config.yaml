# Default run: the whole paper. Every key is explained in config/README.md.
device: config/devices/vesterinen2014.yaml
device_overrides: {}          # deep-merged onto the device file (e.g. Q_a anharmonicity)

bias_points: [1, 2, 3]        # Q_b bias points to simulate (keys of the device's bias_points)
gate_times_ns: [16, 20, 24]   # t_g of every gate

pulses:
  sigma_over_tg: 0.25         # sigma = t_g / 4 (sigma = 4 ns at t_g = 16 ns)
  edge_offset: false          # true: subtract the Gaussian's value at t = 0 (not in Eq. 1)
  sample_rate_GSps: 1.0       # clock of the exported (I, Q) waveforms
  # Table S3: optimised Q_a DRAG, Q_a Wah-Wah and Q_b DRAG pulses. Gates at (bias point,
  # t_g) pairs not listed here are calibrated as DRAG with beta found numerically.
  table:
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: wahwah, theta: pi,   Am: 0.9,    fm_MHz: 12.5, beta_ns: 0.9}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: wahwah, theta: pi/2, Am: 0.9,    fm_MHz: 25.0, beta_ns: 1.85}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 16, target: qb, envelope: drag,   theta: pi,   beta_ns: 0.7}
    - {bias_point: 1, tg_ns: 16, target: qb, envelope: drag,   theta: pi/2, beta_ns: 0.7}
    - {bias_point: 2, tg_ns: 16, target: qa, envelope: wahwah, theta: pi,   Am: 0.3585, fm_MHz: 99.6, beta_ns: 0.2}
    - {bias_point: 2, tg_ns: 16, target: qa, envelope: wahwah, theta: pi/2, Am: 0.6743, fm_MHz: 76.5, beta_ns: 0.2}
    - {bias_point: 2, tg_ns: 16, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.2}
    - {bias_point: 2, tg_ns: 16, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.2}
    - {bias_point: 2, tg_ns: 16, target: qb, envelope: drag,   theta: pi,   beta_ns: -0.1}
    - {bias_point: 2, tg_ns: 16, target: qb, envelope: drag,   theta: pi/2, beta_ns: -0.1}
    - {bias_point: 3, tg_ns: 16, target: qa, envelope: wahwah, theta: pi,   Am: -0.8,   fm_MHz: 17.5, beta_ns: 0.2}
    - {bias_point: 3, tg_ns: 16, target: qa, envelope: wahwah, theta: pi/2, Am: 0.5,    fm_MHz: 25.0, beta_ns: 0.3}
    - {bias_point: 3, tg_ns: 16, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.2}
    - {bias_point: 3, tg_ns: 16, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.2}
    - {bias_point: 3, tg_ns: 16, target: qb, envelope: drag,   theta: pi,   beta_ns: -0.1}
    - {bias_point: 3, tg_ns: 16, target: qb, envelope: drag,   theta: pi/2, beta_ns: -0.1}
    - {bias_point: 1, tg_ns: 20, target: qa, envelope: wahwah, theta: pi,   Am: 0.23,   fm_MHz: 13.8, beta_ns: 0.62}
    - {bias_point: 1, tg_ns: 20, target: qa, envelope: wahwah, theta: pi/2, Am: 0.68,   fm_MHz: 23.8, beta_ns: 0.95}
    - {bias_point: 1, tg_ns: 20, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 20, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 20, target: qb, envelope: drag,   theta: pi,   beta_ns: 0.68}
    - {bias_point: 1, tg_ns: 20, target: qb, envelope: drag,   theta: pi/2, beta_ns: 0.68}
    - {bias_point: 1, tg_ns: 24, target: qa, envelope: wahwah, theta: pi,   Am: -0.65,  fm_MHz: 15.0, beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 24, target: qa, envelope: wahwah, theta: pi/2, Am: 0.45,   fm_MHz: 22.5, beta_ns: 0.7}
    - {bias_point: 1, tg_ns: 24, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 24, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.6}
    - {bias_point: 1, tg_ns: 24, target: qb, envelope: drag,   theta: pi,   beta_ns: 0.7}
    - {bias_point: 1, tg_ns: 24, target: qb, envelope: drag,   theta: pi/2, beta_ns: 0.7}

calibration:
  xtol: 1.0e-6                  # convergence of (A_theta / first estimate, beta / ns)

numerics:
  levels: 4                     # levels kept per transmon (>= 3; 4 converges Fig. 2 to < 1e-3)
  dt_ns: 0.2                    # step of the 4th-order Magnus propagator (convergence: tests)

stroboscopic:                   # Figs 2 and S2
  bias_point: 1
  tg_ns: 16
  buffer_ns: 2.0                # t_b between pulses
  n_pulses: 4
  phase_step_deg: {pi: 237.0, pi/2: 319.0}
  pulse_parameters: paper       # paper: Table S3 beta, A calibrated; calibrated: (A, beta) calibrated

decoherence:                    # open-system engine, Table S2 coherence, virtual Z, idling
  bias_point: 1                 # bias point of the coherence, virtual-Z and idling experiments
  tg_ns: 16                     # gate time of the pulses they use
  pulse_parameters: paper       # which gates.csv rows: paper (Table S3 beta) or calibrated
  superop_dt_ns: 0.2            # Magnus step of pulse superoperators (convergence: tests)
  t_max_us: 4.0                 # longest sequence: sets the quasi-static quadrature nodes
  quadrature_tol: 1.0e-4        # tolerated error of the quasi-static dephasing factor up to t_max_us
  cache_dir: results/superops/cache   # hash-keyed superoperator cache
  correlation_time_us: {qa: null, qb: fitted}  # low-frequency noise: null = quasi-static, tau_c (us), or
                                              # fitted: to rb.noise_fit.target_eps (config/README.md)
  telegraph_states: 25          # members of the telegraph ensemble when a correlation time is set
  coherence:
    pulse_parameters: calibrated  # Ramsey/echo pulses: A and beta calibrated (see README)
    points: 81                  # free times per experiment
    ramsey_span: 3.0            # Ramsey window / Table S2 T2Ramsey
    echo_span: 3.0              # echo window / Table S2 T2echo
    fringes: 6                  # artificial-detuning periods across the Ramsey window
  virtual_z:
    n_max: 8                    # driven pulses n = 0 ... n_max inside the echo
    buffer_ns: 2.0              # buffer after each driven pulse
    axes: [x, y]                # rotation axes of the driven pulses
    qb_drive_coupling_to_qa: derived   # derived (Rabi table) | fitted (9.3 deg per pi) | a number
    coupling_scan: {min: 0.25, max: 2.5, points: 10}   # lambda_1 of the omega_01^b drive on Q_a
    optima_table: results/tables/wahwah_optima.csv   # optimised Wah-Wah pulses of the landscape stage (null: paper rows only)
  idling:
    transmon: qb
    t_max_us: 4.0
    points: 81
landscape:                      # Fig. S3 leakage landscapes and the Wah-Wah optimiser
  Am_min: -1.0                  # A_m grid (must contain A_m = 0, the DRAG column)
  Am_max: 1.0
  n_Am: 41
  fm_min_MHz: 0.0               # omega_m / 2pi grid
  fm_max_MHz: 100.0
  n_fm: 41
  n_phases: 200                 # phase steps phi in [0, 2pi); the map is the max over them
  n_pulses: 4                   # back-to-back Q_a pulses, phases phi, 2phi, ...
  buffer_ns: 2.0                # t_b after each pulse
  beta_start_ns: 0.5            # start of the DRAG calibration that seeds every row
  max_gate_error: 1.0e-2        # calibrated points with a larger gate error are invalid
  calibration_tol: 1.0e-7       # Newton step (A / A_est and beta / ns) at convergence
  max_iterations: 40            # Newton iterations per point
  dt_ns: 0.3                    # Magnus step of landscapes and optimiser (null: numerics.dt_ns); converged: tests
  optimiser_starts: 3           # deepest grid valleys refined by Nelder-Mead
  optimiser_max_evals: 200      # objective evaluations per start
  measured_procedure:           # Fig. S3 (a, c) by the experiment's procedure: figure figS3_measured_procedure
    enabled: true               # beta calibrated at f_m = min and max only, linear in f_m between (A_theta calibrated)
    n_phases: 80                # the caption's phase count for the measured maps
rb:                             # randomized benchmarking, Figs. 3 and S4 (config/README.md, "RB")
  bias_point: 1
  gate_times_ns: [16, 20, 24]
  span_us: 4.0                  # every sequence spans 4 us: N_max = floor((span/(t_g+t_b) - 1)/2)
  trains: 5                     # pseudo-random pi/2 trains per transmon
  randomisations: 8             # Pauli randomisations per train (5 x 8 = 40 sequences)
  seed: 2014                    # every draw (trains, Paulis, recoveries, bootstrap) follows from it
  pauli_sets: [experiment, corrected]   # the first is what the figures show
  data_points: 30               # N values per decay, evenly spaced from 0 to N_max
  drag_parameters: calibrated   # gates.csv rows of the DRAG pulses (A and beta calibrated)
  wahwah_parameters: [paper, optimised]   # Table S3 (A calibrated) and the RB operating point
  standard: {tb_min_ns: 2.0, tb_step_ns: 4.0, points: 12}
  alternating: {tb_min_ns: null, tb_step_ns: 4.0, points: 8}   # null: t_g + 4 ns
  virtual_z: true               # compensate the induced phases both ways (virtual-Z stage)
  bootstrap_resamples: 200      # resamples of the sequences for 95 % intervals
  extrapolation_points: 10      # linear EPS(t_s) fit over the first ten t_s
  noise_fit:                    # decoherence.correlation_time_us.qb: fitted uses this measurement
    correlation_times_us: [0.95, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0]   # scanned, and quasi-static (figure rb_noise)
    target_eps: 0.004           # Q_b minimal standard-RB EPS, t_s = 36 ns (Fig. 3b): consumed by the fit

protocol:                       # the paper's RB protocol repeated with fresh seeds (config/README.md, "protocol")
  cases: [qb_alternating_drag, qb_alternating_wahwah_paper, qb_standard, qa_standard]   # at rb's main t_g, shortest t_b
  pauli_sets: [experiment]      # the default run's study: 20 repeats of 40 sequences
  repeats: 20
  shots: [1000]                 # single shots per sequence and data point (readout-corrected; the paper gives none)
  bootstrap_resamples: 50       # per repeat, for its 95 % interval (its coverage of the exact eps)
  seed: 19
  full:                         # target `protocol`
    enabled: false              # true: rule all builds it too
    repeats: 200
    pauli_sets: [experiment]    # [experiment, corrected]: twice the time
    shots: [200, 1000, 5000]
    models: [supplement, calibrated]   # calibrated: the inference's posterior mean, its gates recalibrated
  anatomy:                      # issue 19 section 3, target `protocol`: Q_b's alternating-DRAG error split into parts
    phases: 72                  # relative phases of Fig. 2's train (per-pulse leakage averaged over them)
    phase_search: {span_deg: 30.0, points: 5, closed_evaluations: 30, open_evaluations: 8}   # best constant virtual Z
    first_points: 10            # a sequence's score: its mean fidelity over its first 10 data points
    extremes: 5                 # worst and best sequences compared
    crossed: {qa_sequences: 8, qb_sequences: 8}   # every Q_a sequence with every Q_b one: shares of the spread

qpt:                            # process tomography of idling Q_b, Figs. 4 and S5 (config/README.md, "QPT")
  gate_times_ns: [16, 20, 24]   # t_g of the Q_a RB pulses during the idle (each in rb.gate_times_ns)
  t_idle_us: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]
  tb_ns: 2.0                    # buffer after each Q_a pulse (back-to-back RB pulses, as in the paper)
  trains: 8                     # Q_a RB sequences: 8 seeds x 8 Pauli randomisations = 64
  randomisations: 8
  seed: 2015
  shots_per_sequence: 500       # readout shots per setting and sequence (shot noise of the voltages)
  bootstrap_resamples: 200      # resamples of the 64 sequences for the F_gate intervals
  wahwah_parameters: [paper, optimised]
  heatmap_t_idle_us: 1.0        # t_i of the transfer-matrix heat maps (figure qpt_ptm)
  budget:                       # error budget of the QPT shortfall to true idling (config/README.md, "QPT budget")
    gate_times_ns: [16]         # t_g of the budget (each in qpt.gate_times_ns); about 3 s each
    t_idle_us: [0.1, 0.25, 0.5, 1.0]
    variants: [full, no_noise, exact_virtual_z, no_qb_frequency_noise, no_qb_white_dephasing, no_qb_relaxation,
               qb_level2_flux_dispersion, one_over_f_amplitude_low, one_over_f_amplitude_high]
    level2_flux_dispersion: device   # kappa = d(anharmonicity)/d(f01) of Q_b; device: slope over the bias points (+0.029)
  distribution:                 # issue 19 §4 (target protocol): the QPT experiment repeated with fresh seeds
    repeats: 12                 # fresh Q_a sequences and shot noise each (about 8 s CPU per repeat and Q_a scenario)
    tg_ns: 16                   # t_g of the Q_a RB pulses (one of qpt.gate_times_ns)
    t_idle_us: null             # null: qpt.t_idle_us
    seed: 1904
    batch: 2                    # repeats simulated at once (about 160 MB each)

readout:                        # dispersive readout, beta calibration, 1-2 pulses, tune-up (config/README.md, "Readout")
  tg_ns: 16                     # t_g of the preparation and tune-up pulses (one of gate_times_ns); at rb.bias_point
  shots: 10000                  # shots per setting: beta error ~0.6 % of the 0-1 separation, below the preparation errors
  seed: 2014                    # seeds the shot noise of the calibration and the tune-up
  buffer_ns: 2.0                # t_b after each pulse (preparations and tune-up pairs)
  tuneup_fraction: 0.2          # the tune-up also runs with A_theta and beta mis-set by +- this
  beta12_start_ns: 0.3          # start of the 1-2 DRAG calibration (A and beta calibrated)

speed_map:                      # beyond the paper: shortest t_g meeting the thresholds vs delta (config/README.md, "Speed-limit map")
  enabled: false                # true: `rule all` builds it too; `snakemake --cores 2 speed_limit_map` builds it either way
  bias_point: 1                 # everything but Q_b's f01 as at this bias point
  delta_MHz: {min: -150.0, max: 150.0, step: 10.0}   # delta/2pi = f12_b - f01_a, Q_b's f01 swept
  bias_point_deltas: true       # also the delta of each bias point of the device (+57, -60, -81 MHz)
  tg_ns: {min: 8.0, max: 32.0, step: 0.5}
  thetas: [pi, pi/2]
  max_P2b: 1.0e-3               # max over phi of P2b after the landscape's pulse train
  max_gate_error: 1.0e-3        # average gate error of the Q_a pulse (up to a virtual Z)
  search: bisect                # Wah-Wah along t_g: bisect (assumes monotone), scan (first that meets), full
  chunks: 2                     # jobs over delta (interleaved), one core each
  operating_tg_ns: 16.0         # the paper's operating t_g, marked on the figure
  landscape: {Am_min: -1.0, Am_max: 1.0, n_Am: 11, fm_min_MHz: 0.0, fm_max_MHz: 150.0, n_fm: 11,
              optimiser_starts: 1, optimiser_max_evals: 60}   # coarse grid + Nelder-Mead of the Wah-Wah search

beyond:                         # beyond the paper: robustness and AWG realism (config/README.md, "Robustness and AWG realism")
  enabled: false                # true: `rule all` builds it too; `snakemake --cores 2 beyond` builds it either way
  bias_point: 1                 # operating points of this bias point, at every gate_times_ns
  families: [drag, wahwah, optimal]   # drag: gates table (calibrated); wahwah: wahwah_optima.csv *_opt; optimal: results/waveforms/optimal_bias<b>.csv (registry: experiments/robustness.py)
  thetas: [pi, pi/2]
  delta_error_MHz: 5.0          # Q_b f12 moved by +- this (delta error)
  amplitude_error: 0.02         # A_theta scaled by 1 +- this
  max_P2b: 1.0e-3               # robustness width: the delta-error range with max_phi P2b below this
  width: {max_MHz: 20.0, step_MHz: 0.25}   # scan of the width (edges bisected)
  awg:                          # the AWG model (wahwah.physics.awg): samples -> DAC bits -> zero-order hold -> low-pass
    sample_rate_GSps: null      # null: pulses.sample_rate_GSps (the clock of results/waveforms/)
    filter: first_order         # first_order (RC) or gaussian
    bandwidth_MHz: 100.0        # 3 dB bandwidth of the low-pass
    bits: [8, 10, 14]           # DAC resolutions, one case each
    full_scale_MHz: null        # DAC full scale (Omega / 2pi); null: each pulse's largest |I| or |Q| sample
  bound:                        # the quantum speed limit: shortest t_g of each family vs delta (config/README.md, "Speed-limit map")
    thresholds: [1.0e-3, 1.0e-4]  # each: max_phi P2b and gate error both <= it
    delta_MHz: {min: -150.0, max: 150.0, step: 30.0}   # coarser than speed_map's (10 MHz), plus the bias points' deltas
    tg_ns: {min: 4.0, max: 32.0, step: 1.0}            # whole samples at pulses.sample_rate_GSps
    thetas: [pi, pi/2]
    chunks: 2                   # jobs over delta, one core each
    max_iterations: 40          # L-BFGS-B iterations per start of the optimal search (warm-started)
    random_starts: 0

model: supplement               # supplement: the paper's model; calibrated: every stage with the inference's posterior mean
                                # (needs results/inference/calibrated_device.yaml from a default run first; see config/calibrated.yaml)

inference:                      # calibrate the uncertain couplings on Figs. 2, S2, S3, Table S3 and the phases (config/README.md, "Inference")
  enabled: true                 # false: no inference stage (and no predictions, sensitivity or calibrated column)
  # Priors: centre = the device file's value (the supplement's); width = 1 sd, argued in config/README.md.
  parameters:
    - {name: lambda1_b, width: 0.15}               # omega_01^a drive on Q_b 0-1 (0.5): filter-function estimate, 30 %
    - {name: lambda2_b, width: 0.36}               # omega_01^a drive on Q_b 1-2 (1.2): filter-function estimate, 30 %
    - {name: lambda2_a, width: 0.72}               # omega_01^a drive on Q_a 1-2 (2.4): 30 %
    - {name: lambda1_qb_drive_on_qa, width: 0.5}   # omega_01^b drive on Q_a 0-1 (Rabi-derived 1.0): 50 %
    - {name: lambda2_qb_drive_on_qb, width: 0.625}  # omega_01^b drive on Q_b 1-2 (Rabi-derived 1.25): 50 %
    - {name: delta_offset_MHz, width: 10.0}        # Q_b f12 offset (0): the paper's frequencies disagree by 10 MHz
  # Training data: value, 1-sd uncertainty and where it comes from (config/README.md, "Inference"): the
  # paper's, as a measurement file (docs/modelling/measurements.md); `observations` may add entries inline.
  measurements: [config/measurements/vesterinen2014.csv]
  fit: {sobol_points: 16, box: 2.5, starts: 2, max_nfev: 30, seed: 2013, importance_draws: 32}
  profile: {parameter: lambda2_b, points: 3, span: 2.5, max_nfev: 5}   # the likelihood profile along one parameter (+ mean +- 1, 2 sd)
  predictive:                   # posterior-predictive RB and QPT at t_g = tg_ns (config/README.md, "Inference")
    tg_ns: 16
    draws: 6                    # posterior draws at reduced counts (the 68 % intervals), beside the full posterior mean
    seed: 2016
    chunks: 2                   # jobs the members are spread over
    rb_sequences: 8             # of the RB stage's sequences (the first ones), per reduced member
    standard_tb_points: 4       # first t_b of rb.standard per reduced member (the intercept)
    qpt_sequences: 4            # of tomography's Q_a sequences, per reduced member
    qpt_t_idle_us: [0.1, 0.2, 0.3, 0.5, 1.0]
  loo:                          # which data pin what (issue 20 §1; target `adequacy`; docs/modelling/inference_loo.md)
    enabled: false              # true: `rule all` builds the adequacy outputs too (the default run leaves them to `adequacy`)
    groups: [fig2, figS2, figS3, bias23, phase_qb, phase_qa, beta]   # each left out in turn (analysis/inference_loo.py GROUPS)
    discrepancy: {enabled: true, prior_sd_log: 1.0}   # sigma_g -> s_g sigma_g, half-normal prior on log s_g with this scale
    predictive: {draws: 3, seed: 2020, rb_sequences: 16, standard_tb_points: 2, qpt_sequences: 4, qpt_t_idle_us: [0.1, 0.3, 1.0]}   # reduced held-out RB/QPT per variant
    profile: {parameter: lambda2_b, points: 9, span: 3.0, max_nfev: 6}   # the posterior's shape over the prior box

chip:                           # beyond the paper: N transmons on one feedline (target chip; config/README.md, "Chips of N transmons")
  enabled: false                # true: rule all builds it too
  device: config/devices/four_transmon_example.yaml   # hypothetical four-transmon chip (qa, qb as in the paper)
  bias_point: 1
  tg_ns: 16                     # gate time of every pulse of the stage
  # collision map and multi-spectator design
  collisions:
    window_MHz: 500.0           # transitions within |delta| <= this of a carrier are listed neighbours
    endangered_P2: 1.0e-4       # endangered: DRAG's max_phi P2 of the spectator above this (the probe of Fig. S3)
    thetas: [pi, pi/2]
  design:
    grid: {Am_min: -1.0, Am_max: 1.0, n_Am: 9, fm_min_MHz: 0.0, fm_max_MHz: 150.0, n_fm: 9}  # single-modulation search
    optimiser_starts: 1         # Nelder-Mead starts (grid valleys) per single-spectator Wah-Wah
    optimiser_max_evals: 60
    multi_valleys: 2            # grid valleys per spectator in the multi-modulation seeds
    multi_starts: 2             # Nelder-Mead starts of the multi-modulation Wah-Wah
    multi_max_evals: 120
    optimal_max_iterations: 60  # L-BFGS-B iterations of the multi-spectator optimal pulse (else `optimal`'s settings)
    optimal_random_starts: 0
    spectator_error_weight: 1.0 # weight of the spectators' qubit errors (0-1 neighbours) in the optimal pulse's objective
    max_gate_error: 1.0e-3      # cap on the drive's own gate error; the recommendation: least worst-spectator damage within it
  # simultaneous gates and simultaneous RB
  simultaneous:
    pair: [qa, qb]              # driven at once (the RB engine's pair; first: the Wah-Wah transmon)
    families: [drag, wahwah, joint]   # drag: both DRAG; wahwah: first Table S3 Wah-Wah (A calibrated), second DRAG;
                                # joint: both sine series optimised together under simultaneous driving
    joint: {basis: 8, phases: 8, max_amplitude_MHz: 100.0, alone_weight: 1.0, max_iterations: 100}   # joint optimiser (from
                                # DRAG): mean over phases of both errors + alone_weight x each played alone
    relative_phases: 64         # relative carrier phases of the gate table's mean and worst case
    phase_points: 15            # odd K of the relative-phase interpolant of the RB pair superoperators
    tb_ns: 2.0                  # buffer of standard and simultaneous RB, t_s = 2 (t_g + t_b)
    alternating_tb_ns: null     # buffer of alternating RB; null: t_g + 4 ns

optimal:                        # `wahwah design --family optimal`: sine-series Q_a pulses as played (config/README.md, "Optimal pulses")
  basis: 12                     # sine terms per quadrature, 2 <= K <= t_g * sample_rate_GSps
  max_amplitude_MHz: 100.0      # bound on |Omega| / 2pi of the played samples (soft penalty; true peak reported)
  leakage_weight: 1.0           # weight of the smooth max over phi of P2b beside the gate error
  smooth_max_power: 16.0        # q of (mean_phi P2b^q)^(1/q), the surrogate of max_phi P2b
  random_starts: 2              # seeded random starts beside the DRAG and Wah-Wah starts
  max_iterations: 300           # L-BFGS-B iterations per start
  seed: 1
  robust_MHz: 0.0               # robust design (--robust-MHz): worst case over delta +- this (MHz), 0 <= D < |delta|; 0: nominal
  robust_points: 3              # delta offsets spanning +-robust_MHz of that worst case (>= 3; odd: delta included)

