"""Error budget of idling Q_b under Q_a RB (issue 13): the exact process with parts of the model switched off.

Each variant changes one thing in the tomography simulation (``simulate_qpt``, exact process, no
readout) and runs true idling and every Q_a RB scenario in it, so a scenario's shortfall to true
idling is taken under the same variant:

* ``full``: the model of the QPT stage (Q_b noise, the RB stage's calibrated virtual Zs).
* ``no_noise``: no decoherence on either transmon (coherent errors: Q_b leakage and off-resonant 0-1
  driving by the Q_a pulses, residual Stark phases).
* ``exact_virtual_z``: the induced Q_b phase compensated by its exact value (the closed-system phase of
  the Q_a pulse's Q_b coherence) instead of the virtual-Z stage's echo calibration.
* ``no_qb_frequency_noise``: Q_b without its low-frequency frequency noise (sigma = 0), T1 and white
  dephasing kept.
* ``no_qb_white_dephasing``: Q_b without its white (Markovian) dephasing.
* ``no_qb_relaxation``: Q_b without relaxation (T1 and T1_21 infinite).
* ``qb_level2_flux_dispersion``: |2b>'s own flux dispersion. The full model shifts level l by
  l * dw under a Q_b frequency excursion dw (f12 moves with f01); here by l + kappa l (l - 1) / 2,
  kappa = d(anharmonicity)/d(f01) (the device's bias points: Table S1), for the slow and the white
  part alike, so the Q_a drive's detuning delta from |1b> <-> |2b> fluctuates by (1 + kappa) dw.
* ``one_over_f_amplitude_low`` / ``_high``: Q_b's low-frequency (1/f) amplitude sigma at the two ends of
  what Table S2 allows. Both keep T1, T2Ramsey and T2echo exactly; sigma can move only with its
  correlation time: low is the quasi-static limit (tau_c -> infinity, the supplement's Gaussian
  F_2; white dephasing from the echo), high the shortest tau_c with non-negative white dephasing
  (gamma_phi = 0: all dephasing from the 1/f part).

Q_a's own state never enters: the transmons share no coupling and Q_b sees only the drive, so a
"no Q_a internal leakage" variant is the full model by construction.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row
from wahwah.experiments.qpt import QaTrain, qa_train, simulate_qpt
from wahwah.experiments.rb_sequences import PULSE
from wahwah.physics.decoherence import NS_PER_US, Noise, collapse_matrices, noise_from_table, ou_exponents
from wahwah.physics.device import Transmon
from wahwah.physics.engine import OpenSystem, gate_superops, noiseless, open_system
from wahwah.physics.model import driven_transmon
from wahwah.physics.superop import OpenTransmon, liouvillian

VARIANTS = ("full", "no_noise", "exact_virtual_z", "no_qb_frequency_noise", "no_qb_white_dephasing",
            "no_qb_relaxation", "qb_level2_flux_dispersion", "one_over_f_amplitude_low", "one_over_f_amplitude_high")
QB_NOISE_OFF = {"no_qb_frequency_noise": {"sigma": 0.0, "tau_c_ns": None}, "no_qb_white_dephasing": {"gamma_phi": 0.0},
                "no_qb_relaxation": {"T1_ns": np.inf, "T1_21_ns": np.inf}}


def level2_dispersion_of(raw_device: dict, transmon: str = "qb") -> float:
    """kappa = d(anharmonicity)/d(f01) of ``transmon`` from its bias points (least-squares slope, MHz per MHz).

    The device file's bias points move the transmon's f01 by flux and list its anharmonicity at each (Table S1:
    Q_b -346, -349, -350 MHz at 6.750, 6.636, 6.616 GHz: kappa = +0.030); 0 with fewer than two bias points.
    """
    pts = []
    for b in raw_device["bias_points"].values():
        merged = {**raw_device["transmons"].get(transmon, {}), **b.get(transmon, {})}
        if "f01_GHz" in merged and "anharmonicity_MHz" in merged:
            pts.append((1e3 * float(merged["f01_GHz"]), float(merged["anharmonicity_MHz"])))
    f, a = np.array(pts, float).T if len(pts) else (np.zeros(0), np.zeros(0))
    if len(f) < 2 or np.ptp(f) == 0:
        return 0.0
    return float(np.polyfit(f, a, 1)[0])


def flux_levels(levels: int, kappa: float) -> np.ndarray:
    """How much each level moves per unit f01 excursion (levels,): l + kappa l (l - 1) / 2 (kappa = 0: l)."""
    n = np.arange(levels, dtype=float)
    return n + kappa * n * (n - 1) / 2


@dataclass
class DispersedSystem(OpenSystem):
    """An open system whose frequency noise moves level l of transmon k by ``flux_levels(d, level2[k])``, not l.

    The slow members' detunings and the white dephasing operator both use it; the cache key of every
    pulse superoperator carries kappa (``inputs``), so these never mix with the full model's.
    """

    level2: dict = field(default_factory=dict)

    def open_transmon(self, transmon: str, carrier: str) -> OpenTransmon:
        kappa = float(self.level2.get(transmon, 0.0))
        if kappa == 0.0:
            return super().open_transmon(transmon, carrier)
        key = ("open", transmon, carrier)
        if key not in self._idle_l0:
            op, noise, d = driven_transmon(self.device, transmon, carrier, self.levels), self.noise[transmon], self.levels
            shift = np.diag(flux_levels(d, kappa)).astype(complex)
            c_ops = collapse_matrices(replace(noise, gamma_phi=0.0), d)
            if noise.gamma_phi > 0:
                c_ops.append(np.sqrt(2.0 * noise.gamma_phi) * shift)
            l0 = np.array([liouvillian(op.h0 + float(dw) * shift, c_ops) for dw in self.detunings[transmon]])
            self._idle_l0[key] = OpenTransmon(l0, liouvillian(op.hx), liouvillian(op.hy))
        return self._idle_l0[key]

    def inputs(self, transmon: str, carrier: str) -> dict:
        out = super().inputs(transmon, carrier)
        kappa = float(self.level2.get(transmon, 0.0))
        return out if kappa == 0.0 else {**out, "level2_flux_dispersion": kappa}


def with_level2_dispersion(system: OpenSystem, transmon: str, kappa: float) -> DispersedSystem:
    """``system`` with |2>'s own flux dispersion kappa on ``transmon`` (fresh derived generators)."""
    kept = {f.name: getattr(system, f.name) for f in fields(OpenSystem) if f.name != "_idle_l0"}
    return DispersedSystem(**kept, level2={**getattr(system, "level2", {}), transmon: float(kappa)})


