"""The inference stage's training measurements, as the simulated device produces them.

Every observable is a number the paper measured with pulses it lists (Table S3), computed
here for one device mapping (closed system: these are short pulse trains, and the paper
reads them through SPAM of a few percent, far above the decoherence they would add):

* Figs. 2 and S2: final populations after four Q_a pulses (phase steps 237 / 319 deg), Table
  S3's beta, A_theta calibrated (``stroboscopic.pulse_parameters: paper``); the true final
  populations of both transmons (the measurement chain is applied by ``analysis.inference``).
* Fig. S3 (bias point 1) by the experiment's procedure: beta calibrated at the two ends of
  the f_m range at Table S3's A_m, linear in f_m between, A_theta calibrated; max over the
  caption's 80 phases of the final P2b at Table S3's (A_m, f_m).
* Table S3 at bias points 2 and 3 ("similar leakage mitigation, data not shown"): max over
  phi of P2b of Table S3's Wah-Wah pulses (beta from the table, A_theta calibrated).
* Virtual-Z phases (deg per pulse): the relative phase of |1> and |0> of the spectator, in
  its qubit frame, after one pulse of the other carrier (what the echo measures when no
  population is lost; ``tests/test_inference.py`` checks it against the echo method).
* Table S3's Q_a DRAG beta at each gate time, and Q_b's at the strobe t_g: beta of the calibrated DRAG pulse.

Units: populations 1, phases deg, beta ns.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from wahwah.control.landscape import (Panel, calibrate_fixed_beta, envelopes, evaluate, grid_axes,
                                      make_panel, propagators, train_leakage, INITIAL_STATES)
from wahwah.physics.device import Device, resolve
from wahwah.physics.model import driven_transmon
from wahwah.control.gateset import gate_from_row
from wahwah.physics.propagate import embed, pulse_propagator, train_propagators
from wahwah.physics.pulses import THETAS


@dataclass(frozen=True)
class Observable:
    """What one training (or reported) quantity is, and its unit."""

    unit: str
    description: str


OBSERVABLES: dict[str, Observable] = {
    "fig2_drag_pi_leaked_fraction": Observable("1", "Fig. 2: final P2b / initial P1b after four Q_a DRAG pi pulses"),
    "fig2_wahwah_pi_P2b": Observable("1", "Fig. 2: final P2b after four Q_a Wah-Wah pi pulses"),
    "fig2_drag_pi_P2a": Observable("1", "Fig. 2(b): final P2a (Q_a internal leakage) after four DRAG pi pulses"),
    "fig2_wahwah_pi_P2a": Observable("1", "Fig. 2(b): final P2a after four Wah-Wah pi pulses"),
    "figS2_drag_pi2_P2b": Observable("1", "Fig. S2(a): final P2b after four Q_a DRAG pi/2 pulses"),
    "figS2_wahwah_pi2_P2b": Observable("1", "Fig. S2(b): final P2b after four Q_a Wah-Wah pi/2 pulses"),
    "figS3_pi_max_P2b": Observable("1", "Fig. S3(a): max over 80 phi of P2b at Table S3's pi point, measured procedure"),
    "figS3_pi2_max_P2b": Observable("1", "Fig. S3(c): the same at Table S3's pi/2 point"),
    "bias2_wahwah_pi_max_P2b": Observable("1", "Table S3, bias point 2: max over phi of P2b, Wah-Wah pi"),
    "bias2_wahwah_pi2_max_P2b": Observable("1", "Table S3, bias point 2: max over phi of P2b, Wah-Wah pi/2"),
    "bias3_wahwah_pi_max_P2b": Observable("1", "Table S3, bias point 3: max over phi of P2b, Wah-Wah pi"),
    "bias3_wahwah_pi2_max_P2b": Observable("1", "Table S3, bias point 3: max over phi of P2b, Wah-Wah pi/2"),
    "phase_qb_wahwah_pi_deg": Observable("deg", "Q_b phase per Q_a Wah-Wah pi pulse (paper 38)"),
    "phase_qb_wahwah_pi2_deg": Observable("deg", "Q_b phase per Q_a Wah-Wah pi/2 pulse (paper 8.2)"),
    "phase_qa_drag_pi_deg": Observable("deg", "Q_a phase per Q_b DRAG pi pulse (paper 9.3)"),
    "phase_qa_drag_pi2_deg": Observable("deg", "Q_a phase per Q_b DRAG pi/2 pulse (paper 2.5)"),
    "beta_qb_drag_tg16_ns": Observable("ns", "beta of the calibrated Q_b DRAG pi pulse, t_g = 16 ns (Table S3: 0.7)"),
    "beta_qa_drag_tg16_ns": Observable("ns", "beta of the calibrated Q_a DRAG pi pulse, t_g = 16 ns (Table S3: 0.6)"),
    "beta_qa_drag_tg20_ns": Observable("ns", "the same at t_g = 20 ns (Table S3: 0.6)"),
    "beta_qa_drag_tg24_ns": Observable("ns", "the same at t_g = 24 ns (Table S3: 0.6)"),
}


@dataclass(frozen=True)
class Setup:
    """What the observables need besides the device: the run's settings (config sections)."""

    pulses: dict  # config `pulses` (sigma, edge convention, Table S3 rows)
    numerics: dict  # config `numerics`
    strobe: dict  # config `stroboscopic`
    landscape: dict  # config `landscape` (train, calibration settings, f_m range, measured procedure)


