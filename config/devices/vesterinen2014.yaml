# Two transmons Q_a and Q_b of Vesterinen, Saira, Bruno and DiCarlo (2014).
# Sources: main text (frequencies), Table S1 (Q_b bias points), Table S2 (coherence),
# Table S-couplings (Rabi ratios and the couplings of the omega_01^a drive).
# Every modelling decision is explained in config/README.md.
name: vesterinen2014
description: Q_a and Q_b sharing one feedline; Q_b at three flux bias points

transmons:
  qa:
    f01_GHz: 6.347
    # Main text: f12 = 5.980 GHz, so f12 - f01 = -367 MHz. The supplement text says
    # -357 MHz; select it with device_overrides (config/README.md, "Q_a anharmonicity").
    anharmonicity_MHz: -367.0
    coherence:          # Table S2, bias point 1
      T1_us: 7.65       # T1(1->0)
      T1_21_us: 4.18    # T1(2->1)
      T2_ramsey_us: 2.13
      T2_echo_us: 2.33
    rabi_ratio:         # Rabi frequency of equal-amplitude resonant drives, / that of Q_a 0-1
      "01": 1.0
      "12": 1.42
    readout:
      f_resonator_GHz: 7.7042
      kappa_MHz: 1.5    # kappa / 2pi
      chi_MHz: -0.65    # chi / 2pi  (the paper quotes chi/pi = -1.3 MHz)
      single_shot_fidelity: 0.63
  qb:
    coherence:          # Table S2, measured at bias point 1, used at every bias point
      T1_us: 5.65
      T1_21_us: 3.66
      T2_ramsey_us: 0.64
      T2_echo_us: 1.40
    rabi_ratio:
      "01": 0.90
      "12": 1.25
    readout:
      single_shot_fidelity: 0.65

# Per bias point, values deep-merged onto `transmons` (Table S1).
bias_points:
  1:
    qb:
      f01_GHz: 6.750
      anharmonicity_MHz: -346.0
      readout: {f_resonator_GHz: 7.8181, kappa_MHz: 1.8, chi_MHz: -0.85}
  2:
    qb:
      f01_GHz: 6.636
      anharmonicity_MHz: -349.0
      readout: {f_resonator_GHz: 7.8178}
  3:
    qb:
      f01_GHz: 6.616
      anharmonicity_MHz: -350.0
      readout: {f_resonator_GHz: 7.8177}

# Drives: one per carrier, named after the transmon whose f01 is the carrier.
# couplings[k] = [lambda_1^k, lambda_2^k, ...]: relative coupling of that drive to the
# 0-1, 1-2, ... transitions of transmon k. A drive without `couplings` takes them from
# the Rabi-ratio table (config/README.md, "Couplings of the omega_01^b drive").
drives:
  qa:
    couplings:          # Table of couplings, omega_01^a drive (filter-function estimate)
      qa: [1.0, 2.4]
      qb: [0.5, 1.2]
  qb: {}