def one_over_f_bounds(t: Transmon) -> tuple[Noise, Noise]:
    """(low, high): the smallest and largest low-frequency amplitude sigma that reproduce Table S2's T1, T2Ramsey
    and T2echo of ``t`` exactly. Low: quasi-static (``noise_from_table``); high: the Ornstein-Uhlenbeck correlation
    time at which the white dephasing vanishes (coherence exp(-t/(2 T1) - sigma^2 chi(t)) 1/e at both times)."""
    from scipy.optimize import brentq  # imported where used (0.3 s per process)

    t1, t2r, t2e = (NS_PER_US * x for x in (t.T1_us, t.T2_ramsey_us, t.T2_echo_us))
    need_r, need_e = 1 - t2r / (2 * t1), 1 - t2e / (2 * t1)

    def mismatch(log_tau):
        chi_r, _ = ou_exponents(t2r, np.exp(log_tau))
        _, chi_e = ou_exponents(t2e, np.exp(log_tau))
        return chi_e / chi_r - need_e / need_r

    tau = float(np.exp(brentq(mismatch, np.log(1e-3 * t2r), np.log(1e4 * t2e), xtol=1e-12)))
    sigma = float(np.sqrt(need_r / ou_exponents(t2r, tau)[0]))
    return noise_from_table(t), Noise(t1, NS_PER_US * t.T1_21_us, 0.0, sigma, tau)


def variant_system(system: OpenSystem, variant: str, t_max_us: float, quadrature_tol: float,
                   level2_dispersion: float = 0.0) -> OpenSystem:
    """The open system of a variant (its Q_b noise changed, or none at all); ``t_max_us`` and
    ``quadrature_tol`` set the quasi-static nodes where the low-frequency noise becomes quasi-static;
    ``level2_dispersion``: kappa of ``qb_level2_flux_dispersion``."""
    if variant == "no_noise":
        return noiseless(system)
    if variant == "qb_level2_flux_dispersion":
        return with_level2_dispersion(system, "qb", level2_dispersion)
    if variant.startswith("one_over_f_amplitude_"):
        low, high = one_over_f_bounds(system.device.transmons["qb"])
        noise_qb = low if variant.endswith("_low") else high
    elif variant in QB_NOISE_OFF:
        noise_qb = replace(system.noise["qb"], **QB_NOISE_OFF[variant])
    else:
        return system
    states = [len(system.weights[k]) for k, j in system.jumps.items() if j is not None]
    return open_system(system.device, system.levels, system.dt_ns, t_max_us, quadrature_tol,
                       noise={**system.noise, "qb": noise_qb}, telegraph_states=states[0] if states else 25)


