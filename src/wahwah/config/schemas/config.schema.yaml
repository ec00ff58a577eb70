$schema: "https://json-schema.org/draft/2020-12/schema"
title: wahwah run configuration (config/config.yaml)
type: object
additionalProperties: false
required: [device, bias_points, gate_times_ns, pulses, calibration, numerics, stroboscopic]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  theta: {type: string, enum: [pi, pi/2]}
properties:
  device: {type: string, description: path of the device YAML file}
  device_overrides: {type: object, default: {}, description: deep-merged onto the device file}
  bias_points:
    description: "Q_b bias points to simulate (keys of the device's `bias_points`)"
    type: array
    minItems: 1
    items: {type: integer}
  gate_times_ns:
    description: "gate times t_g of all calibrated gates"
    type: array
    minItems: 1
    items: {$ref: "#/$defs/positive"}
  pulses:
    description: "pulse shapes (Eqs. 1-2) and Table S3's pulse parameters"
    type: object
    additionalProperties: false
    required: [table]
    properties:
      sigma_over_tg: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.25, description: "Gaussian width sigma / t_g (sigma = 4 ns at 16 ns)"}
      edge_offset: {type: boolean, default: false, description: "subtract the Gaussian's edge value (not in Eq. 1)"}
      sample_rate_GSps: {$ref: "#/$defs/positive", default: 1.0, description: "clock of the exported (I, Q) waveforms"}
      table:
        description: "rows `{bias_point, tg_ns, target, envelope, theta, Am, fm_MHz, beta_ns}`"
        type: array
        items:
          type: object
          additionalProperties: false
          required: [bias_point, tg_ns, target, envelope, theta, beta_ns]
          properties:
            bias_point: {type: integer, description: "bias point of the row (a key of the device's bias_points)"}
            tg_ns: {$ref: "#/$defs/positive", description: "gate time t_g of the row"}
            target: {type: string, enum: [qa, qb], description: "the transmon the pulse drives"}
            envelope: {type: string, enum: [drag, wahwah], description: "drag (A_m = 0) or wahwah (modulated, Eq. 2)"}
            theta: {$ref: "#/$defs/theta", description: "rotation angle"}
            Am: {type: number, minimum: -1, maximum: 1, default: 0.0, description: "Wah-Wah modulation amplitude A_m (relative)"}
            fm_MHz: {type: number, minimum: 0, default: 0.0, description: "Wah-Wah modulation frequency omega_m / 2pi"}
            beta_ns: {type: number, description: "DRAG coefficient beta of Table S3"}
  calibration:
    description: "the gate calibration of A_theta and beta"
    type: object
    additionalProperties: false
    properties:
      xtol: {type: number, exclusiveMinimum: 0, maximum: 0.01, default: 1.0e-6, description: "convergence of A_theta / first estimate and of beta (ns)"}
  numerics:
    description: "truncation and propagator step of every closed-system simulation"
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 3, maximum: 8, default: 4, description: "levels per transmon (3 to 8); 3 is the paper's truncation"}
      dt_ns: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "step of the 4th-order Magnus propagator"}
  stroboscopic:
    description: "Figs. 2 and S2: populations during a train of Q_a pulses"
    type: object
    additionalProperties: false
    properties:
      bias_point: {type: integer, default: 1, description: "bias point of Figs. 2 and S2"}
      tg_ns: {$ref: "#/$defs/positive", default: 16, description: "gate time of Figs. 2 and S2"}
      buffer_ns: {type: number, minimum: 0, default: 2.0, description: "buffer t_b after each pulse"}
      n_pulses: {type: integer, minimum: 1, default: 4, description: "pulses in the train"}
      phase_step_deg:
        description: "phase step phi (pulse j has phase j*phi)"
        type: object
        additionalProperties: false
        properties:
          pi: {type: number, default: 237.0, description: "phase step phi of the pi train (Fig. 2)"}
          pi/2: {type: number, default: 319.0, description: "phase step phi of the pi/2 train (Fig. S2)"}
      pulse_parameters: {type: string, enum: [paper, calibrated], default: paper, description: "`paper`: Table S3 beta, A_theta calibrated; `calibrated`: both calibrated"}
  decoherence:
    description: "the open-system model (Table S2) and the coherence, virtual-Z and idling experiments"
    type: object
    additionalProperties: false
    default: {}
    properties:
      bias_point: {type: integer, default: 1, description: "bias point of the coherence, virtual-Z and idling experiments (Table S2 is measured there)"}
      tg_ns: {$ref: "#/$defs/positive", default: 16, description: "gate time of the pulses these experiments use"}
      pulse_parameters: {type: string, enum: [paper, calibrated], default: paper, description: "which `gates.csv` rows they use (`paper` or `calibrated`)"}
      superop_dt_ns: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "Magnus step of gate superoperators; converged to <= 1e-6 (spectral norm) by `tests/test_superop.py`"}
      t_max_us: {$ref: "#/$defs/positive", default: 4.0, description: "longest sequence any stage simulates; sets the quasi-static quadrature nodes"}
      quadrature_tol: {type: number, exclusiveMinimum: 0, maximum: 0.1, default: 1.0e-4, description: "allowed error of the quasi-static dephasing factor up to `t_max_us`"}
      cache_dir: {type: string, default: results/superops/cache, description: "hash-keyed superoperator cache (`<key>.npz`)"}
      correlation_time_us:
        description: "low-frequency noise per transmon: null quasi-static, a number a telegraph ensemble, fitted (Q_b) the RB stage's fit"
        type: object
        additionalProperties: false
        default: {}
        properties:
          qa: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: null, description: "low-frequency noise per transmon: `null` quasi-static (Gauss-Hermite), a number: telegraph ensemble with that correlation time; `fitted` (Q_b only): the tau_c the RB stage's noise fit gives (see \"Randomized benchmarking\")"}
          qb: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}, {type: string, enum: [fitted]}], default: null, description: "low-frequency noise per transmon: `null` quasi-static (Gauss-Hermite), a number: telegraph ensemble with that correlation time; `fitted` (Q_b only): the tau_c the RB stage's noise fit gives (see \"Randomized benchmarking\")"}
      telegraph_states: {type: integer, minimum: 3, maximum: 80, default: 25, description: "members of a telegraph ensemble (fluctuators + 1)"}
      coherence:
        description: "simulated Ramsey and echo experiments (Table S2)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          pulse_parameters: {type: string, enum: [paper, calibrated], default: calibrated, description: "gates of the Ramsey / echo experiments (see \"Fits\")"}
          points: {type: integer, minimum: 11, default: 81, description: "free times per Ramsey / echo experiment"}
          ramsey_span: {$ref: "#/$defs/positive", default: 3.0, description: "Ramsey window in units of Table S2's T2Ramsey"}
          echo_span: {$ref: "#/$defs/positive", default: 3.0, description: "echo window in units of Table S2's T2echo"}
          fringes: {$ref: "#/$defs/positive", default: 6, description: "artificial-detuning periods across the Ramsey window"}
      virtual_z:
        description: "induced spectator phases per pulse (virtual-Z calibration)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_max: {type: integer, minimum: 2, default: 8, description: "driven pulses n = 0 ... n_max in the echo"}
          buffer_ns: {type: number, minimum: 0, default: 2.0, description: "buffer after each driven pulse"}
          axes:
            description: "rotation axes of the driven pulses"
            type: array
            minItems: 1
            items: {type: string, enum: [x, y]}
            default: [x, y]
          qb_drive_coupling_to_qa:
            description: "lambda_1 of the omega_01^b drive on Q_a for the Q_a rows: `derived` (the device file's: Rabi table 1.0, or the calibrated device's), `fitted` (the inference stage's posterior mean, fitted with the other couplings) or a number"
            oneOf:
              - {type: string, enum: [derived, fitted]}
              - {type: number, exclusiveMinimum: 0}
            default: derived
          coupling_scan:
            description: "scan of lambda_1 of the omega_01^b drive on Q_a"
            type: object
            additionalProperties: false
            default: {}
            properties:
              min: {$ref: "#/$defs/positive", default: 0.25, description: "scan of that lambda_1 (lambda_2/lambda_1 kept); also the root-finding bracket"}
              max: {$ref: "#/$defs/positive", default: 2.5, description: "scan of that lambda_1 (lambda_2/lambda_1 kept); also the root-finding bracket"}
              points: {type: integer, minimum: 2, default: 10, description: "scan of that lambda_1 (lambda_2/lambda_1 kept); also the root-finding bracket"}
          optima_table: {type: [string, "null"], default: null, description: "table of optimised Wah-Wah pulses (the landscape stage); when set it becomes an input and adds `parameters: optimised` rows"}
      idling:
        description: "true-idling simulation (figure idle_model)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          transmon: {type: string, enum: [qa, qb], default: qb, description: "true-idling simulation (figure `idle_model`)"}
          t_max_us: {$ref: "#/$defs/positive", default: 4.0, description: "true-idling simulation (figure `idle_model`)"}
          points: {type: integer, minimum: 2, default: 81, description: "true-idling simulation (figure `idle_model`)"}
  rb:
    type: object
    additionalProperties: false
    default: {}
    description: randomized benchmarking (Figs. 3 and S4)
    properties:
      bias_point: {type: integer, default: 1, description: "bias point of the RB stage"}
      gate_times_ns:
        description: "t_g of RB (each must be in `gate_times_ns`); 16 ns is Fig. 3, the others Fig. S4"
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive"}
        default: [16, 20, 24]
      span_us: {$ref: "#/$defs/positive", default: 4.0, description: "every sequence spans this: N_max = floor((span/(t_g+t_b) - 1)/2); <= `decoherence.t_max_us`"}
      trains: {type: integer, minimum: 1, default: 5, description: "pi/2 trains per transmon and Pauli randomisations of each (40 sequences)"}
      randomisations: {type: integer, minimum: 1, default: 8, description: "pi/2 trains per transmon and Pauli randomisations of each (40 sequences)"}
      seed: {type: integer, minimum: 0, default: 2014, description: "seeds the trains, Paulis and recoveries (per transmon and Pauli set) and the bootstrap"}
      pauli_sets:
        description: "`experiment`: {I, +-X, +-Y} 1/5 each (what was run); `corrected`: I 1/4, +-X, +-Y, +-Z 1/8 (Z virtual); the first is what fig3/figS4 fill, the others are open markers beside it"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [experiment, corrected]}
        default: [experiment, corrected]
      data_points: {type: integer, minimum: 4, default: 30, description: "N values per decay, evenly spaced on 0 ... N_max"}
      drag_parameters: {type: string, enum: [paper, calibrated], default: calibrated, description: "`gates.csv` rows of the DRAG pulses (`calibrated`: A and beta; `paper`: Table S3 beta)"}
      wahwah_parameters:
        description: "Q_a Wah-Wah pulse sets: Table S3 (A calibrated), the RB operating point of the optimiser"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [paper, optimised]}
        default: [paper, optimised]
      standard:
        description: "t_b scan of standard RB"
        type: object
        additionalProperties: false
        default: {}
        properties:
          tb_min_ns: {type: number, minimum: 0, default: 2.0, description: "t_b scan of standard RB"}
          tb_step_ns: {$ref: "#/$defs/positive", default: 4.0, description: "t_b scan of standard RB"}
          points: {type: integer, minimum: 1, default: 12, description: "t_b scan of standard RB"}
      alternating:
        description: "t_b scan of alternating RB"
        type: object
        additionalProperties: false
        default: {}
        properties:
          tb_min_ns: {oneOf: [{type: "null"}, {type: number, minimum: 0}], default: null, description: "t_b scan of alternating RB; `null` = t_g + 4 ns; a smaller value is rejected"}
          tb_step_ns: {$ref: "#/$defs/positive", default: 4.0, description: "t_b scan of alternating RB; `null` = t_g + 4 ns; a smaller value is rejected"}
          points: {type: integer, minimum: 1, default: 8, description: "t_b scan of alternating RB; `null` = t_g + 4 ns; a smaller value is rejected"}
      virtual_z: {type: boolean, default: true, description: "compensate the induced phases both ways (`false`: the gates' own virtual Z only)"}
      bootstrap_resamples: {type: integer, minimum: 10, default: 200, description: "resamples of the sequences for the 95 % intervals"}
      extrapolation_points: {type: integer, minimum: 3, default: 10, description: "the linear EPS(t_s) fit uses the first this many t_s"}
      noise_fit:
        description: "Q_b's noise correlation time fitted to its standard-RB baseline (figure rb_noise)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          correlation_times_us:
            description: "tau_c scanned for figure `rb_noise` (and the fit); quasi-static is always added"
            type: array
            minItems: 2
            items: {$ref: "#/$defs/positive"}
            default: [0.95, 1.0, 1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0]
          target_eps: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.004, description: "the measurement `decoherence.correlation_time_us.qb: fitted` is fitted to: Q_b's standard-RB EPS at t_b = `rb.standard.tb_min_ns` (paper: 0.4 %, Fig. 3b)"}
  protocol:
    type: object
    additionalProperties: false
    default: {}
    description: the paper's RB protocol repeated with fresh seeds (issue 19, section 2), at the RB stage's main t_g
    properties:
      cases:
        description: "the cases repeated; also `qb_alternating_wahwah_optimised` (each Wah-Wah set must be in `rb.wahwah_parameters`)"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [qb_alternating_drag, qb_alternating_wahwah_paper, qb_alternating_wahwah_optimised,
                                     qb_standard, qa_standard]}
        default: [qb_alternating_drag, qb_alternating_wahwah_paper, qb_standard, qa_standard]
      pauli_sets:
        description: "Pauli sets of the default run's study"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [experiment, corrected]}
        default: [experiment]
      repeats: {type: integer, minimum: 2, default: 20, description: "repeats per case in the default run (>= 2)"}
      shots:
        description: "single shots per sequence and data point (each >= 1); the first is the scorecard's and the figure's"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 1}
        default: [1000]
      bootstrap_resamples: {type: integer, minimum: 10, default: 50, description: "resamples of each repeat's sequences for its interval (>= 10)"}
      seed: {type: integer, minimum: 0, default: 19, description: "seeds every draw, readout and bootstrap of the study"}
      full:
        type: object
        additionalProperties: false
        default: {}
        description: the target `protocol` (the full study; in rule all only if enabled)
        properties:
          enabled: {type: boolean, default: false, description: "true: rule all builds the full study too (the smoke config does)"}
          repeats: {type: integer, minimum: 2, default: 200, description: "the target `protocol` (add `corrected` for the proper Pauli set: twice the time)"}
          pauli_sets:
            description: "the target `protocol` (add `corrected` for the proper Pauli set: twice the time)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: string, enum: [experiment, corrected]}
            default: [experiment]
          shots:
            description: "the target `protocol` (add `corrected` for the proper Pauli set: twice the time)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 1}
            default: [200, 1000, 5000]
          models:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: string, enum: [supplement, calibrated]}
            default: [supplement]
            description: >-
              device models the full study repeats under: supplement (the paper's model), calibrated (the
              inference stage's posterior mean, its gates recalibrated; needs inference.enabled). The run's
              own model (key `model`) must be listed
      anatomy:
        type: object
        additionalProperties: false
        default: {}
        description: >-
          the anatomy of Q_b's error per step in alternating RB with Q_a DRAG pulses (issue 19, section 3; target
          `protocol`), at rb's main t_g, shortest alternating t_b and first Pauli set
          (docs/modelling/alt_drag_anatomy.md)
        properties:
          phases:
            type: integer
            minimum: 4
            default: 72
            description: >-
              relative phases phi on [0, 2 pi) of Fig. 2's train (n pulses of phases phi, 2 phi, ...): the per-pulse
              leakage is averaged over them (exact once the grid is finer than twice the train's harmonic order)
          phase_search:
            type: object
            additionalProperties: false
            default: {}
            description: >-
              the best constant virtual Z pair (alpha_pi, alpha_pi/2) of the Q_a pulses on Q_b, minimising the exact
              EPS: a points x points grid of +-span_deg around the exact closed-system phases on the noiseless
              model, Nelder-Mead on it, then Nelder-Mead on the full model
            properties:
              span_deg: {type: number, exclusiveMinimum: 0, maximum: 180, default: 30.0, description: "half-width of the grid around the exact phases (deg)"}
              points: {type: integer, minimum: 1, default: 5, description: grid points per phase (1 - no grid)}
              closed_evaluations: {type: integer, minimum: 0, default: 30,
                                   description: Nelder-Mead evaluations on the noiseless model}
              open_evaluations: {type: integer, minimum: 0, default: 8,
                                 description: "Nelder-Mead evaluations on the full model (each about 1 s)"}
          first_points:
            type: integer
            minimum: 2
            default: 10
            description: >-
              a sequence's score is its mean fidelity over its first this many data points (the paper fits the
              first ten)
          extremes:
            type: integer
            minimum: 1
            default: 5
            description: worst and best sequences whose features are averaged (at most half the sequences)
          crossed:
            type: object
            additionalProperties: false
            default: {}
            description: >-
              the crossed design: every one of qa_sequences Q_a sequences with every one of qb_sequences Q_b
              sequences (taken evenly over the RB stage's), for the shares of the spread each carries
            properties:
              qa_sequences: {type: integer, minimum: 2, default: 8, description: "Q_a sequences of the crossed design"}
              qb_sequences: {type: integer, minimum: 2, default: 8, description: "Q_b sequences of the crossed design"}
  qpt:
    type: object
    additionalProperties: false
    default: {}
    description: process tomography of idling Q_b (Figs. 4 and S5), at rb.bias_point
    properties:
      gate_times_ns:
        description: "t_g of the Q_a RB pulses during the idle (each must be in `rb.gate_times_ns`)"
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive"}
        default: [16, 20, 24]
      t_idle_us:
        description: "idle times t_i (16); with the preparation and pre-rotation pulses within `decoherence.t_max_us`"
        type: array
        minItems: 2
        items: {type: number, minimum: 0}
        default: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]
      tb_ns: {type: number, minimum: 0, default: 2.0, description: "buffer after each Q_a pulse during the idle"}
      trains: {type: integer, minimum: 1, default: 8, description: "Q_a RB sequences (8 seeds x 8 Pauli randomisations = 64)"}
      randomisations: {type: integer, minimum: 1, default: 8, description: "Q_a RB sequences (8 seeds x 8 Pauli randomisations = 64)"}
      seed: {type: integer, minimum: 0, default: 2015, description: "Q_a RB sequences (8 seeds x 8 Pauli randomisations = 64)"}
      shots_per_sequence: {type: integer, minimum: 1, default: 500, description: "readout shots per setting and sequence"}
      bootstrap_resamples: {type: integer, minimum: 10, default: 200, description: "resamples of the sequences for the F_gate intervals"}
      wahwah_parameters:
        description: "Q_a Wah-Wah pulse sets (each in `rb.wahwah_parameters`)"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [paper, optimised]}
        default: [paper, optimised]
      heatmap_t_idle_us: {type: number, minimum: 0, default: 1.0, description: "t_i of figure `qpt_ptm` (one of `t_idle_us`)"}
      budget:
        type: object
        additionalProperties: false
        default: {}
        description: error budget of the shortfall to true idling (exact process, variants)
        properties:
          gate_times_ns:
            description: "t_g of the QPT budget (each in `qpt.gate_times_ns`; about 3 s each)"
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
            default: [16]
          t_idle_us:
            description: "idle times of the budget (> 0, within `decoherence.t_max_us`)"
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            default: [0.1, 0.25, 0.5, 1.0]
          variants:
            type: array
            minItems: 1
            uniqueItems: true
            description: >-
              parts of the model switched off or changed, each run for true idling and every Q_a scenario
              (experiments/qpt_budget.py): full, no_noise, exact_virtual_z, no_qb_frequency_noise,
              no_qb_white_dephasing, no_qb_relaxation; qb_level2_flux_dispersion (|2b> moves by
              2 + kappa times Q_b's f01 excursion, kappa = level2_flux_dispersion); one_over_f_amplitude_low and
              _high (Q_b's 1/f amplitude at the two ends that reproduce Table S2's T1, T2Ramsey and T2echo:
              quasi-static, and the correlation time with no white dephasing). Must contain full
            items: {type: string, enum: [full, no_noise, exact_virtual_z, no_qb_frequency_noise,
                                         no_qb_white_dephasing, no_qb_relaxation, qb_level2_flux_dispersion,
                                         one_over_f_amplitude_low, one_over_f_amplitude_high]}
            default: [full, no_noise, exact_virtual_z, no_qb_frequency_noise, no_qb_white_dephasing,
                      no_qb_relaxation, qb_level2_flux_dispersion, one_over_f_amplitude_low,
                      one_over_f_amplitude_high]
          level2_flux_dispersion:
            oneOf: [{type: string, enum: [device]}, {type: number, minimum: -1, maximum: 1}]
            default: device
            description: >-
              kappa = d(anharmonicity)/d(f01) of Q_b (MHz per MHz) for the variant qb_level2_flux_dispersion;
              device: the least-squares slope over the device file's bias points (Table S1: +0.029)
      distribution:
        type: object
        additionalProperties: false
        default: {}
        description: >-
          issue 19 §4, target protocol: the whole QPT experiment (true idling, Q_a DRAG and Wah-Wah RB) repeated
          with fresh Q_a sequences and fresh shot noise; the distribution of F_gate - F_gate(true idle)
        properties:
          repeats: {type: integer, minimum: 2, default: 12, description: "repeats of the virtual experiment (about 8 s CPU each per Q_a scenario on the default config)"}
          tg_ns: {$ref: "#/$defs/positive", default: 16, description: "t_g of the Q_a RB pulses (one of qpt.gate_times_ns)"}
          t_idle_us:
            oneOf: [{type: "null"}, {type: array, minItems: 1, items: {type: number, minimum: 0}}]
            default: null
            description: "idle grid (us); null: qpt.t_idle_us"
          seed: {type: integer, minimum: 0, default: 1904, description: "seeds every repeat's Q_a sequences and shot noise (numpy SeedSequence)"}
          batch: {type: integer, minimum: 1, default: 2, description: "repeats simulated at once (memory: about 160 MB each on the default config)"}
  landscape:
    description: "Fig. S3's leakage landscapes and the Wah-Wah optimiser"
    type: object
    additionalProperties: false
    default: {}
    properties:
      Am_min: {type: number, minimum: -1, maximum: 0, default: -1.0, description: "A_m grid of Fig. S3; must contain A_m = 0 (the DRAG column)"}
      Am_max: {type: number, minimum: 0, maximum: 1, default: 1.0, description: "A_m grid of Fig. S3; must contain A_m = 0 (the DRAG column)"}
      n_Am: {type: integer, minimum: 3, default: 41, description: "A_m grid of Fig. S3; must contain A_m = 0 (the DRAG column)"}
      fm_min_MHz: {type: number, minimum: 0, default: 0.0, description: "omega_m / 2pi grid"}
      fm_max_MHz: {type: number, exclusiveMinimum: 0, default: 100.0, description: "omega_m / 2pi grid"}
      n_fm: {type: integer, minimum: 2, default: 41, description: "omega_m / 2pi grid"}
      n_phases: {type: integer, minimum: 1, default: 200, description: "phase steps phi = 2 pi k / n_phases; the map is the max over them"}
      n_pulses: {type: integer, minimum: 1, default: 4, description: "back-to-back Q_a pulses, phases phi, 2 phi, ..."}
      buffer_ns: {type: number, minimum: 0, default: 2.0, description: "buffer t_b after each pulse"}
      beta_start_ns: {type: number, default: 0.5, description: "start of the DRAG calibration that seeds every grid row"}
      max_gate_error: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-2, description: "calibrated points with a larger gate error are invalid (NaN)"}
      calibration_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, default: 1.0e-7, description: "Newton step (A / A_est and beta / ns) at convergence"}
      max_iterations: {type: integer, minimum: 1, default: 40, description: "Newton iterations per grid point"}
      dt_ns: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: 0.3, description: "Magnus step of the landscape and optimiser panels; null: numerics.dt_ns"}
      optimiser_starts: {type: integer, minimum: 1, default: 3, description: "deepest grid valleys refined by Nelder-Mead (Table S3's point is always a further start)"}
      optimiser_max_evals: {type: integer, minimum: 10, default: 200, description: "objective evaluations per start"}
      measured_procedure:
        type: object
        additionalProperties: false
        default: {}
        description: Fig. S3's measured maps by the experiment's procedure (beta interpolated in f_m), bias point 1, t_g = 16 ns
        properties:
          enabled: {type: boolean, default: true, description: "build `results/landscape/measured_bias1_tg16_{pi,pi2}.npz` and figure `figS3_measured_procedure` in `rule all`"}
          n_phases: {type: integer, minimum: 1, default: 80, description: "phases of the procedure's maximum (the caption's 80)"}
  readout:
    type: object
    additionalProperties: false
    default: {}
    description: dispersive readout, beta calibration, 1-2 pulses and the pulse tune-up (issue 9), at rb.bias_point
    properties:
      tg_ns: {$ref: "#/$defs/positive", default: 16, description: "t_g of the preparation, pre-rotation and tune-up pulses (must be one of `gate_times_ns`)"}
      shots: {type: integer, minimum: 1, default: 10000, description: "shots per setting (each preparation of the beta calibration, each tune-up pair); integer >= 1"}
      seed: {type: integer, minimum: 0, default: 2014, description: "seeds the shot noise: `[seed, transmon index, 0]` calibration, `[seed, transmon index, 1 + transition]` tune-up"}
      buffer_ns: {type: number, minimum: 0, default: 2.0, description: "t_b after each pulse (preparations and tune-up pairs)"}
      tuneup_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.2, description: "the tune-up also runs with A_theta and beta of the tuned pulses scaled by 1 +- this; in (0, 1)"}
      beta12_start_ns: {type: number, default: 0.3, description: "start of the 1-2 DRAG calibration (A and beta calibrated, `calibration.xtol`)"}
  speed_map:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      beyond the paper: shortest t_g at which DRAG and optimised Wah-Wah Q_a pulses meet the leakage and
      gate-error thresholds, against delta (target speed_limit_map; docs/modelling/speed_limit_map.md)
    properties:
      enabled: {type: boolean, default: false, description: "true: rule all builds the map too"}
      bias_point: {type: integer, default: 1, description: everything but Q_b's f01 as at this bias point}
      delta_MHz:
        type: object
        additionalProperties: false
        default: {}
        description: delta / 2pi = f12_b - f01_a, min, min + step, ... <= max
        properties:
          min: {type: number, default: -150.0, description: "the delta grid"}
          max: {type: number, default: 150.0, description: "the delta grid"}
          step: {$ref: "#/$defs/positive", default: 10.0, description: "the delta grid"}
      bias_point_deltas: {type: boolean, default: true, description: add the delta of every bias point of the device file}
      tg_ns:
        type: object
        additionalProperties: false
        default: {}
        description: gate times min, min + step, ... <= max
        properties:
          min: {$ref: "#/$defs/positive", default: 8.0, description: "the t_g grid"}
          max: {$ref: "#/$defs/positive", default: 32.0, description: "the t_g grid"}
          step: {$ref: "#/$defs/positive", default: 0.5, description: "the t_g grid"}
      thetas:
        description: "rotation angles"
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/theta"}
        default: [pi, pi/2]
      max_P2b: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-3, description: "the thresholds"}
      max_gate_error: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-3, description: "the thresholds"}
      search: {type: string, enum: [bisect, scan, full], default: bisect, description: "Wah-Wah along t_g: `bisect`, `scan` (upward, stop at the first that meets), `full` (every t_g)"}
      chunks: {type: integer, minimum: 1, default: 2, description: "jobs over delta (chunk k takes every chunks-th delta: cheap and dear ones mixed)"}
      operating_tg_ns: {$ref: "#/$defs/positive", default: 16.0, description: "the paper's operating point, marked on the figure"}
      landscape:
        type: object
        additionalProperties: false
        default: {}
        description: coarse (A_m, f_m) grid and optimiser budget of the Wah-Wah search
        properties:
          Am_min: {type: number, minimum: -1, maximum: 0, default: -1.0, description: "coarse Wah-Wah grid"}
          Am_max: {type: number, minimum: 0, maximum: 1, default: 1.0, description: "coarse Wah-Wah grid"}
          n_Am: {type: integer, minimum: 3, default: 11, description: "coarse Wah-Wah grid"}
          fm_min_MHz: {type: number, minimum: 0, default: 0.0, description: "coarse Wah-Wah grid"}
          fm_max_MHz: {type: number, exclusiveMinimum: 0, default: 150.0, description: "coarse Wah-Wah grid"}
          n_fm: {type: integer, minimum: 2, default: 11, description: "coarse Wah-Wah grid"}
          optimiser_starts: {type: integer, minimum: 1, default: 1, description: "Nelder-Mead from the deepest allowed valleys (the landscape's `optimise`)"}
          optimiser_max_evals: {type: integer, minimum: 10, default: 60, description: "Nelder-Mead from the deepest allowed valleys (the landscape's `optimise`)"}
  beyond:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      beyond the paper: robustness of the pulse families to delta, amplitude and Q_b frequency errors, and the
      cost of an AWG's playback (target beyond; docs/modelling/robustness.md)
    properties:
      enabled: {type: boolean, default: false, description: "true: rule all builds the robustness table and figure"}
      bias_point: {type: integer, default: 1, description: operating points of this bias point (one of bias_points)}
      families:
        description: "pulse families (registry `wahwah.experiments.robustness.FAMILIES`; `optimal`: the exported samples of `results/waveforms/optimal_bias<b>.csv`)"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [drag, wahwah, optimal]}
        default: [drag, wahwah, optimal]
      thetas:
        description: "rotation angles"
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/theta"}
        default: [pi, pi/2]
      delta_error_MHz: {$ref: "#/$defs/positive", default: 5.0, description: Q_b f12 moved by +- this}
      amplitude_error: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.02, description: A_theta scaled by 1 +- this}
      max_P2b: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 1.0e-3, description: threshold of the robustness width}
      width:
        type: object
        additionalProperties: false
        default: {}
        description: delta-error scan of the robustness width, 0, +-step, ... up to +-max_MHz (edges bisected)
        properties:
          max_MHz: {$ref: "#/$defs/positive", default: 20.0, description: "delta-error scan of the width (edges bisected to step / 4096)"}
          step_MHz: {$ref: "#/$defs/positive", default: 0.25, description: "delta-error scan of the width (edges bisected to step / 4096)"}
      awg:
        type: object
        additionalProperties: false
        default: {}
        description: the AWG model (wahwah.physics.awg)
        properties:
          sample_rate_GSps: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: null, description: "null: pulses.sample_rate_GSps"}
          filter: {type: string, enum: [first_order, gaussian], default: first_order, description: "low-pass: `first_order` (RC) or `gaussian`"}
          bandwidth_MHz: {$ref: "#/$defs/positive", default: 100.0, description: 3 dB bandwidth of the low-pass}
          bits:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 2}
            default: [8, 10, 14]
            description: DAC resolutions, each a case (the smallest also in the combined case)
          full_scale_MHz: {oneOf: [{type: "null"}, {$ref: "#/$defs/positive"}], default: null, description: "DAC full scale (Omega / 2pi); null: the largest |I| or |Q| sample of each pulse"}
      bound:
        type: object
        additionalProperties: false
        default: {}
        description: >-
          the quantum speed limit: shortest t_g of DRAG, Wah-Wah and optimal control at each threshold, against
          delta (speed_map's bias point, search and landscape; docs/modelling/speed_limit_map.md, "The bound")
        properties:
          thresholds:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            default: [1.0e-3, 1.0e-4]
            description: each one both max_phi P2b and gate error
          delta_MHz:
            type: object
            additionalProperties: false
            default: {}
            description: delta / 2pi grid (plus every bias point's delta if speed_map.bias_point_deltas)
            properties:
              min: {type: number, default: -150.0, description: "the bound's delta grid (plus the bias points' if `speed_map.bias_point_deltas`)"}
              max: {type: number, default: 150.0, description: "the bound's delta grid (plus the bias points' if `speed_map.bias_point_deltas`)"}
              step: {$ref: "#/$defs/positive", default: 30.0, description: "the bound's delta grid (plus the bias points' if `speed_map.bias_point_deltas`)"}
          tg_ns:
            type: object
            additionalProperties: false
            default: {}
            description: gate times min, min + step, ... <= max; whole samples at pulses.sample_rate_GSps
            properties:
              min: {$ref: "#/$defs/positive", default: 4.0, description: "its t_g grid; whole samples at `pulses.sample_rate_GSps`"}
              max: {$ref: "#/$defs/positive", default: 32.0, description: "its t_g grid; whole samples at `pulses.sample_rate_GSps`"}
              step: {$ref: "#/$defs/positive", default: 1.0, description: "its t_g grid; whole samples at `pulses.sample_rate_GSps`"}
          thetas:
            description: "rotation angles"
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/theta"}
            default: [pi, pi/2]
          chunks: {type: integer, minimum: 1, default: 2, description: jobs over delta}
          max_iterations: {type: integer, minimum: 1, default: 40, description: L-BFGS-B iterations per start of the optimal search (overrides optimal.max_iterations)}
          random_starts: {type: integer, minimum: 0, default: 0, description: random starts of the optimal search (overrides optimal.random_starts)}
  model:
    type: string
    enum: [supplement, calibrated]
    default: supplement
    description: >-
      supplement: the paper's model; calibrated: every stage with the inference stage's posterior-mean device
      (results/inference/calibrated_device.yaml, from an earlier default run)
  inference:
    type: object
    additionalProperties: false
    default: {}
    description: calibration of the uncertain couplings on the training data (docs/modelling/inference.md)
    properties:
      enabled: {type: boolean, default: true, description: "the inference stage (fit, profile, predictive RB/QPT, predictions, sensitivity, the scorecard's `calibrated_value`)"}
      parameters:
        description: "`{name, width}`: fitted parameters (`lambda1_b`, `lambda2_b`, `lambda2_a`, `lambda1_qb_drive_on_qa`, `lambda2_qb_drive_on_qb`, `delta_offset_MHz`); prior centre = the device file's value, `width` = 1 sd (> 0)"
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, width]
          properties:
            name: {type: string, description: "a fitted parameter (lambda1_b, lambda2_b, lambda2_a, lambda1_qb_drive_on_qa, lambda2_qb_drive_on_qb, delta_offset_MHz)"}
            width: {$ref: "#/$defs/positive", description: 1-sd prior width in the parameter's unit}
      observations:
        description: "`{name, value, sigma, source}`: training data (names of `wahwah.experiments.observables.OBSERVABLES`); RB and QPT names are refused (held out)"
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [name, value, sigma, source]
          properties:
            name: {type: string, description: "an observable of wahwah.experiments.observables.OBSERVABLES (RB and QPT names are refused: held out)"}
            value: {type: number, description: "the measured value, in the observable's unit"}
            sigma: {$ref: "#/$defs/positive", description: 1-sd uncertainty in the observable's unit}
            source: {type: string, description: "where the value comes from in the paper"}
      measurements:
        description: "measurement files (CSV + YAML sidecar, docs/modelling/measurements.md) whose fit rows are appended to `observations`, in order; each file's pulses as played must be the run's `pulses.table` rows and its strobe trains the `stroboscopic` settings; held-out rows (RB) never enter the fit"
        type: array
        default: []
        items: {type: string, description: "path of a measurement CSV (relative to the repository root), its sidecar <stem>.yaml beside it"}
      fit:
        description: "global Sobol stage, local least squares, importance check of the Laplace posterior"
        type: object
        additionalProperties: false
        default: {}
        properties:
          sobol_points: {type: integer, minimum: 1, default: 16, description: "global Sobol stage over +-box prior widths, local least squares from the best distinct starts, importance check of the Laplace posterior"}
          box: {$ref: "#/$defs/positive", default: 2.5, description: global stage covers |z| <= box prior widths}
          starts: {type: integer, minimum: 1, default: 2, description: "global Sobol stage over +-box prior widths, local least squares from the best distinct starts, importance check of the Laplace posterior"}
          max_nfev: {type: integer, minimum: 1, default: 30, description: "global Sobol stage over +-box prior widths, local least squares from the best distinct starts, importance check of the Laplace posterior"}
          seed: {type: integer, default: 2013, description: "global Sobol stage over +-box prior widths, local least squares from the best distinct starts, importance check of the Laplace posterior"}
          importance_draws: {type: integer, minimum: 2, default: 32, description: "global Sobol stage over +-box prior widths, local least squares from the best distinct starts, importance check of the Laplace posterior"}
      profile:
        description: "the likelihood profile along one parameter"
        type: object
        additionalProperties: false
        default: {}
        properties:
          parameter: {type: string, default: lambda2_b, description: "likelihood profile (the others re-fitted) over centre +- span widths, plus the posterior mean +- 1, 2 sd"}
          points: {type: integer, minimum: 3, default: 3, description: "likelihood profile (the others re-fitted) over centre +- span widths, plus the posterior mean +- 1, 2 sd"}
          span: {$ref: "#/$defs/positive", default: 2.5, description: profile over centre +- span prior widths}
          max_nfev: {type: integer, minimum: 1, default: 5, description: "likelihood profile (the others re-fitted) over centre +- span widths, plus the posterior mean +- 1, 2 sd"}
      predictive:
        description: "posterior-predictive RB and QPT (the held-out numbers)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          tg_ns: {$ref: "#/$defs/positive", default: 16.0, description: "posterior-predictive RB/QPT: t_g (= `readout.tg_ns`, in `rb`/`qpt` gate times), posterior draws, jobs"}
          draws: {type: integer, minimum: 2, default: 6, description: "posterior-predictive RB/QPT: t_g (= `readout.tg_ns`, in `rb`/`qpt` gate times), posterior draws, jobs"}
          seed: {type: integer, default: 2016, description: "posterior-predictive RB/QPT: t_g (= `readout.tg_ns`, in `rb`/`qpt` gate times), posterior draws, jobs"}
          chunks: {type: integer, minimum: 1, default: 2, description: "posterior-predictive RB/QPT: t_g (= `readout.tg_ns`, in `rb`/`qpt` gate times), posterior draws, jobs"}
          rb_sequences: {type: integer, minimum: 2, default: 8, description: "the reduced members' counts (draws and sensitivity); the posterior mean runs with the stages' own counts"}
          standard_tb_points: {type: integer, minimum: 2, default: 4, description: "the reduced members' counts (draws and sensitivity); the posterior mean runs with the stages' own counts"}
          qpt_sequences: {type: integer, minimum: 1, default: 4, description: "the reduced members' counts (draws and sensitivity); the posterior mean runs with the stages' own counts"}
          qpt_t_idle_us:
            description: "the reduced members' counts (draws and sensitivity); the posterior mean runs with the stages' own counts"
            type: array
            minItems: 2
            items: {type: number, minimum: 0}
            default: [0.1, 0.2, 0.3, 0.5, 1.0]
      loo:
        description: "which training data pin what (issue 20 §1, target `adequacy`, docs/modelling/inference_loo.md): refits with one group of observations left out, a model-discrepancy fit, a finer profile; its fits use `inference.fit`"
        type: object
        additionalProperties: false
        default: {}
        properties:
          enabled: {type: boolean, default: false, description: "also build the `adequacy` outputs in `rule all` (the default run leaves them to the `adequacy` target)"}
          groups:
            description: "groups left out one at a time (wahwah.analysis.inference_loo.GROUPS): fig2 (Fig. 2), figS2 (Fig. S2), figS3 (Fig. S3 and Table S3's notches at bias point 1), bias23 (bias points 2-3), phase_qb (Q_b phases), phase_qa (Q_a phases), beta (Table S3's DRAG beta)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: string, enum: [fig2, figS2, figS3, bias23, phase_qb, phase_qa, beta]}
            default: [fig2, figS2, figS3, bias23, phase_qb, phase_qa, beta]
          discrepancy:
            description: "one variance-inflation factor s_g per group, fitted with the couplings: sigma -> s_g sigma, half-normal prior on log s_g (s_g >= 1)"
            type: object
            additionalProperties: false
            default: {}
            properties:
              enabled: {type: boolean, default: true, description: "fit the discrepancy variant"}
              prior_sd_log: {$ref: "#/$defs/positive", default: 1.0, description: "scale tau of the half-normal prior on log s_g (1: an inflation of e = 2.7 is one prior sd)"}
          predictive:
            description: "held-out RB/QPT of each variant at reduced counts (common sequences): the posterior mean and `draws` Laplace draws (68 % interval of draw - mean); t_g and the rest from `inference.predictive`"
            type: object
            additionalProperties: false
            default: {}
            properties:
              draws: {type: integer, minimum: 2, default: 3, description: "Laplace draws per variant (the interval)"}
              seed: {type: integer, default: 2020, description: "seed of the draws"}
              rb_sequences: {type: integer, minimum: 2, default: 16, description: "RB sequences per member (of the RB stage's, an even spread)"}
              standard_tb_points: {type: integer, minimum: 2, default: 2, description: "first t_b of rb.standard per member (the baselines)"}
              qpt_sequences: {type: integer, minimum: 1, default: 4, description: "tomography's Q_a sequences per member"}
              qpt_t_idle_us:
                description: "tomography's idle times per member (us)"
                type: array
                minItems: 2
                items: {type: number, minimum: 0}
                default: [0.1, 0.3, 1.0]
          profile:
            description: "the posterior's shape: a profile along one parameter over its prior box (the others re-fitted), and a free fit from every other valley it finds"
            type: object
            additionalProperties: false
            default: {}
            properties:
              parameter: {type: string, default: lambda2_b, description: "a fitted parameter (inference.parameters)"}
              points: {type: integer, minimum: 3, default: 9, description: "grid points over centre +- span prior widths (plus the optimum)"}
              span: {$ref: "#/$defs/positive", default: 3.0, description: "profile over centre +- span prior widths"}
              max_nfev: {type: integer, minimum: 1, default: 6, description: "least-squares evaluations per profile point (free fits from a valley: 3x)"}
      model_comparison:
        description: "candidate missing physics (issue 20 §2, target `adequacy`, docs/modelling/model_comparison.md): each variant switches one device extension on, fits its parameter with the couplings on the inference stage's training data (`inference.fit`), and predicts the held-out numbers as `inference.loo.predictive` does (also the supplement's and the calibrated model)"
        type: object
        additionalProperties: false
        default: {}
        properties:
          enabled: {type: boolean, default: false, description: "also build the comparison in `rule all` (the default run leaves it to the `adequacy` target)"}
          line_bandwidths_MHz:
            description: "bandwidths (MHz, first-order line) of `results/tables/line_sensitivity.csv` (target `adequacy`): the training observables and the held-out numbers at the calibrated posterior mean with every pulse re-calibrated through the line (a row without a line is always added); nothing is fitted"
            type: array
            default: [100000.0, 800.0, 400.0, 200.0, 150.0, 100.0, 75.0, 50.0]
            items: {$ref: "#/$defs/positive"}
          variants:
            description: "the extensions compared: a name, the device switch it turns on, its parameter's Gaussian prior (centre, width; the parameter's unit)"
            type: array
            uniqueItems: true
            default: [{name: bus, switch: bus, centre: 0.0, width: 4.0}, {name: line, switch: line, centre: 2.0, width: 0.5}]
            items:
              type: object
              additionalProperties: false
              required: [name, switch, width]
              properties:
                name: {type: string, pattern: "^[a-z][a-z0-9_]*$", description: "the variant's name (not supplement or calibrated)"}
                switch: {type: string, enum: [bus, line], description: "bus: the Q_a-Q_b exchange J through the bus (device extensions.bus_coupling_MHz, parameter bus_coupling_MHz, MHz); line: every pulse through the drive line's AWG model (device extensions.line_bandwidth_MHz, parameter log10_line_bandwidth_MHz, log10 MHz: a log prior; centre 1 to 4); frequency-dependent couplings are a device option, not yet simulated by the training observables"}
                centre: {type: number, default: 0.0, description: "prior centre of the switch's parameter (bus: J/2pi = 0 MHz, the supplement's model; line: log10 of the bandwidth in MHz, 2 = the robustness stage's 100 MHz)"}
                width: {$ref: "#/$defs/positive", description: "prior sd of the switch's parameter (bus: 4 MHz; line: 0.5, a factor 3 in bandwidth; docs/modelling/model_comparison.md)"}
  chip:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      beyond the paper: a chip of N transmons on one feedline (target chip; docs/modelling/chip.md): the
      collision map of every drive and spectator, pulses that protect several spectators at once,
      simultaneous gates and simultaneous RB of a pair
    properties:
      enabled: {type: boolean, default: false, description: "true: rule all builds the chip stage too"}
      device: {type: string, default: config/devices/four_transmon_example.yaml, description: the chip's device file (any number >= 2 of transmons)}
      bias_point: {type: integer, default: 1, description: a bias point of the chip's device file}
      tg_ns: {$ref: "#/$defs/positive", default: 16.0, description: gate time of every pulse of the stage}
      # --- collision map and multi-spectator design (control/chip.py, experiments/chip.py) ---
      collisions:
        type: object
        additionalProperties: false
        default: {}
        description: the collision map of every drive and spectator (results/chip/collisions.csv)
        properties:
          window_MHz: {$ref: "#/$defs/positive", default: 500.0, description: "a spectator's 0-1 or 1-2 transition within this distance |delta| (MHz) of a drive's carrier is a listed neighbour (every spectator is evaluated either way)"}
          endangered_P2: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-4, description: "a spectator is endangered by a drive where DRAG's max over phi of its final P2 (the landscape probe) exceeds this; the designs protect the endangered spectators"}
          thetas:
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/theta"}
            default: [pi, pi/2]
            description: rotation angles of the drives' pulses
      design:
        type: object
        additionalProperties: false
        default: {}
        description: pulses that protect the endangered spectators (control/chip.py)
        properties:
          grid:
            type: object
            additionalProperties: false
            default: {}
            description: coarse (A_m, f_m) grid of each drive's single-modulation Wah-Wah search (calibrated once per drive and theta)
            properties:
              Am_min: {type: number, default: -1.0, description: "lowest A_m of the grid"}
              Am_max: {type: number, default: 1.0, description: "highest A_m of the grid"}
              n_Am: {type: integer, minimum: 3, default: 9, description: "A_m points (the grid must contain A_m = 0)"}
              fm_min_MHz: {type: number, minimum: 0, default: 0.0, description: "lowest omega_m / 2pi of the grid"}
              fm_max_MHz: {type: number, exclusiveMinimum: 0, default: 150.0, description: "highest omega_m / 2pi of the grid"}
              n_fm: {type: integer, minimum: 2, default: 9, description: "omega_m points"}
          optimiser_starts: {type: integer, minimum: 1, default: 1, description: grid valleys refined by Nelder-Mead per single-spectator Wah-Wah}
          optimiser_max_evals: {type: integer, minimum: 1, default: 60, description: objective evaluations per start of the single-spectator search}
          multi_valleys: {type: integer, minimum: 1, default: 2, description: "grid valleys per spectator combined (with its optimum) into the multi-modulation seeds: (multi_valleys + 1)^n"}
          multi_starts: {type: integer, minimum: 1, default: 2, description: best seeds refined by Nelder-Mead in the multi-modulation search}
          multi_max_evals: {type: integer, minimum: 1, default: 120, description: objective evaluations per start of the multi-modulation search}
          optimal_max_iterations: {type: integer, minimum: 1, default: 60, description: L-BFGS-B iterations per start of the multi-spectator optimal pulse (the rest of its settings are `optimal`'s)}
          spectator_error_weight: {type: number, minimum: 0, default: 1.0, description: "weight of every spectator's qubit error after one pulse (up to a virtual Z) in the optimal pulse's objective, beside the trains' leakage; 0: leakage only"}
          optimal_random_starts: {type: integer, minimum: 0, default: 0, description: seeded random starts of the optimal pulse beside the DRAG and Wah-Wah designs}
          max_gate_error: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-3, description: "cap on the drive's own gate error (up to a virtual Z) of every Wah-Wah design; the recommended design is the one of least max over spectators of max_phi P2 among those within it"}
      # --- simultaneous gates and simultaneous RB (experiments/simultaneous.py) ---
      simultaneous:
        description: "simultaneous pi and pi/2 on a pair and simultaneous RB"
        type: object
        additionalProperties: false
        default: {}
        properties:
          pair:
            type: array
            minItems: 2
            maxItems: 2
            uniqueItems: true
            items: {type: string}
            default: [qa, qb]
            description: "the two transmons driven at once (names of the chip's device file); the RB engine runs the pair qa, qb (first: the Wah-Wah transmon)"
          families:
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [drag, wahwah, joint]}
            default: [drag, wahwah, joint]
            description: "pulse families: drag (each transmon's own calibrated DRAG), wahwah (the first transmon's Table S3 Wah-Wah, A calibrated; the second DRAG), joint (both sine series optimised together under simultaneous driving)"
          joint:
            type: object
            additionalProperties: false
            default: {}
            description: jointly optimised pairs (control/joint.py), started from the DRAG pair
            properties:
              basis: {type: integer, minimum: 2, default: 8, description: "sine terms sin(k pi t / t_g), k = 1..K, per quadrature and transmon"}
              phases: {type: integer, minimum: 1, default: 8, description: relative carrier phases (uniform) of the objective's mean of both gate errors}
              max_amplitude_MHz: {$ref: "#/$defs/positive", default: 100.0, description: "bound on every sine coefficient / 2pi (MHz; L-BFGS-B box)"}
              alone_weight: {type: number, minimum: 0, default: 1.0, description: "weight of each pulse's error played alone beside the simultaneous mean (RB plays a pulse alone where the other sequence idles)"}
              max_iterations: {type: integer, minimum: 1, default: 100, description: L-BFGS-B iterations per angle}
          relative_phases: {type: integer, minimum: 1, default: 64, description: "relative carrier phases psi (uniform in [0, 2 pi)) of the gate table's mean and worst case"}
          phase_points: {type: integer, minimum: 1, default: 15, description: "odd number K of relative phases whose trigonometric interpolant gives the RB pair superoperators at any psi (K = 15: 1e-14 at 4 levels)"}
          tb_ns: {type: number, minimum: 0, default: 2.0, description: "buffer t_b of standard and simultaneous RB (t_s = 2 (t_g + t_b))"}
          alternating_tb_ns: {type: [number, "null"], default: null, description: "buffer of alternating RB (the other pulse centred in it); null: t_g + 4 ns, >= t_g + 4"}
  optimal:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      optimal Q_a pulses of `wahwah design --family optimal`: a sine series per quadrature, optimised as played
      (zero-order hold at pulses.sample_rate_GSps) by multi-start L-BFGS-B (docs/modelling/optimal.md)
    properties:
      basis: {type: integer, minimum: 2, default: 12, description: "sine terms sin(k pi t / t_g), k = 1..K, per quadrature; >= 2 (k = 1 the even lobe, k = 2 the odd DRAG-like term), <= t_g * sample rate"}
      max_amplitude_MHz: {$ref: "#/$defs/positive", default: 100.0, description: bound on |Omega| / 2pi of the played samples (soft penalty)}
      leakage_weight: {type: number, minimum: 0, default: 1.0, description: weight of the smooth max over phi of P2b beside the gate error}
      smooth_max_power: {type: number, minimum: 1, default: 16.0, description: "q of the surrogate (mean_phi P2b^q)^(1/q) of max_phi P2b"}
      random_starts: {type: integer, minimum: 0, default: 2, description: seeded random starts beside DRAG and Wah-Wah}
      max_iterations: {type: integer, minimum: 1, default: 300, description: L-BFGS-B iterations per start}
      seed: {type: integer, minimum: 0, default: 1, description: seed of the random starts}
      robust_MHz: {type: number, minimum: 0, default: 0.0, description: "robust design (`wahwah design --robust-MHz`): the Wah-Wah and optimal pulses of least worst case over delta +- this width (MHz; Q_b's f12 moved, f01 kept); 0: nominal only; below |delta| of the bias point"}
      robust_points: {type: integer, minimum: 3, default: 3, description: "delta offsets spanning [-robust_MHz, +robust_MHz] over which a robust design takes its worst case (>= 3; an odd number includes delta itself)"}
  beyond_rwa:
    type: object
    additionalProperties: false
    default: {}
    description: >-
      the RB pulses (Q_a and Q_b DRAG, Q_a Wah-Wah of Table S3, pi and pi/2, at rb.bias_point) without the
      rotating-wave approximation, against their RWA propagators (issue 20 §2, target `adequacy`,
      results/tables/beyond_rwa.csv; docs/modelling/model_comparison.md)
    properties:
      enabled: {type: boolean, default: false, description: "also build the comparison in `rule all` (the default run leaves it to the `adequacy` target)"}
      gate_times_ns:
        description: "gate times compared (each one of rb.gate_times_ns); null: rb.gate_times_ns"
        type: [array, "null"]
        default: null
        minItems: 1
        items: {$ref: "#/$defs/positive"}
      dt_ps: {$ref: "#/$defs/positive", default: 4.0, description: "Magnus step (ps) of both propagators (the counter-rotating term turns at 2 f_c = 13 GHz)"}
      check_dt_ps: {$ref: "#/$defs/positive", default: 2.0, description: "second step (ps, not dt_ps): the table's step_change is the change of each difference at it"}
      carrier_phases: {type: integer, minimum: 1, default: 4, description: "carrier phases chi = w_c t0 at the pulse's start, uniform in [0, pi): the full model's numbers are their mean (and range)"}
      levels: {type: [integer, "null"], minimum: 3, default: null, description: "levels per transmon (>= 3); null: numerics.levels"}
      check_levels: {type: integer, minimum: 3, default: 5, description: "second truncation (not levels): the table's truncation_change is the change of each difference at it"}
