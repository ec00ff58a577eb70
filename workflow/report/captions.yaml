# Captions of the HTML report (`snakemake --report results/report.html`), read by
# workflow/rules/report.smk. reStructuredText; {name} fields are filled from the run's
# config (wahwah.report.contents.caption_values), so the numbers follow the config that built the run.
# Keep the texts plain (no markup; write \| for a "|"): the report also lists them as job parameters.
#
# figures: name -> label (paper figures: the paper's numbering; others are listed by name),
# shows (a few words for the result list) and caption (2-4 sentences: what is shown, what was simulated, key numbers).
# A figure of the workflow without an entry here still appears, with a generic caption;
# tests/test_report.py asks for an entry for every figure the workflow declares.
# figS3_panel: the extra Fig. S3 panels (figS3_bias<b>_tg<t>), with {bias} and {tg}.

figures:
  fig1:
    label: Fig. 1
    shows: levels; DRAG and Wah-Wah envelopes
    caption: >-
      Panel (a): the level diagram of both transmons at bias point {strobe_bias}, from the resolved device
      model (results/device/bias{strobe_bias}.json): Q_b's 1-2 transition sits
      δ = ω12(b) − ω01(a) from the Q_a drive (δ/2π in the title; below, every transition
      frequency, solid Q_a, dashed Q_b). (b) DRAG and (c) Wah-Wah
      π/2 envelopes, in-phase Ω_I and quadrature Ω_Q in MHz, of the calibrated t_g = {strobe_tg} ns
      Q_a gates ({strobe_parameters} parameters: Table S3's A_m, f_m and β, A_θ calibrated). Nothing is
      fitted here; δ and the speed limit 2π/δ are the scorecard's first rows.

  fig2:
    label: Fig. 2
    shows: populations during four Q_a π pulses
    caption: >-
      Populations of every level of Q_a (top; DRAG dashed, Wah-Wah solid) and of Q_b (middle: under Q_a
      DRAG; bottom: under Q_a Wah-Wah) during {strobe_pulses} back-to-back Q_a π pulses with phases
      φ, 2φ, 3φ, 4φ, φ = {phase_pi}°, t_g = {strobe_tg} ns, t_b = {strobe_tb} ns, bias point {strobe_bias}.
      Closed-system simulation of both transmons ({levels} levels each) sharing the feedline, so the
      Q_a carrier also drives Q_b's 1-2 transition δ away; fourth-order Magnus propagation, step
      {dt} ns. The paper's claims (DRAG leaks about half of Q_b's excited population to its level 2,
      Wah-Wah returns it) are the scorecard rows citing Fig. 2. Panels (b)-(d) as the paper's; its
      pulse-sequence schematic (a) is omitted.

  fig3:
    label: Fig. 3
    shows: RB error per step vs step time, {rb_main_tg} ns
    caption: >-
      Randomized-benchmarking error per step (EPS) against the step time t_s = 2 (t_g + t_b) at
      t_g = {rb_main_tg} ns: (b) Q_b alone and alternating with Q_a DRAG, Table S3 Wah-Wah or
      optimised Wah-Wah pulses; (c) Q_a with DRAG and Wah-Wah pulses, standard and alternating.
      Pulse-level open-system simulation (T1, white and low-frequency noise calibrated to Table S2,
      virtual-Z compensation) of {rb_sequences} sequences ({rb_trains} trains × {rb_randomisations}
      Pauli randomisations) spanning {rb_span} µs; EPS from the amplitude-free fits with 95 %
      bootstrap intervals ({rb_bootstrap} resamples); dashed: straight-line extrapolation of standard
      RB to t_s = 0, whose intercept (star, 95 % interval) is quoted top left in the paper's form
      (its own: (−6 ± 9)×10⁻⁴); filled/open markers: the experiment's/the corrected Pauli set; ringed: points of a
      series whose selected fit is the leakage form (the others the paper's form). Linear axes as in the
      paper and Fig. S4; the schematic panel (a) is omitted. Q_b's minimal EPS ({rb_target_eps}) is consumed by the fit of its noise
      correlation time (figure rb_noise) and is no prediction.

  fig4:
    label: Fig. 4
    shows: tomography F_gate of idling Q_b
    caption: >-
      Gate fidelity F_gate of idling Q_b from process tomography against the idle time t_i
      ({qpt_tidle} µs), while Q_a plays nothing (true idling) or back-to-back RB pulses (DRAG, Table S3
      Wah-Wah, optimised Wah-Wah); one column per t_g ({qpt_tg} ns). Filled markers: the paper's
      estimator, unweighted least squares through the simulated dispersive readout with calibrated β
      ({qpt_shots} shots per setting and sequence, {qpt_sequences} Q_a sequences; bars: 95 % bootstrap);
      open markers: the CPTP fit; lines: the engine's exact process; grey: the supplement's
      true-idling model with T1 and the T_φ of the simulated Ramsey fit (figure idle_model uses Table S2's
      T2Ramsey instead, hence its slightly different T_φ: the simulated Ramsey decay of the calibrated
      noise is not exactly Table S2's). Least squares is not constrained to the physical range (dotted
      at 1): at t_i = 0 it exceeds 1 by about 0.5 %, a SPAM bias that the bars exclude (Fig. S5's caption),
      shown unclipped. Panels (b)-(d) as
      the paper's; its pulse-sequence schematic (a) is omitted.

  figS2:
    label: Fig. S2
    shows: populations during four Q_a π/2 pulses
    caption: >-
      As Fig. 2 with {strobe_pulses} Q_a π/2 pulses, phases φ, 2φ, 3φ, 4φ, φ = {phase_pi2}°
      (t_g = {strobe_tg} ns, t_b = {strobe_tb} ns, bias point {strobe_bias}): Q_a's levels (top; DRAG
      dashed, Wah-Wah solid) and Q_b's under Q_a DRAG (middle) and Wah-Wah (bottom). Same closed-system
      simulation as Fig. 2; the final Q_b level-2 populations are the scorecard rows citing Fig. S2.
      Panels (a) and (b) are the paper's; the Q_a panel above them is not in its figure.

  figS3:
    label: Fig. S3
    shows: leakage landscape, bias point 1, 16 ns
    caption: >-
      Leakage landscape max_φ P2b, Q_b's level-2 population after {ls_pulses} Q_a pulses with phases
      φ, 2φ, … maximised over {ls_phases} phases, over the Wah-Wah modulation (A_m, ω_m/2π) for Q_a π
      (left) and π/2 (right) pulses at bias point 1, t_g = 16 ns (the paper's panels b and d). Each of
      the {ls_nAm} × {ls_nfm} grid points (A_m from {ls_Am_min} to {ls_Am_max}, f_m from {ls_fm_min} to
      {ls_fm_max} MHz) is a Q_a pulse with A_θ and β calibrated; grey: invalid points; circles: Table
      S3's manual optima; stars: the simulated optima, the lowest max_φ P2b among the pulses whose gate
      error is below the cap (white dashed contour, hatched beyond; the cap is Table S3's pulse's gate
      error, quoted in each panel) (results/tables/wahwah_optima.csv, scorecard rows citing Table S3;
      Fig. S3). The bias point's δ/2π is in the title.

  figS3_panel:
    label: Fig. S3, bias {bias}, {tg} ns
    shows: leakage landscape, bias point {bias}, {tg} ns
    caption: >-
      The Fig. S3 landscape max_φ P2b over (A_m, ω_m/2π) for Q_a π (left) and π/2 (right) pulses at
      bias point {bias}, t_g = {tg} ns, a panel the paper does not show (its figure has bias point 1 at
      16 ns). Same simulation as figS3: {ls_nAm} × {ls_nfm} calibrated pulses, {ls_pulses} pulses,
      {ls_phases} phases; circles: Table S3's optima where it lists this (bias point, t_g; no entry
      otherwise); stars: the simulated optima below the gate-error cap (white dashed contour, hatched
      beyond; quoted in each panel); δ/2π of the bias point in the title.

  figS3_measured_procedure:
    label: Fig. S3 (a, c) procedure
    shows: the maps by the measured maps' procedure
    caption: >-
      Why the measured maps of Fig. S3 (a, c) differ from the simulated ones (b, d), at bias point 1,
      t_g = 16 ns: the measurement optimised β only at the two ends of the f_m range, interpolated it
      linearly in ω_m at fixed A_m, and used {proc_phases} phases; the simulated maps calibrate β at
      every point and use {ls_phases} phases. Rows: π pulses (a)-(d) and π/2 pulses (e)-(h); columns: the
      simulated map, the same map by the measurement's procedure, log10 of their ratio, and the
      procedure's β minus the calibrated one (the cause). Circles: Table S3's manual optima; grey: no
      valid pulse (no positive in-phase area, θ missed by more than 10 %, or the gate error above the
      landscape's cap).

  figS4:
    label: Fig. S4
    shows: RB error per step vs step time, longer t_g
    caption: >-
      As Fig. 3 at the longer gate times t_g = {rb_s4_tg} ns (one column each): EPS of Q_b (top) and
      Q_a (bottom) against t_s for standard and alternating RB, with 95 % bootstrap intervals and the
      straight-line extrapolation of standard RB to its t_s = 0 intercept (star, quoted top left); linear
      axes as in Fig. 3, the same markers. Same simulation and fits as Fig. 3 ({rb_sequences}
      sequences per case); t_g \|δ\|/2π at these gate times is a scorecard row (Fig. S4 caption).

  figS5:
    label: Fig. S5
    shows: tomography F1, F2 of idling Q_b
    caption: >-
      The tomography of Fig. 4 read as F1 (population preservation, top) and F2 (coherence, bottom) of
      idling Q_b against t_i ({qpt_tidle} µs), one column per t_g ({qpt_tg} ns), for true idling and Q_a
      RB pulses. Markers: least-squares estimate through the simulated readout; open markers: CPTP fit;
      lines: exact process; grey: the supplement's model F1 = (1 + exp(−t/T1))/2,
      F2 = exp(−t/2T1) exp(−t²/T_φ²). Bars: 95 % bootstrap intervals of the least-squares estimate over
      the {qpt_sequences} Q_a sequences and their shot noise (true idling: one sequence, its shot noise
      only); their length under Q_a DRAG is the spread of Q_b leakage between Q_a sequences, as in the
      paper. The least-squares estimate is unconstrained and shown unclipped (dotted: 0 and 1), because
      clipping would hide what the paper's estimator reports: at t_i = 0 F1 and F_gate exceed 1 by about
      1.2 % and 0.5 % with intervals that exclude 1, a bias, not noise (SPAM: the inversion assumes ideal
      preparations and pre-rotations and the calibrated β; the CPTP fit stays below 1); F2 below 0 is no
      artefact where the exact process has it too (under Q_a DRAG at t_g = 16 ns near t_i = 0.5 µs,
      F2 ≈ −0.05: the coherence's mean phase has turned by more than π/2), elsewhere it is noise of a few
      10⁻³ around 0. Panels (a)-(c) F1, (d)-(f) F2, as the paper's.

  coherence:
    shows: simulated T2 against Table S2
    caption: >-
      Simulated Ramsey and echo signals P1(φ) − P1(φ+π) of Q_a (top) and Q_b (bottom),
      {coh_points} free times each, with their fits; the titles give the fitted T2 beside Table S2's.
      The noise model (T1, white dephasing and a low-frequency ensemble; Q_a {tau_qa}, Q_b {tau_qb}) is
      calibrated to Table S2, so agreement here checks the calibration and the fit, not a prediction.

  virtual_z:
    shows: induced spectator phases; coupling scan
    caption: >-
      Phase induced on the spectator by n = 0 … {vz_nmax} driven pulses inside an echo (x-axis pulses
      o, y-axis x), for Q_b under Q_a Wah-Wah and DRAG pulses (left) and Q_a under Q_b DRAG pulses
      (middle); the slopes are the virtual-Z phases per pulse (paper: 8.2°, 38°, 2.5°, 9.3°; scorecard).
      Right: Q_a's phase per Q_b DRAG π against the unmeasured coupling λ1 of the ω01(b) drive to Q_a
      ({vz_scan_points} values), with the derived and the fitted λ1 (the one reproducing 9.3°).

  idle_model:
    shows: simulated F1, F2, F_gate vs the supplement's model
    caption: >-
      True idling of {idle_transmon}: simulated F1, F2 and F_gate (points, {idle_points} idle times up
      to {idle_tmax} µs) against the supplement's analytic model (lines) with T1 and T_φ. It checks the
      open-system engine against the model that Figs. 4 and S5 are compared with. T_φ here follows from
      Table S2's T2Ramsey (the engine's input); Figs. 4 and S5 take it from the simulated Ramsey fit
      (figure coherence), which differs by a few per cent, so their T_φ differs accordingly.

  speed_limit:
    shows: DRAG vs optimised Wah-Wah leakage vs t_g
    caption: >-
      Leakage max_φ P2b after four Q_a pulses against t_g ({gate_times} ns) for DRAG (dashed) and the
      optimised Wah-Wah pulse (solid) at each bias point ({bias_points}), π and π/2 pulses; dotted: the
      speed limit 2π/δ of each bias point. Wah-Wah values below 10⁻⁷ are exact cancellations to the
      optimiser's resolution (they scatter from 10⁻⁸ to 10⁻¹³): open triangles on the shaded floor, no line
      through them. From the optimiser's table results/tables/wahwah_optima.csv:
      where Wah-Wah cancels the leakage that DRAG cannot below the speed limit.

  speed_limit_map:
    shows: shortest t_g meeting the thresholds vs δ
    caption: >-
      The shortest gate time at which DRAG and optimised Wah-Wah Q_a pulses keep max_φ P2b ≤ {sm_max_p2b}
      and the gate error ≤ {sm_max_err}, against δ/2π = f12(b) − f01(a) from {sm_delta_min} to
      {sm_delta_max} MHz (Q_b's f01 swept, everything else as at bias point {sm_bias}), for π and π/2
      pulses ((a), (b)); t_g from {sm_tg_min} to {sm_tg_max} ns, triangles above the grid where none
      meets (DRAG red, Wah-Wah blue). Background: DRAG's
      max_φ P2b; dotted: the speed limit 2π/δ; stars: the paper's bias points at t_g = {sm_operating} ns.
      Optional (speed_map.enabled), since it costs minutes.

  robustness:
    shows: leakage and gate error under device errors and AWG playback
    caption: >-
      Robustness of each family's operating point at bias point {rob_bias} (DRAG red, optimised
      Wah-Wah blue, optimal control green; t_g = {gate_times} ns). (a, b) max_φ P2b after the four-pulse train against an
      error of δ (Q_b's f12 moved), π and π/2 pulses; grey: ±{rob_delta} MHz; dotted: {rob_max_p2b},
      the threshold of the robustness width. (c, d) max_φ P2b and gate error (up to a virtual Z) at
      nominal, δ ± {rob_delta} MHz, A_θ ± {rob_amp_pct} %, averaged over Q_b's quasi-static frequency
      noise, and played by an AWG: zero-order hold at {rob_rate} GS/s, a {rob_bw} MHz {rob_filter}
      low-pass, {rob_bits}-bit DAC and all together; nothing re-calibrated. Line style (a, b) and shade
      (c, d): t_g; circles π, squares π/2. Hatched: below 10⁻⁷, where the optimised families' values
      are set by their optimisers' resolution and scatter between cases and t_g without a trend (as in
      figure speed_limit). Optional (beyond.enabled).

  quantum_speed_limit:
    shows: shortest t_g of DRAG, Wah-Wah and optimal control vs δ, two thresholds
    caption: >-
      The quantum speed limit of the Q_a pulse: the shortest gate time of the grid ({qsl_tg_min} to
      {qsl_tg_max} ns, step {qsl_tg_step} ns) at which max_φ P2b and the gate error are both below each
      threshold ({qsl_thresholds}; line styles), against δ/2π from {qsl_delta_min} to {qsl_delta_max} MHz
      (Q_b's f01 swept from bias point {sm_bias}), for DRAG (red), optimised Wah-Wah (blue) and the
      optimal sine-series pulse played through the AWG's zero-order hold with a peak Ω/2π ≤ {qsl_bound} MHz
      (green); dotted: 2π/δ; triangles above the grid: none meets up to {qsl_tg_max} ns (one row per
      family, each threshold shifted sideways so that no mark hides another). (a) π, (b) π/2 pulses.
      Optional (beyond.enabled).

  chip_map:
    shows: a chip's frequency plan, its collisions, leakage per drive and spectator for each pulse family
    caption: >-
      Beyond the paper: a chip of N transmons on one feedline (chip.device, hypothetical but for Q_a and Q_b),
      every pulse at chip.tg_ns and the first angle of chip.collisions.thetas. Left: each transmon's 0-1 (solid)
      and 1-2 (dashed) transition and each drive's carrier (triangle); red arrows from a carrier to the
      transition nearest it of each endangered spectator (DRAG's max_φ P2 above chip.collisions.endangered_P2),
      labelled δ/2π; dotted: other transitions within chip.collisions.window_MHz. Right: max_φ P2 of each
      spectator (the Fig. S3 probe: four pulses, spectator in (\|0⟩ + i\|1⟩)/√2) under each drive, for DRAG,
      the single-modulation Wah-Wah designed for the drive's worst neighbour alone, the Wah-Wah with one
      modulation per endangered spectator and the optimal sine-series pulse, both designed against every
      spectator's leakage at once; boxed: endangered.

  simultaneous_rb:
    shows: standard, alternating and simultaneous RB of the pair on one chip, DRAG, Wah-Wah and jointly optimised pulses
    caption: >-
      Beyond the paper: randomized benchmarking of the pair chip.simultaneous.pair of chip.device at t_g = chip.tg_ns
      on the open-system engine (the RB stage's noise, sequences and fits). Standard: each transmon alone, t_s =
      2 (t_g + t_b), t_b = chip.simultaneous.tb_ns; alternating: the other transmon's pulse centred in each buffer
      (t_b = t_g + 4 ns), t_s twice as long; simultaneous: both transmons' sequences at once, slot by slot, t_s =
      2 (t_g + t_b). Families: both DRAG; Q_a's Table S3 Wah-Wah with Q_b DRAG; sine-series pulses optimised
      together under simultaneous driving (mean over the carriers' relative phase). Top: EPS with 95 % bootstrap
      intervals; bottom: the mean decays. Where both pulse at once each transmon sees both carriers' fields, the
      relative phase of the two carriers changing from slot to slot (interpolated exactly in it). Optional
      (chip.enabled).

  rb_decays:
    shows: fidelity decays behind Fig. 3 and their fits
    caption: >-
      The fidelity decays behind Fig. 3 (t_g = {rb_main_tg} ns, shortest t_s of each case): Q_b
      standard RB, alternating with Q_a DRAG and alternating with the optimised Wah-Wah. Mean and SEM
      over {rb_sequences} sequences with the paper's standard and leakage fits and their amplitude-free
      (SPAM-corrected) forms (thick: the one used for the EPS); dotted: the leakage asymptote A = 1/3.
      Only converged fits are drawn: a fit with A within 10⁻³ of its model's bound or a decay amplitude
      below 1 % counts as failed, and each panel's title says how many failed.

  rb_budget:
    shows: EPS with decoherence off / ideal gates
    caption: >-
      Error budget of every RB case at its shortest t_s (t_g = {rb_main_tg} ns), log scale, bars with their
      95 % bootstrap intervals: EPS of the
      full model, with decoherence off (coherent errors only: leakage, induced phases, calibration)
      and with ideal gates plus decoherence (the decoherence limit). It shows which RB numbers
      leakage sets and which the Table S2 coherence sets.

  rb_leakage_rates:
    shows: every RB fit's EPS and asymptote against the gate set's exact values
    caption: >-
      Estimator-free ground truth beside every RB fit (t_g = {rb_main_tg} ns, the first Pauli set, every
      t_s): the fitted EPS of the paper's leakage form (filled) and of the stage's selected fit (open),
      95 % bootstrap intervals, against eps_exact = (1 - abs(λ_dep))/2, what (1 - e^-α)/2 returns if the fit
      identifies α exactly; λ_dep is the decay eigenvalue of the step channel averaged over the random
      gates exactly as the sequences draw them (the other transmon's pulses, buffers and virtual Zs
      included). Right: the fitted asymptote A against the one the averaged channel predicts. The leakage
      and seepage rates L1, L2 per step are in rb_leakage_rates.csv.

  estimator_distribution:
    shows: the paper's RB estimator over repeated virtual experiments
    caption: >-
      The paper's RB protocol run again with fresh seeds ({protocol_repeats} repeats per case, t_g =
      {rb_main_tg} ns, shortest t_s): {rb_trains} π/2 trains × {rb_randomisations} Pauli randomisations
      spanning {rb_span} µs, the stage's N grid, {protocol_shots} single shots per sequence and data point
      (readout-corrected), the paper's forms fitted as the stage fits them. Histograms of the fitted EPS (the
      paper's estimator filled: the leakage form for Q_b with Q_a DRAG, the standard form otherwise), the
      paper's value (solid), the gate set's exact eps (dashed, rb_leakage_rates) and the percentile at which
      the paper's value falls. Percentiles, biases, interval coverage and the fractions of fits with A on a
      bound or the two rates exchanged are in estimator_summary.csv; the scorecard's sampling_percentile.

  estimator_distribution_full:
    shows: the full study of the paper's RB estimator (target protocol)
    caption: >-
      As estimator_distribution, for the target protocol: protocol.full repeats per case and Pauli set and
      several shot counts (the figure shows the first Pauli set and shot count; every one is in the table).

  rb_noise:
    shows: Q_b EPS vs τ_c; the fitted τ_c
    caption: >-
      Q_b's standard-RB EPS (DRAG, t_g = {rb_main_tg} ns, shortest t_s) against the correlation time τ_c
      of its low-frequency noise ({rb_noise_taus} µs, and quasi-static), Table S2's T2 kept at every
      τ_c. The fitted τ_c is where the EPS equals the measured {rb_target_eps} (Fig. 3b); that
      measurement is consumed by the fit and marked so in the scorecard.

  tuneup:
    shows: tune-up staircase through the readout
    caption: >-
      The supplement's pulse tune-up staircase read out through the simulated dispersive measurement
      ({ro_shots} shots per pulse pair): ⟨V_I⟩, ⟨V_Q⟩ and the deviation along the staircase axis for the
      Q_a and Q_b 0-1 and 1-2 pulses (t_g = {ro_tg} ns, bias point {ro_bias}), calibrated and with A_θ
      or β mis-set by ±{ro_fraction_pct} %. Grey: the ideal staircase; the β variants move the staircase
      far less than the A_θ variants do.

  qpt_ptm:
    shows: tomography R_pq heat maps
    caption: >-
      Transfer matrices R_pq (9 × 4: qubit inputs to qutrit outputs in the Pauli-like bases) of idling
      Q_b at t_i = {qpt_heatmap} µs and the shortest t_g for every scenario (rows): the paper's
      least-squares estimate (left) beside the engine's exact process (right), colour scale −1 to 1.
      Every t_i and t_g, and the CPTP fits, are in results/qpt/ptm.csv.

  qpt_budget:
    shows: QPT shortfall to true idling per variant
    caption: >-
      Error budget of idling Q_b under Q_a RB (t_g = {qpt_budget_tg} ns, {qpt_sequences} sequences, the exact
      process, no readout): top, the F_gate shortfall to true idling under the same variant (full model; no
      noise; exact instead of calibrated virtual Zs; Q_b frequency noise, white dephasing or relaxation off)
      at each t_i; bottom, the Q_b leakage P_leak per Q_a pulse (log scale). Without noise the optimised
      Wah-Wah leaks about 1e-8 per pulse, as the landscape promises; with noise about 2e-4 (decoherence
      during the transient excursion into the second level), and Q_b frequency noise, which moves delta and so
      the Stark phase, makes most of the Wah-Wah gap. Under DRAG the loss is leakage; exact virtual Zs change
      it little (Fig. S5). The budget is the exact process averaged over the sequences, so it has no
      sampling interval to draw. Panels (a)-(c) the shortfall, (d)-(f) the leakage as dots (a bar on a
      log axis has no meaningful base); leakage below 10⁻¹² (none) would be an open triangle at 10⁻¹².

  inference:
    shows: priors, posteriors and the likelihood profile of the fitted couplings
    caption: >-
      The inference stage: per fitted parameter its prior (grey, centre = the supplement's value), the
      Laplace posterior (red) and the importance-weighted posterior draws (bars); last panel, the profile
      of the negative log posterior along {inf_profile} (the other parameters re-fitted at each value) beside
      the Laplace parabola. Training data: Figs. 2 and S2 final populations through the readout chain, Fig.
      S3 at Table S3's points by the measured procedure, Table S3 at bias points 2 and 3, the four
      virtual-Z phases and Table S3's DRAG β ({inf_observations} observations).

  predictions:
    shows: both models against the paper, train and held out apart
    caption: >-
      Both models against the paper. (a) Every quantity with a paper value as (model − paper) / the paper's uncertainty, for the
      supplement's model (open circles) and the calibrated model (squares, with the 68 % interval from
      {inf_draws} posterior draws); above the line the training data (fitted), below the held-out RB and
      QPT numbers (predicted, never fitted). (b) Held-out RB error per step, model against paper (log
      axes; horizontal bars the paper's 1 sd, vertical lines the calibrated model's 68 % interval). The calibrated values are the posterior mean with the stages' full counts (t_g = {inf_tg} ns).

  sensitivity:
    shows: headline numbers against ±1 prior width of each parameter
    caption: >-
      Tornado chart: change of each headline number (Fig. 2 leakage, RB baselines, alternating EPS, the
      leakage asymptote A, the QPT DRAG shortfall, the phases) when one parameter moves by −1 (blue) or +1
      (red) prior width from the supplement's value (the two bars side by side in each row; units on each
      axis); RB and QPT numbers at reduced counts
      ({inf_rb_sequences} RB sequences, common to every member).

  alt_drag_anatomy:
    shows: the parts of Q_b's error per step in alternating RB with Q_a DRAG pulses
    caption: >-
      Anatomy of Q_b's alternating-RB error with Q_a DRAG pulses (t_g = {rb_main_tg} ns, shortest t_s, the
      first Pauli set), every number from the RB stage's own superoperators. (a) Leaked Q_b population per
      pulse in Fig. 2's train of Q_a pulses with phases φ, 2φ, ... against φ (Q_b's qubit states averaged),
      the paper's phases marked, the averages over φ dashed; (b) one Q_a pulse of each kind: leakage
      averaged over Q_b's states and the return from Q_b's second excited level. (c) The exact EPS under each virtual-Z
      compensation of the Q_a pulses on Q_b (angles for π and π/2), (d) the exact EPS split by removing
      decoherence, then the induced phase, then the coupling to Q_b's leakage transition; (e) the fidelity
      of every RB sequence, their mean and the exact expected decay; (f) each sequence's score against its
      leaked population, and the shares of the score's variance that the Q_a sequence, the Q_b sequence and
      their pairing carry in a crossed design. The numbers are in alt_drag_anatomy.csv.

  qpt_distribution:
    shows: the paper's QPT comparison over repeated virtual experiments
    caption: >-
      The QPT protocol of Fig. 4 run again with fresh seeds (qpt.distribution.repeats repeats at t_g =
      16 ns): in every repeat new Q_a RB sequences ({qpt_sequences} per scenario) and new shot noise
      ({qpt_shots} shots per setting and sequence), the paper's least-squares inversion. (a) F_gate of Q_b
      under Q_a DRAG and Wah-Wah RB minus true idling against t_i: median over repeats (markers), central
      95 % of repeats (band), the exact model (dashed: the exact process over every repeat's sequences), the
      protocol's resolution (grey: two independent true-idling measurements). (b) The difference averaged
      over the idle grid, one histogram per scenario, with the percentile at which the paper's
      "indistinguishable" (zero, black line) falls.

  inference_loo:
    shows: which training group pins which coupling, what each needs, and what the held-out numbers do
    caption: >-
      Leave one group out and model discrepancy (issue 20). Rows: the inference stage's fit to every
      training group (red squares), refits with one group left out (blue circles) and the fit with one
      variance-inflation factor per group (green diamonds). First six panels: each coupling's posterior
      mean and 1 sd (Laplace) against its prior (grey band, centre and 1 sd). Next seven: the held-out RB
      and QPT numbers at each variant's posterior mean with the 68 % range of a few posterior draws, at
      reduced counts (the same sequences for every variant; dashed, the paper). Then the dropped group's
      chi-squared at the variant's posterior mean (a prediction; bars, the number of its observations),
      the inflation each group needs (log axis; 1 = none), and the profile of the negative log posterior
      along the profiled coupling (others re-fitted) with the free fit from a side valley (triangle).
      Nothing held out enters a fit or the choice of the default model.
  model_comparison:
    shows: whether a piece of missing physics, fitted on the training data, brings the held-out numbers to the paper
    caption: >-
      Candidate missing physics (issue 20 §2). Rows: the supplement's model (grey, nothing fitted), the
      calibrated model (red, the inference stage's posterior) and each device extension fitted with the
      couplings on the same training data (blue; bus: the Q_a-Q_b exchange J through the bus resonator).
      First panel: the training chi-squared (dotted, the number of observations); second: the Laplace
      log-evidence relative to the calibrated model (higher is better supported). Then the held-out RB
      and QPT numbers at each model's posterior mean with the 68 % range of a few posterior draws, at the
      leave-one-group-out stage's reduced counts (the same sequences for every model; grey band, the
      paper's value +- 1 sd). The RB and QPT simulations are the product model's at each model's
      parameters: the exchange enters them only through the refitted couplings. Nothing held out enters a fit.
  beyond_rwa:
    shows: how much the counter-rotating terms change each RB pulse's leakage, process and virtual-Z phase
    caption: >-
      The RB pulses (Q_a and Q_b DRAG, Q_a Wah-Wah of Table S3, π and π/2, at the RB bias point) simulated
      with the drive line's real field: the counter-rotating terms of the carrier on every transition of both
      transmons, ps Magnus steps, mean over the carrier phase at the pulse's start (issue 20 §2). Per pulse
      and transmon (circles Q_a, squares Q_b; filled: full model minus RWA, open: the comparison's
      numerical floor, the change at a second step plus that at one more level): (a) the largest change of
      P(2) after the pulse from 0 or 1; (b) the process infidelity between the two propagators on the qubit
      subspace after the best virtual Z; (c) the change of the virtual-Z phase (on the spectator, the
      Bloch-Siegert shift integrated over the pulse).

tables:  # name -> what the table holds (a few words)
  scorecard: "every number the paper quotes beside the simulated one"
  gates: "calibrated A_θ, β, gate error and leakage of every gate"
  wahwah_optima: "optimised Wah-Wah pulses beside Table S3's"
  t2: "simulated Ramsey and echo T2 against Table S2"
  virtual_z: "induced spectator phases per pulse"
  rb_eps: "RB error per step of every case and fit"
  rb_extrapolation: "EPS(t_s) straight-line fits and intercepts"
  rb_gates: "the RB gate set with its virtual-Z phases"
  rb_operating_points: "Wah-Wah RB operating-point candidates"
  rb_budget: "RB error budget (full / coherent / decoherence limit)"
  readout: "dispersive readout and β calibration"
  qpt: "tomography fidelities F_gate, F1, F2, P_leak"
  qpt_budget: "QPT shortfall to true idling per variant (exact process)"
  inference: "fitted couplings: prior and posterior"
  predictions: "train and held-out numbers, both models beside the paper"
  speed_limit_map: "shortest t_g meeting the thresholds per δ, θ and envelope"
  robustness: "max_φ P2b and gate error per family, t_g, θ under δ, amplitude, Q_b-noise and AWG cases; δ widths"
  speed_limits: "shortest t_g per δ, θ, family (DRAG, Wah-Wah, optimal) and threshold"
  optimal_pulses: "optimal Q_a pulses as played: max_φ P2b, gate error, peak from their samples"
  chip_collisions: "chip collision map: per drive, spectator, θ and design, δ of the 0-1 and 1-2 transitions, leakage, qubit error, induced phase"
  chip_designs: "chip designs per drive and θ: parameters, gate error, worst spectator leakage and error, recommended"
  chip_multi_spectator: "multi-spectator pulses against the Wah-Wah designed for the worst neighbour"
  chip_simultaneous_pulses: "the pair's pulses of each family for simultaneous driving"
  chip_simultaneous_gates: "simultaneous π and π/2 gates: errors and leakage alone and at once, over the relative phase"
  chip_simultaneous_rb: "EPS of standard, alternating and simultaneous RB of the pair"
  chip_simultaneous_rb_decays: "mean decays of the chip's RB protocols"
  alt_drag_anatomy: "the alternating-DRAG error of Q_b split into its parts, one row per number"
  qpt_distribution: "QPT repeated with fresh seeds: F_gate and its difference to true idling per repeat, t_i, estimator"
  qpt_distribution_summary: "the difference's distribution per scenario: median, 2.5/97.5 %, percentile of zero, null"
  inference_loo: "per variant (all groups, one left out, discrepancy): posterior, dropped-group chi-squared, inflations, held-out predictions"
  model_comparison: "per model (supplement, calibrated, each extension): parameters, training chi-squared, Laplace evidence, BIC, held-out predictions beside the paper"
  beyond_rwa: "the RB pulses with and without the RWA per pulse, transmon and quantity: leakage, process infidelity, phase, Bloch-Siegert shift, step and truncation checks"