def _row(setup: Setup, bias: int, tg: float, target: str, envelope: str, theta: str) -> dict:
    for r in setup.pulses["table"]:
        if (r["bias_point"], float(r["tg_ns"]), r["target"], r["envelope"], r["theta"]) == (bias, tg, target,
                                                                                            envelope, theta):
            return r
    raise KeyError(f"no Table S3 row for {target} {envelope} {theta} at bias point {bias}, t_g {tg:g} ns")


def _panel(setup: Setup, device: Device, tg: float, theta: str, n_phases: int | None = None,
           buffer_ns: float | None = None) -> Panel:
    s = dict(setup.landscape)
    s.pop("dt_ns", None)  # the observables keep numerics.dt_ns (landscape.dt_ns is the landscapes' and optimiser's)
    if n_phases is not None:
        s["n_phases"] = n_phases
    if buffer_ns is not None:
        s["buffer_ns"] = buffer_ns
    return make_panel(device, tg, theta, setup.pulses, setup.numerics, s)


def _fixed_beta(panel: Panel, Am: float, fm: float, beta: float) -> tuple[object, float]:
    """(envelopes, amplitude rad/ns) of one pulse with beta fixed, A_theta calibrated."""
    env = envelopes(panel, [Am], [fm])
    cal = calibrate_fixed_beta(panel, env, [beta], [1.0])
    return env, float(cal.x[0] * env.first_estimate[0])


def train_final(panel: Panel, op, u: np.ndarray, phase_step_rad: float, psi0: np.ndarray) -> np.ndarray:
    """Final populations (d,) of ``op`` after the panel's pulse train (pulse j with phase j phi, t_b after each)."""
    total = train_propagators(u, op, phase_step_rad, panel.n_pulses, panel.buffer_ns)
    return np.abs(total @ embed(psi0, op.levels)) ** 2


def induced_phase_rad(op, u: np.ndarray, tg_ns: float) -> float:
    """Rz angle (rad, in (-pi, pi]) of |1> relative to |0> of a spectator after pulse ``u`` (carrier frame).

    In its qubit frame: the carrier frame's level-1 energy E_1 = w01 - w_c rotates out over t_g.
    Sign convention Rz(a) = exp(-i a sigma_z / 2), as the virtual-Z stage's.
    """
    alpha = np.angle(u[1, 1]) - np.angle(u[0, 0]) + op.energies[1] * tg_ns
    return float(np.angle(np.exp(1j * alpha)))


def _phase_deg(op, u: np.ndarray, tg_ns: float) -> float:
    """|induced phase| in deg: the paper quotes magnitudes."""
    return float(abs(np.rad2deg(induced_phase_rad(op, u, tg_ns))))


