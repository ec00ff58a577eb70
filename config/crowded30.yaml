# The hypothetical crowded chip config/devices/crowded30.yaml (|delta|/2pi = 30 MHz,
# 2pi/|delta| = 33 ns; plausible, not measured), on top of the paper's run:
#
#   wahwah check config/config.yaml config/crowded30.yaml
#   snakemake --cores 2 --configfile config/crowded30.yaml
#
# Deep-merged onto config/config.yaml: mappings merge, lists (bias_points, gate_times_ns,
# pulses.table, rb.*) are replaced. Only what the paper's run cannot keep is set here.
device: config/devices/crowded30.yaml

bias_points: [1]              # delta = +30 MHz (bias point 2 is the mirror, -30 MHz)
# 16 ns as in the paper (stroboscopic, decoherence and RB stages), and 24 ns: at 16 ns this
# chip is at half its speed limit and the optimised Wah-Wah pi pulse only halves DRAG's
# leakage (`wahwah design ... --tg 16`: max P2b 0.20 vs 0.35); at 24 ns it removes it
# (2e-6 vs 0.33). The landscape stage and RB see both gate times.
gate_times_ns: [16, 24]

pulses:
  # Table S3-like rows, required by the stroboscopic and decoherence stages at their bias
  # point 1 and tg_ns 16 (config/README.md; the virtual-Z stage also uses the Q_b DRAG
  # rows). NOT FROM ANY MEASUREMENT OR PAPER: simulated with this repository, rounded as
  # Table S3 is:
  #   DRAG beta: gates.calibrate (A_theta and beta free, 4 levels): Q_a 0.834 / 0.827 ns,
  #     Q_b 0.286 / 0.290 ns (pi / pi/2).
  #   Wah-Wah (A_m, f_m, beta): the optimum of
  #     wahwah design config/devices/crowded30.yaml --bias-point 1 --tg 16 --theta pi[/2]
  #     (21 x 21 grid; pi: A_m on the grid's edge 1.0, the same at 41 x 41).
  # All other gates (24 ns) are calibrated as DRAG; RB takes its 24 ns Wah-Wah pulses
  # from the landscape stage's optima table (rb.wahwah_parameters below).
  table:
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: wahwah, theta: pi,   Am: 1.0,  fm_MHz: 77.5, beta_ns: 1.06}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: wahwah, theta: pi/2, Am: 0.63, fm_MHz: 63.4, beta_ns: 0.74}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: drag,   theta: pi,   beta_ns: 0.83}
    - {bias_point: 1, tg_ns: 16, target: qa, envelope: drag,   theta: pi/2, beta_ns: 0.83}
    - {bias_point: 1, tg_ns: 16, target: qb, envelope: drag,   theta: pi,   beta_ns: 0.29}
    - {bias_point: 1, tg_ns: 16, target: qb, envelope: drag,   theta: pi/2, beta_ns: 0.29}

rb:
  gate_times_ns: [16, 24]     # must be among gate_times_ns
  # `paper` would need Table S3 Wah-Wah rows at every RB gate time; there is no paper for
  # this chip, so RB uses the optimised pulses of the landscape stage only.
  wahwah_parameters: [optimised]

qpt:
  gate_times_ns: [16, 24]     # must be among rb.gate_times_ns
  wahwah_parameters: [optimised]

inference:
  enabled: false              # no measurements of this chip to calibrate the couplings on (config/README.md, "Inference")

protocol:                     # the repeated RB protocol: this chip's Wah-Wah pulses are the optimised ones
  cases: [qb_alternating_drag, qb_alternating_wahwah_optimised, qb_standard, qa_standard]
  full: {models: [supplement]}  # no inference stage here, so no posterior mean to repeat it under