def exact_spectator_phase(system: OpenSystem, row, cache_dir=None) -> float:
    """The phase (rad) a Q_a pulse (gates-table row) induces on Q_b, from its closed-system superoperator.

    The Q_b coherence |0><1| picks up c (phase 0, start 0: a pulse phase or start time does not change
    it); a frame f (later pulses get phase + f) multiplies it by e^{i f}, so f = -arg(c) compensates it.
    """
    clean = noiseless(system)
    sop = gate_superops(clean, *gate_from_row(row), "qa", cache_dir).superops["qb"][0]
    d = clean.levels
    return float(-np.angle(sop[d, d]))  # column stacking: |0><1| sits at index 0 + d * 1


def qa_pulses_before(train: QaTrain, t_idle_ns: float) -> float:
    """Mean number of driven Q_a pulses (Paulis X, Y and the pi/2 pulses) that fit into an idle of t_i."""
    slot = train.pi.tg_ns + train.tb_ns
    n_fit = min(int(np.floor(t_idle_ns / slot + 1e-9)), 2 * train.sequences.n_max + 1)
    s, count = train.sequences, np.zeros(train.sequences.n_sequences)
    for j in range(n_fit):
        code = (s.half_code if j % 2 else s.pauli_code)[:, (j + 1) // 2]
        count += code == PULSE
    return float(count.mean())


def budget_channels(system: OpenSystem, scenarios: dict, sequences, t_idle_ns: np.ndarray, tg_ns: float,
                    tb_ns: float, variants=VARIANTS, t_max_us: float = 4.0, quadrature_tol: float = 1e-4,
                    cache_dir=None, log=None, level2_dispersion: float = 0.0) -> list[dict]:
    """The exact Q_b process of every (variant, scenario): dicts with variant, scenario, parameters,
    ``channel_out`` (n_seq, n_t, 4, d, d) as ``simulate_qpt`` returns it and ``qa_pulses`` (per t_i).

    ``scenarios``: (scenario, parameters) -> Q_a gates-table rows (pi and pi/2) of the RB stage
    (``rb/gates``), or None for true idling; ``level2_dispersion``: kappa of ``qb_level2_flux_dispersion``.
    """
    out = []
    for variant in variants:
        sys_v = variant_system(system, variant, t_max_us, quadrature_tol, level2_dispersion)
        for (scenario, params), rows in scenarios.items():
            train, pulses = None, np.zeros(len(t_idle_ns))
            if rows is not None:
                train = qa_train(sys_v, rows, sequences, tb_ns, cache_dir=cache_dir)
                if variant == "exact_virtual_z":
                    train = replace(train, on_qb={r.theta: exact_spectator_phase(system, r, cache_dir)
                                                  for _, r in rows.iterrows()})
                pulses = np.array([qa_pulses_before(train, t) for t in np.sort(t_idle_ns)])
            sim = simulate_qpt(sys_v, None, t_idle_ns, train, prep_ns=tg_ns)
            out.append({"variant": variant, "scenario": scenario, "parameters": params, "t_idle_ns": sim["t_idle_ns"],
                        "channel_out": sim["channel_out"], "qa_pulses": pulses})
            if log is not None:
                log(f"{variant} {scenario} ({params}): {sim['channel_out'].shape[0]} sequences")
    return out


def phase_sensitivity_ns(system: OpenSystem, row, cache_dir=None, step_MHz: float = 0.1) -> float:
    """How much longer than t_g a Q_a pulse (gates-table row) dephases Q_b under a slow frequency shift (ns).

    A Q_b detuning dw (every level l by l dw, so delta moves with it) changes the pulse's Q_b phase by
    -(t_g + s) dw: t_g of free evolution and s from the induced (Stark) phase's dependence on delta. A
    fixed virtual Z compensates the mean phase only; s is the extra phase noise per pulse.
    """
    clean = noiseless(system)
    h = 2 * np.pi * step_MHz * 1e-3
    shifted = replace(clean, detunings={**clean.detunings, "qb": np.array([-h, h])},
                      weights={**clean.weights, "qb": np.array([0.5, 0.5])}, _idle_l0={})
    shape, amplitude = gate_from_row(row)
    sop = gate_superops(shifted, shape, amplitude, "qa", cache_dir).superops["qb"]
    d = clean.levels
    alpha = -np.angle(sop[:, d, d])
    return float(-(alpha[1] - alpha[0]) / (2 * h) - shape.tg_ns)


def spectator_phases(system: OpenSystem, rows: pd.DataFrame, cache_dir=None) -> pd.DataFrame:
    """Calibrated (RB stage) and exact induced Q_b phases of Q_a gates-table rows (rad per pulse), and the
    extra dephasing time per pulse from the phase's frequency dependence (``phase_sensitivity_ns``)."""
    return pd.DataFrame([{"envelope": r.envelope, "parameters": r.parameters, "theta": r.theta,
                          "calibrated_rad": float(r.spectator_phase_rad),
                          "exact_rad": exact_spectator_phase(system, r, cache_dir),
                          "extra_dephasing_ns": phase_sensitivity_ns(system, r, cache_dir)} for _, r in rows.iterrows()])