def strobe_observables(setup: Setup, device: Device) -> dict[str, np.ndarray | float]:
    """Figs. 2 / S2 (true final populations of both transmons) and the Q_b phases of the Wah-Wah pulses."""
    s = setup.strobe
    tg = float(s["tg_ns"])
    out = {}
    for theta, tag in (("pi", "fig2"), ("pi/2", "figS2")):
        panel = replace(_panel(setup, device, tg, theta, buffer_ns=s["buffer_ns"]), n_pulses=s["n_pulses"])
        phase = np.deg2rad(s["phase_step_deg"][theta])
        for envelope in ("drag", "wahwah"):
            row = _row(setup, device.bias_point, tg, "qa", envelope, theta)
            env, amp = _fixed_beta(panel, row.get("Am", 0.0), row.get("fm_MHz", 0.0), row["beta_ns"])
            beta = [row["beta_ns"]]
            ua = propagators(panel.op_a, env, [0], [amp], beta)[0]
            ub = propagators(panel.op_b, env, [0], [amp], beta)[0]
            out[f"{tag}_{envelope}_{'pi' if theta == 'pi' else 'pi2'}_populations_qa"] = train_final(
                panel, panel.op_a, ua, phase, INITIAL_STATES["qa"])
            out[f"{tag}_{envelope}_{'pi' if theta == 'pi' else 'pi2'}_populations_qb"] = train_final(
                panel, panel.op_b, ub, phase, INITIAL_STATES["qb"])
            if envelope == "wahwah":
                out[f"phase_qb_wahwah_{'pi' if theta == 'pi' else 'pi2'}_deg"] = _phase_deg(panel.op_b, ub, tg)
    return out


def qa_phase_observables(setup: Setup, device: Device) -> dict[str, float]:
    """Q_a phase per Q_b DRAG pulse (Table S3's beta, A_theta calibrated on Q_b) at the strobe bias point and t_g."""
    tg, levels = float(setup.strobe["tg_ns"]), setup.numerics["levels"]
    out = {}
    for theta in THETAS:
        panel = replace(_panel(setup, device, tg, theta), op_a=driven_transmon(device, "qb", "qb", levels),
                        op_b=driven_transmon(device, "qa", "qb", levels),
                        lambda1=float(device.lambdas("qb", "qb", levels)[0]))
        row = _row(setup, device.bias_point, tg, "qb", "drag", theta)
        env, amp = _fixed_beta(panel, 0.0, 0.0, row["beta_ns"])
        u = propagators(panel.op_b, env, [0], [amp], [row["beta_ns"]])[0]
        out[f"phase_qa_drag_{'pi' if theta == 'pi' else 'pi2'}_deg"] = _phase_deg(panel.op_b, u, tg)
    return out


def procedure_ends(setup: Setup, device: Device) -> dict[str, tuple[float, float]]:
    """theta -> the f_m (MHz) of the two columns whose calibrated beta the measured procedure interpolates.

    As :func:`wahwah.experiments.measured_landscape.boundary_beta` on the landscape's f_m grid at Table S3's
    A_m: the outermost columns with a valid calibrated pulse (f_m = 0 has too little in-phase area at A_m = 0.9).
    A property of the pulse shapes; the inference finds it once, with the prior-centre device.
    """
    tg = float(setup.strobe["tg_ns"])
    _, fm_axis = grid_axes(setup.landscape)
    out = {}
    for theta in THETAS:
        row = _row(setup, device.bias_point, tg, "qa", "wahwah", theta)
        panel = _panel(setup, device, tg, theta)
        cal = evaluate(panel, np.full(len(fm_axis), row["Am"]), fm_axis, np.ones(len(fm_axis)),
                       np.full(len(fm_axis), panel.beta_start_ns))
        valid = np.flatnonzero(cal["valid"])
        if len(valid) < 2:
            raise ValueError(f"the measured procedure needs two valid f_m columns at A_m = {row['Am']} ({theta})")
        out[theta] = (float(fm_axis[valid[0]]), float(fm_axis[valid[-1]]))
    return out


def procedure_observables(setup: Setup, device: Device, ends: dict) -> dict[str, float]:
    """Fig. S3 at Table S3's points by the experiment's procedure (beta linear in f_m between ``ends``)."""
    tg = float(setup.strobe["tg_ns"])
    out = {}
    for theta in THETAS:
        row = _row(setup, device.bias_point, tg, "qa", "wahwah", theta)
        panel = _panel(setup, device, tg, theta, n_phases=setup.landscape["measured_procedure"]["n_phases"])
        fm = np.array(ends[theta])
        cal = evaluate(panel, np.full(2, row["Am"]), fm, np.ones(2), np.full(2, panel.beta_start_ns))
        beta = float(np.interp(row["fm_MHz"], fm, cal["beta_ns"]))
        env, amp = _fixed_beta(panel, row["Am"], row["fm_MHz"], beta)
        ub = propagators(panel.op_b, env, [0], [amp], [beta])
        out[f"figS3_{'pi' if theta == 'pi' else 'pi2'}_max_P2b"] = float(train_leakage(panel, ub).max())
    return out


