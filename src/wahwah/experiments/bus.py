"""The training observables with the bus exchange J (device ``extensions.bus_coupling_MHz``, issue 20 §2).

With J = 0 the transmons evolve independently and :func:`simulate` returns exactly
:func:`wahwah.experiments.observables.simulate`. With J != 0 every observable in which both
transmons take part is simulated on the pair (d^2 levels, closed system, the same pulses, calibrations
and trains as the product model; :func:`wahwah.physics.extensions.coupled_pair`):

* Figs. 2 / S2: both transmons' final populations (marginals) after the four Q_a pulses, Q_a from |0>,
  Q_b from (|0> + i|1>)/sqrt2; pulse j carries the phase j phi on both transmons (one drive);
* Fig. S3 and Table S3 at bias points 2-3: the max over the phases of the final P2b;
* the virtual-Z phases: the phase of the spectator's coherence after one pulse (the driven transmon from
  |0>, its final levels summed over), in the spectator's qubit frame.

Kept from the product model: the calibrations (A_theta, beta) and the DRAG beta observables: the
calibrated transmon's partner sits in |0>, where J only dresses |1a0b>, |0a1b> (detuned by
f01^b - f01^a = 403 MHz: J^2 / 403 MHz, ~0.04 MHz at J = 4 MHz).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.linalg import expm

from wahwah.control.landscape import INITIAL_STATES, evaluate
from wahwah.experiments import observables as obs
from wahwah.physics.awg import on_line
from wahwah.physics.device import Device, resolve
from wahwah.physics.extensions import coupled_pair, pair_propagator
from wahwah.physics.model import drive_line_of
from wahwah.physics.propagate import embed, n_steps, pulse_propagator
from wahwah.physics.pulses import THETAS


def _tag(theta: str) -> str:
    return "pi" if theta == "pi" else "pi2"


def _number(levels: int) -> np.ndarray:
    """Diagonal of n_a + n_b on the pair (Q_a first)."""
    n = np.arange(levels)
    return np.add.outer(n, n).ravel()


def _idle(h0: np.ndarray, t_ns: float) -> np.ndarray:
    w, v = np.linalg.eigh(h0)
    return (v * np.exp(-1j * w * t_ns)) @ v.conj().T


def train_states(h0: np.ndarray, u: np.ndarray, levels: int, phases, n_pulses: int, buffer_ns: float,
                 psi0: np.ndarray) -> np.ndarray:
    """Final pair states (P, d^2) after ``n_pulses`` pulses u, pulse j with phase j phi (each phi of ``phases``)
    followed by t_b: D(j phi) u D(-j phi), D(phi) = exp(i phi (n_a + n_b)) (the drive's phase on both)."""
    n, wait = _number(levels), _idle(h0, buffer_ns)
    out = []
    for phi in np.atleast_1d(np.asarray(phases, float)):
        psi = psi0.astype(complex)
        for j in range(1, n_pulses + 1):
            d = np.exp(1j * j * phi * n)
            psi = wait @ (d * (u @ (d.conj() * psi)))
        out.append(psi)
    return np.array(out)


def marginals(psi: np.ndarray, levels: int) -> tuple[np.ndarray, np.ndarray]:
    """(Q_a populations, Q_b populations) (..., d) of pair states (..., d^2)."""
    p = np.abs(psi.reshape(psi.shape[:-1] + (levels, levels))) ** 2
    return p.sum(axis=-1), p.sum(axis=-2)


def spectator_phase_deg(u: np.ndarray, levels: int, spectator: str, energy_1: float, tg_ns: float) -> float:
    """|Rz angle| (deg) of the spectator's |1> relative to |0> after pulse u (pair, carrier frame), the driven
    transmon from |0>: the phase of c = sum_k <k,1|u|0,1> <k,0|u|0,0>^* (k: the driven transmon's final level;
    the spectator's coherence, its Q_a-outcome branches summed, without the spectator's own transitions) in
    its qubit frame (E_1: its carrier-frame level-1 energy). For u = u_a x u_b, c = u_b[1,1] u_b[0,0]^*:
    :func:`observables.induced_phase_rad` of the spectator's propagator."""
    k = np.arange(levels)
    if spectator == "qb":  # Q_a (driven) first in the tensor
        c = np.sum(u[k * levels + 1, 1] * np.conj(u[k * levels, 0]))
    else:
        c = np.sum(u[levels + k, levels] * np.conj(u[k, 0]))
    alpha = np.angle(c) + energy_1 * tg_ns
    return float(abs(np.rad2deg(np.angle(np.exp(1j * alpha)))))


def _pulse(panel, device: Device, drive: str, levels: int, Am: float, fm: float, beta: float, amp: float):
    """(H0, propagator) of one pulse on the pair; through the device's drive line as the product model plays it
    (:func:`wahwah.physics.awg.on_line`: t_g and the filter's tail, the tail's free evolution undone)."""
    h0, hx, hy = coupled_pair(device, drive, levels)
    shape, line = panel.shape(Am, fm, beta), drive_line_of(device.extensions)
    if line is None:
        return h0, pair_propagator(h0, hx, hy, shape, amp, panel.dt_ns)
    step = shape.tg_ns / n_steps(shape.tg_ns, panel.dt_ns)
    played = on_line(shape, line, step)
    return h0, expm(1j * (played.tg_ns - shape.tg_ns) * h0) @ pair_propagator(h0, hx, hy, played, amp, step)


def strobe_observables(setup, device: Device) -> dict:
    """Figs. 2 / S2 (both transmons' populations) and the Q_b phases of the Wah-Wah pulses, on the pair."""
    s, levels = setup.strobe, setup.numerics["levels"]
    tg = float(s["tg_ns"])
    psi0 = np.kron(embed(INITIAL_STATES["qa"], levels), embed(INITIAL_STATES["qb"], levels))
    out = {}
    for theta, tag in (("pi", "fig2"), ("pi/2", "figS2")):
        panel = replace(obs._panel(setup, device, tg, theta, buffer_ns=s["buffer_ns"]), n_pulses=s["n_pulses"])
        for envelope in ("drag", "wahwah"):
            row = obs._row(setup, device.bias_point, tg, "qa", envelope, theta)
            Am, fm = row.get("Am", 0.0), row.get("fm_MHz", 0.0)
            _, amp = obs._fixed_beta(panel, Am, fm, row["beta_ns"])
            h0, u = _pulse(panel, device, "qa", levels, Am, fm, row["beta_ns"], amp)
            psi = train_states(h0, u, levels, [np.deg2rad(s["phase_step_deg"][theta])], panel.n_pulses,
                               panel.buffer_ns, psi0)[0]
            pa, pb = marginals(psi, levels)
            out[f"{tag}_{envelope}_{_tag(theta)}_populations_qa"] = pa
            out[f"{tag}_{envelope}_{_tag(theta)}_populations_qb"] = pb
            if envelope == "wahwah":
                out[f"phase_qb_wahwah_{_tag(theta)}_deg"] = spectator_phase_deg(u, levels, "qb",
                                                                                panel.op_b.energies[1], tg)
    return out


def qa_phase_observables(setup, device: Device) -> dict:
    """Q_a phase per Q_b DRAG pulse (Table S3's beta, A_theta calibrated on Q_b alone), on the pair."""
    tg, levels = float(setup.strobe["tg_ns"]), setup.numerics["levels"]
    out = {}
    for theta in THETAS:
        panel = replace(obs._panel(setup, device, tg, theta), op_a=obs.driven_transmon(device, "qb", "qb", levels),
                        op_b=obs.driven_transmon(device, "qa", "qb", levels),
                        lambda1=float(device.lambdas("qb", "qb", levels)[0]))
        row = obs._row(setup, device.bias_point, tg, "qb", "drag", theta)
        _, amp = obs._fixed_beta(panel, 0.0, 0.0, row["beta_ns"])
        _, u = _pulse(panel, device, "qb", levels, 0.0, 0.0, row["beta_ns"], amp)
        out[f"phase_qa_drag_{_tag(theta)}_deg"] = spectator_phase_deg(u, levels, "qa", panel.op_b.energies[1], tg)
    return out


def _max_p2b(panel, device: Device, levels: int, Am: float, fm: float, beta: float) -> float:
    _, amp = obs._fixed_beta(panel, Am, fm, beta)
    h0, u = _pulse(panel, device, "qa", levels, Am, fm, beta, amp)
    psi0 = np.kron(embed(INITIAL_STATES["qa"], levels), embed(INITIAL_STATES["qb"], levels))
    pb = marginals(train_states(h0, u, levels, panel.phases, panel.n_pulses, panel.buffer_ns, psi0), levels)[1]
    return float(pb[:, 2].max())


def leakage_observables(setup, raw: dict, device: Device, ends: dict) -> dict:
    """Fig. S3 by the measured procedure (beta linear in f_m between ``ends``) and Table S3 at the other bias
    points: max over the phases of the final P2b, on the pair."""
    tg, levels = float(setup.strobe["tg_ns"]), setup.numerics["levels"]
    out = {}
    for theta in THETAS:
        row = obs._row(setup, device.bias_point, tg, "qa", "wahwah", theta)
        panel = obs._panel(setup, device, tg, theta, n_phases=setup.landscape["measured_procedure"]["n_phases"])
        fm = np.array(ends[theta])
        cal = evaluate(panel, np.full(2, row["Am"]), fm, np.ones(2), np.full(2, panel.beta_start_ns))
        beta = float(np.interp(row["fm_MHz"], fm, cal["beta_ns"]))
        out[f"figS3_{_tag(theta)}_max_P2b"] = _max_p2b(panel, device, levels, row["Am"], row["fm_MHz"], beta)
    for bias in (int(b) for b in raw["bias_points"] if int(b) != device.bias_point):
        other = resolve(raw, bias)
        for theta in THETAS:
            try:
                row = obs._row(setup, bias, tg, "qa", "wahwah", theta)
            except KeyError:
                continue
            panel = obs._panel(setup, other, tg, theta)
            out[f"bias{bias}_wahwah_{_tag(theta)}_max_P2b"] = _max_p2b(panel, other, levels, row["Am"],
                                                                       row["fm_MHz"], row["beta_ns"])
    return out


def qb_leakage_per_qa_pulse(setup, device: Device) -> dict[str, float]:
    """Q_b's 1 -> 2 probability per Q_a DRAG pulse (Fig. 2's: Table S3's beta, A_theta calibrated), Q_a in I/2
    (an RB average: linear in Q_a's state), on the pair with the device's J (``..._pair``) and in the product
    model (``..._product``, Q_a's state irrelevant). Not an observation: a check of what the product-model RB
    leaves out."""
    s, levels = setup.strobe, setup.numerics["levels"]
    tg = float(s["tg_ns"])
    out = {}
    for theta in THETAS:
        panel = obs._panel(setup, device, tg, theta)
        beta = obs._row(setup, device.bias_point, tg, "qa", "drag", theta)["beta_ns"]
        _, amp = obs._fixed_beta(panel, 0.0, 0.0, beta)
        _, u = _pulse(panel, device, "qa", levels, 0.0, 0.0, beta, amp)
        amp4 = u.reshape(levels, levels, levels, levels)  # [a out, b out, a in, b in]
        out[f"qb_leak_per_qa_drag_{_tag(theta)}_pair"] = float(np.mean(np.sum(np.abs(amp4[:, 2, :2, 1]) ** 2, axis=0)))
        ub = pulse_propagator(panel.op_b, panel.shape(0.0, 0.0, beta), amp, panel.dt_ns)
        out[f"qb_leak_per_qa_drag_{_tag(theta)}_product"] = float(abs(ub[2, 1]) ** 2)
    return out


def simulate(setup, raw: dict, ends: dict, gate_times_ns=(16.0, 20.0, 24.0)) -> dict:
    """:func:`observables.simulate` of ``raw``, the observables in which both transmons take part on the pair
    when the device's bus coupling is not zero."""
    device = resolve(raw, setup.strobe["bias_point"])
    if device.extensions.bus_coupling_MHz == 0:
        return obs.simulate(setup, raw, ends, gate_times_ns)
    return {**strobe_observables(setup, device), **qa_phase_observables(setup, device),
            **leakage_observables(setup, raw, device, ends), **obs.drag_beta_observables(setup, device, gate_times_ns)}
