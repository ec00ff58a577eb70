# A hypothetical two-transmon chip, more frequency-crowded than the paper's sample.
# PLAUSIBLE, NOT MEASURED: every number below is a design value chosen to be typical of
# fixed-frequency + flux-tunable transmon pairs on one drive line (cf. Vesterinen et al.
# 2014, main text and Tables S1, S2, S-couplings, whose layout this file copies), not a
# measurement of any device. Same schema as vesterinen2014.yaml
# (src/wahwah/config/schemas/device.schema.yaml); keys and units in config/README.md.
#
# The point of the chip: at bias point 1 the 1-2 transition of the spectator Q_b sits
# delta/2pi = f12_b - f01_a = +30 MHz above the Q_a carrier (the paper: +57 MHz), so the
# "speed limit" 2pi/|delta| is 33 ns (paper: 17.5 ns) and 16-24 ns DRAG pulses on Q_a
# leak strongly into |2_b>. Bias point 2 puts f12_b the same 30 MHz *below* the carrier
# (delta = -30 MHz), as the paper's bias points 2 and 3 do with -60 and -81 MHz.
# Check with: wahwah device config/devices/crowded30.yaml
name: crowded30
description: >-
  Hypothetical crowded pair (plausible, not measured): Q_b's 1-2 transition 30 MHz from
  the Q_a carrier at bias point 1 (+30 MHz) and bias point 2 (-30 MHz)

transmons:
  qa:
    # Fixed-frequency transmon, E_C/h ~ 290 MHz: anharmonicity ~ -E_C - (small correction),
    # typical -300 ... -350 MHz. f12_a = 5.530 GHz.
    f01_GHz: 5.850
    anharmonicity_MHz: -320.0
    coherence:          # taken over from the paper's Table S2 (Q_a) as typical 2014-era values
      T1_us: 7.65
      T1_21_us: 4.18
      T2_ramsey_us: 2.13
      T2_echo_us: 2.33
    rabi_ratio:         # Rabi frequencies of equal-amplitude resonant drives, / Q_a 0-1;
      "01": 1.0         # 12/01 ~ sqrt(2) (harmonic-oscillator matrix element), as the
      "12": 1.42        # paper's Q_a (1.42)
    readout:            # dispersive readout, plausible values (kappa, chi as kappa/2pi, chi/2pi)
      f_resonator_GHz: 7.100
      kappa_MHz: 1.5
      chi_MHz: -0.60
      single_shot_fidelity: 0.63
  qb:
    # Flux-tunable (asymmetric SQUID) transmon above Q_a; f01 and the anharmonicity are
    # set per bias point below (the anharmonicity drifts by a few MHz with flux, as in
    # the paper's Table S1: -346, -349, -350 MHz).
    coherence:          # the paper's Table S2 (Q_b), used at both bias points: a tunable
      T1_us: 5.65       # transmon away from its sweet spot, limited by flux noise
      T1_21_us: 3.66
      T2_ramsey_us: 0.64
      T2_echo_us: 1.40
    rabi_ratio:         # weaker coupling of Q_b to the line (~0.9 of Q_a), 12/01 ~ 1.4
      "01": 0.90
      "12": 1.25
    readout:
      single_shot_fidelity: 0.65

# Per bias point, values deep-merged onto `transmons` (the analogue of Table S1).
bias_points:
  1:
    # f12_b = 6.198 - 0.318 = 5.880 GHz: delta = +30 MHz. Q_b's 0-1 is 348 MHz above the
    # Q_a carrier and its 2-3 (f01 + 2 anharmonicity = 5.562 GHz) 288 MHz below it, close
    # to the paper's 403 and 289 MHz, so the far-off couplings below stay comparable.
    qb:
      f01_GHz: 6.198
      anharmonicity_MHz: -318.0
      readout: {f_resonator_GHz: 7.250, kappa_MHz: 1.8, chi_MHz: -0.80}
  2:
    # f12_b = 6.140 - 0.320 = 5.820 GHz: delta = -30 MHz (mirror image of bias point 1).
    qb:
      f01_GHz: 6.140
      anharmonicity_MHz: -320.0
      readout: {f_resonator_GHz: 7.249}

# Drives: one per carrier, named after the transmon whose f01 is the carrier.
# couplings[k] = [lambda_1^k, lambda_2^k, ...] of that drive to the 0-1, 1-2 transitions of k.
drives:
  qa:
    # Assumed: the same feedline filter response as the paper's sample (its Table
    # S-couplings: qa [1.0, 2.4], qb [0.5, 1.2]), since the relevant transitions sit on the
    # same sides of the carrier at similar detunings (Q_a 1-2: 320 MHz below, paper 367;
    # Q_b 0-1: 348 MHz above, paper 403; Q_b 1-2: 30 MHz above, paper 57, where the
    # response is nearly flat: lambda_2^b ~ its resonant Rabi ratio 1.25).
    couplings:
      qa: [1.0, 2.4]
      qb: [0.5, 1.2]
  qb: {}                # from the Rabi-ratio table (config/README.md, "Couplings of the omega_01^b drive")