def other_bias_observables(setup: Setup, raw: dict, biases=(2, 3)) -> dict[str, float]:
    """Max over phi of P2b of Table S3's Wah-Wah pulses at the other bias points (beta from the table)."""
    tg = float(setup.strobe["tg_ns"])
    out = {}
    for bias in biases:
        if str(bias) not in raw["bias_points"]:
            continue
        device = resolve(raw, bias)
        for theta in THETAS:
            try:
                row = _row(setup, bias, tg, "qa", "wahwah", theta)
            except KeyError:
                continue
            panel = _panel(setup, device, tg, theta)
            env, amp = _fixed_beta(panel, row["Am"], row["fm_MHz"], row["beta_ns"])
            ub = propagators(panel.op_b, env, [0], [amp], [row["beta_ns"]])
            out[f"bias{bias}_wahwah_{'pi' if theta == 'pi' else 'pi2'}_max_P2b"] = float(train_leakage(panel, ub).max())
    return out


def drag_beta_observables(setup: Setup, device: Device, gate_times_ns) -> dict[str, float]:
    """beta (ns) of the calibrated Q_a DRAG pi pulse at each gate time, and of Q_b's at the strobe t_g (A, beta free)."""
    levels = setup.numerics["levels"]
    out = {}
    for tg in gate_times_ns:
        panel = _panel(setup, device, float(tg), "pi")
        cal = evaluate(panel, [0.0], [0.0], [1.0], [panel.beta_start_ns])
        out[f"beta_qa_drag_tg{float(tg):g}_ns"] = float(cal["beta_ns"][0])
    tg = float(setup.strobe["tg_ns"])
    panel = replace(_panel(setup, device, tg, "pi"), op_a=driven_transmon(device, "qb", "qb", levels),
                    lambda1=float(device.lambdas("qb", "qb", levels)[0]))
    cal = evaluate(panel, [0.0], [0.0], [1.0], [panel.beta_start_ns])
    out[f"beta_qb_drag_tg{tg:g}_ns"] = float(cal["beta_ns"][0])
    return out


def beta_gate_times(names) -> tuple[float, ...]:
    """The t_g (ns) of the ``beta_qa_drag_tg<t>_ns`` observables among ``names``."""
    return tuple(float(n[len("beta_qa_drag_tg"):-len("_ns")]) for n in names if n.startswith("beta_qa_drag_tg"))


def simulate(setup: Setup, raw: dict, ends: dict, gate_times_ns=(16.0, 20.0, 24.0)) -> dict:
    """Every observable of the device mapping ``raw`` (at the strobe bias point, and the other bias points).

    Populations of Figs. 2 / S2 come as arrays ``<tag>_populations_q<k>`` (true, all d levels);
    ``ends``: :func:`procedure_ends`.
    """
    device = resolve(raw, setup.strobe["bias_point"])
    others = tuple(int(b) for b in raw["bias_points"] if int(b) != device.bias_point)
    return {**strobe_observables(setup, device), **qa_phase_observables(setup, device),
            **procedure_observables(setup, device, ends), **other_bias_observables(setup, raw, others),
            **drag_beta_observables(setup, device, gate_times_ns)}


def prerotation_maps(device: Device, pulse_rows: dict, numerics: dict) -> tuple[np.ndarray, ...]:
    """Population maps (3, 3) of Q_b's pre-rotations I, Rx01(pi), Rx12(pi) as the simulated pulses do them.

    ``pulse_rows``: {"01": gates-table row of the Q_b DRAG pi pulse, "12": pulses12 row of its 1-2 pi
    pulse}; each acts in its carrier's frame (closed system). Entry (i, j): population reaching level i
    (levels above 2 counted as 2) from level j.
    """
    levels, dt = numerics["levels"], numerics["dt_ns"]
    maps = [np.eye(3)]
    for key in ("01", "12"):
        row = pulse_rows[key]
        shape, amp = gate_from_row(row)
        u = pulse_propagator(driven_transmon(device, "qb", str(row.get("carrier", "qb")), levels), shape, amp, dt)
        m = np.abs(u[:, :3]) ** 2
        maps.append(np.vstack([m[:2], m[2:].sum(axis=0, keepdims=True)]))
    return tuple(maps)
