# A HYPOTHETICAL chip of four transmons on one feedline (config/README.md, "Chips of N transmons").
# Q_a and Q_b are the paper's (main text, Tables S1, S2 and the supplement's couplings, bias
# point 1). Q_c and Q_d, and every coupling to or from them, are invented for the example:
# frequencies chosen so that the chip has four leakage collisions of different delta
# (delta = f12 of the spectator - the carrier), one drive endangering two spectators at once,
#   drive qa -> f12 of qb: delta = +57 MHz (the paper's),
#   drive qc -> f12 of qa: delta = -100 MHz, and f12 of qd: delta = +70 MHz,
#   drive qd -> f12 of qb: delta = -86 MHz,
# and couplings that fall off along the feedline in the order qa, qb, qc, qd (an assumption
# of the example, not a measurement).
name: four_transmon_example
description: hypothetical four-transmon feedline; qa and qb as in Vesterinen et al. (2014), bias point 1

transmons:
  qa:
    f01_GHz: 6.347
    anharmonicity_MHz: -367.0
    coherence: {T1_us: 7.65, T1_21_us: 4.18, T2_ramsey_us: 2.13, T2_echo_us: 2.33}
    rabi_ratio: {"01": 1.0, "12": 1.42}
  qb:
    f01_GHz: 6.750
    anharmonicity_MHz: -346.0
    coherence: {T1_us: 5.65, T1_21_us: 3.66, T2_ramsey_us: 0.64, T2_echo_us: 1.40}
    rabi_ratio: {"01": 0.90, "12": 1.25}
  qc:                   # hypothetical
    f01_GHz: 6.080
    anharmonicity_MHz: -330.0
    coherence: {T1_us: 10.0, T1_21_us: 6.0, T2_ramsey_us: 4.0, T2_echo_us: 8.0}
    rabi_ratio: {"01": 1.0, "12": 1.40}
  qd:                   # hypothetical
    f01_GHz: 6.490
    anharmonicity_MHz: -340.0
    coherence: {T1_us: 12.0, T1_21_us: 7.0, T2_ramsey_us: 5.0, T2_echo_us: 9.0}
    rabi_ratio: {"01": 1.0, "12": 1.40}

bias_points:
  1: {}

# couplings[k] = [lambda_1, lambda_2] of the drive to transmon k (a table lists every transmon).
drives:
  qa:
    couplings:
      qa: [1.0, 2.4]    # the supplement's filter-function estimate
      qb: [0.5, 1.2]
      qc: [0.4, 0.6]
      qd: [0.2, 0.3]
  qb:
    couplings:          # the paper's Rabi ratios (its omega_01^b drive), then hypothetical
      qa: [1.0, 1.42]
      qb: [0.90, 1.25]
      qc: [0.3, 0.45]
      qd: [0.15, 0.2]
  qc:
    couplings:
      qa: [0.4, 0.6]
      qb: [0.3, 0.45]
      qc: [1.0, 1.40]
      qd: [0.5, 0.7]
  qd:
    couplings:
      qa: [0.2, 0.3]
      qb: [0.15, 0.2]
      qc: [0.6, 0.85]
      qd: [1.0, 1.40]
