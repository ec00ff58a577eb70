"""The headline pulses without the rotating-wave approximation, against their RWA propagators (issue 20 §2).

Every RB pulse (Q_a and Q_b DRAG, Q_a Wah-Wah of Table S3, pi and pi/2) is integrated on both transmons with the
line's real field (:mod:`wahwah.physics.lab_frame`: counter-rotating terms of the carrier on every transition, ps
steps) and compared, in the carrier frame, with the RWA propagator of the same calibrated pulse at the same step.
The counter-rotating term depends on the carrier's phase chi = w_c t0 at the pulse's start (an RB sequence plays its
pulses at many t0): every full-model number is the mean over ``carrier_phases`` values of chi uniform in [0, pi),
with its range. The trains of Figs. 2 and S2 (training data of the inference stage) are compared the same way
(:func:`compare_trains`). Table rows: ``kind`` pulse, train or bound (:func:`sequence_bounds`). Time in ns,
frequencies in rad/ns unless a name says otherwise.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.config.configtools import ConfigError, file_setting, key_path
from wahwah.control.gates import virtual_z
from wahwah.control.gateset import gate_from_row, rb_pulses, select_gate
from wahwah.experiments.rb_sequences import n_max_for
from wahwah.physics.device import TRANSMONS, TWO_PI, Device
from wahwah.physics.lab_frame import bloch_siegert_coefficients, full_propagators, full_train_propagators
from wahwah.physics.model import driven_transmon
from wahwah.physics.propagate import node_times, pulse_propagator, train_propagators
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS

QUANTITIES = {  # quantity -> unit
    "P2_from_0": "probability", "P2_from_1": "probability", "process_infidelity": "1",
    "process_infidelity_after_z": "1", "phase_deg": "deg", "phase_bs_predicted_deg": "deg",
    "bloch_siegert_01_peak_kHz": "kHz", "bloch_siegert_12_peak_kHz": "kHz",
    "train_P2_from_0": "probability", "train_P2_from_1": "probability", "train_process_infidelity_after_z": "1",
}


def qubit_comparison(u_rwa: np.ndarray, u_full: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(1 - F_pro, 1 - F_pro after the best Z, Z angle a in rad) of each full propagator against the RWA one.

    N is the qubit block of U_full U_rwa^dagger (all levels: a leaking pulse that leaks alike in both models gives
    N = 1), F_pro = |Tr N|^2 / 4; a z rotation Rz(a) after the gate gives |Tr| = |N_00| + |N_11| at its best
    a = arg N_11 - arg N_00 (U_full ~ Rz(a) U_rwa, Rz(a) = diag(e^-ia/2, e^ia/2)).
    """
    n = (u_full @ u_rwa.conj().T)[..., :2, :2]
    d0, d1 = n[..., 0, 0], n[..., 1, 1]
    return 1.0 - np.abs(d0 + d1) ** 2 / 4.0, 1.0 - (np.abs(d0) + np.abs(d1)) ** 2 / 4.0, np.angle(d1 * np.conj(d0))


def wrapped_deg(angle_rad) -> np.ndarray:
    """An angle in degrees in (-180, 180]."""
    return -np.degrees(np.angle(np.exp(-1j * np.asarray(angle_rad))))


def pulse_numbers(op, shape, amplitude: float, carrier_rad_ns: float, theta: float, dt_ns: float,
                  carrier_phases: np.ndarray) -> dict[str, tuple[float, np.ndarray]]:
    """quantity -> (RWA value, full values per carrier phase) for one pulse on one transmon (``theta``: the qubit
    rotation the phase is read against, 0 for a spectator)."""
    u_rwa = pulse_propagator(op, shape, amplitude, dt_ns)
    u_full = full_propagators(op, shape, amplitude, carrier_rad_ns, dt_ns, carrier_phases)
    infid, infid_z, _ = qubit_comparison(u_rwa, u_full)
    z_rwa = virtual_z(u_rwa, theta)
    z_full = z_rwa + np.angle(np.exp(1j * (np.array([virtual_z(u, theta) for u in u_full]) - z_rwa)))
    c = bloch_siegert_coefficients(op, carrier_rad_ns)
    times, h = node_times(shape.tg_ns, dt_ns)
    env_i, env_q = shape.unit_envelopes(times)
    power = amplitude**2 * (env_i**2 + env_q**2)  # |Omega|^2 at the Gauss-Legendre nodes
    integral = 0.5 * h * float(np.sum(power))  # two-node Gauss-Legendre rule per step
    to_khz = 1e6 / TWO_PI * float(np.max(power))
    zero = np.zeros(len(carrier_phases))
    return {
        "P2_from_0": (abs(u_rwa[2, 0]) ** 2, np.abs(u_full[:, 2, 0]) ** 2),
        "P2_from_1": (abs(u_rwa[2, 1]) ** 2, np.abs(u_full[:, 2, 1]) ** 2),
        "process_infidelity": (0.0, infid),
        "process_infidelity_after_z": (0.0, infid_z),
        "phase_deg": (np.degrees(z_rwa), np.degrees(z_full)),
        "phase_bs_predicted_deg": (0.0, zero + np.degrees(-(c[1] - c[0]) * integral)),
        "bloch_siegert_01_peak_kHz": (0.0, zero + (c[1] - c[0]) * to_khz),
        "bloch_siegert_12_peak_kHz": (0.0, zero + (c[2] - c[1]) * to_khz),
    }


def carrier_phase_grid(n: int) -> np.ndarray:
    """n carrier phases chi uniform in [0, pi) (the counter-rotating term has period pi in chi)."""
    return np.arange(n) * np.pi / n


def resolved_settings(cfg: dict) -> dict:
    """The stage's settings (config ``beyond_rwa``) with rb's defaults filled in: bias point, gate times, DRAG rows
    (rb.drag_parameters), levels (numerics.levels), span_ns and the alternating buffer per gate time (rb)."""
    own, rb = cfg["beyond_rwa"], cfg["rb"]
    tgs = [float(t) for t in (own["gate_times_ns"] or rb["gate_times_ns"])]
    tb = rb["alternating"]["tb_min_ns"]
    strobe = cfg["stroboscopic"]
    return {**own, "gate_times_ns": tgs, "levels": own["levels"] or cfg["numerics"]["levels"],
            "bias_point": rb["bias_point"], "drag_parameters": rb["drag_parameters"], "span_ns": 1e3 * rb["span_us"],
            "alternating_tb_ns": {t: float(tb) if tb is not None else t + 4.0 for t in tgs},
            "strobe": {k: strobe[k] for k in ("bias_point", "tg_ns", "buffer_ns", "n_pulses", "phase_step_deg",
                                              "pulse_parameters")}}


def check_config(cfg: dict, files: list[str]) -> None:
    """One-line ConfigError naming the file and key of a ``beyond_rwa`` setting the stage cannot run."""
    own, default = cfg["beyond_rwa"], files[-1] if files else "<config>"

    def fail(parts, message):
        raise ConfigError(f"{file_setting(parts, files, default)}: key '{key_path(parts)}': {message}")

    rb_tgs = [float(t) for t in cfg["rb"]["gate_times_ns"]]
    for i, tg in enumerate(own["gate_times_ns"] or []):
        if float(tg) not in rb_tgs:
            fail(["beyond_rwa", "gate_times_ns", i], f"{tg} is not one of rb.gate_times_ns {rb_tgs} (the RB pulses)")
    if own["check_dt_ps"] == own["dt_ps"]:
        fail(["beyond_rwa", "check_dt_ps"], f"equals dt_ps = {own['dt_ps']}: the step check needs another step")
    if own["check_levels"] == (own["levels"] or cfg["numerics"]["levels"]):
        fail(["beyond_rwa", "check_levels"], f"equals the levels simulated ({own['check_levels']}): the truncation "
             "check needs another number")


def compare_pulses(device: Device, gates: pd.DataFrame, settings: dict, log=print) -> pd.DataFrame:
    """Tidy table of every RB pulse at ``settings['gate_times_ns']``: one row per pulse, transmon and quantity.

    ``settings`` (:func:`resolved_settings`): dt_ps (step of both propagators), check_dt_ps (the step-convergence
    check), carrier_phases, levels and check_levels (the truncation check), drag_parameters. Columns rwa, full (mean over chi), full_min, full_max,
    difference (full - rwa), step_change (|difference at check_dt_ps - difference|), truncation_change.
    """
    phases = carrier_phase_grid(settings["carrier_phases"])
    rows = []
    for tg in settings["gate_times_ns"]:
        for pulse in rb_pulses(device, gates, None, float(tg), settings["drag_parameters"], ["paper"], {}):
            name = f"{pulse.carrier}_{pulse.envelope}_{pulse.theta.replace('/', '')}_tg{float(tg):g}"
            carrier = TWO_PI * device.carrier_GHz(pulse.carrier)
            for k in TRANSMONS:
                theta = THETAS[pulse.theta] if k == pulse.carrier else 0.0
                runs = _checked_runs(settings, lambda levels, dt: pulse_numbers(
                    driven_transmon(device, k, pulse.carrier, levels), pulse.shape, pulse.amplitude, carrier, theta,
                    dt, phases))
                rows += _rows(runs, settings, kind="pulse", bias_point=device.bias_point, tg_ns=float(tg), pulse=name,
                              carrier=pulse.carrier, envelope=pulse.envelope, theta=pulse.theta,
                              parameters=pulse.parameters, transmon=k, A_theta_MHz=pulse.amplitude * MHZ_PER_RAD_NS)
            log(f"{name}: done")
    return pd.DataFrame(rows)


def _rows(runs: dict, settings: dict, **keys) -> list[dict]:
    """Tidy rows of one pulse (or train) on one transmon from its runs main, step and levels (quantity -> (RWA,
    full values per carrier phase))."""
    rows = []
    for quantity, (rwa, full) in runs["main"].items():
        diff = float(np.mean(full)) - rwa
        check = {key: float(np.mean(runs[key][quantity][1])) - runs[key][quantity][0] for key in ("step", "levels")}
        rows.append({**keys, "quantity": quantity, "unit": QUANTITIES[quantity], "rwa": rwa,
                     "full": float(np.mean(full)), "full_min": float(np.min(full)), "full_max": float(np.max(full)),
                     "difference": diff, "step_ps": settings["dt_ps"], "step_change": abs(check["step"] - diff),
                     "levels": settings["levels"], "truncation_change": abs(check["levels"] - diff)})
    return rows


def _checked_runs(settings: dict, numbers) -> dict:
    """{main, step, levels: numbers(levels, dt_ns)} at the settings' step and truncation and their checks."""
    return {key: numbers(levels, 1e-3 * dt_ps) for key, levels, dt_ps in (
        ("main", settings["levels"], settings["dt_ps"]), ("step", settings["levels"], settings["check_dt_ps"]),
        ("levels", settings["check_levels"], settings["dt_ps"]))}


def train_numbers(op, shape, amplitude: float, carrier_rad_ns: float, phase_step_rad: float, n_pulses: int,
                  buffer_ns: float, dt_ns: float, carrier_phases: np.ndarray) -> dict[str, tuple[float, np.ndarray]]:
    """quantity -> (RWA value, full values per carrier phase of the first pulse) after a Fig. 2 train of one
    transmon: P(2) from |0> and |1>, the process infidelity after the best Z between the two train propagators."""
    u_rwa = train_propagators(pulse_propagator(op, shape, amplitude, dt_ns), op, phase_step_rad, n_pulses, buffer_ns)
    u_full = full_train_propagators(op, shape, amplitude, carrier_rad_ns, phase_step_rad, n_pulses, buffer_ns, dt_ns,
                                    carrier_phases)
    return {"train_P2_from_0": (abs(u_rwa[2, 0]) ** 2, np.abs(u_full[:, 2, 0]) ** 2),
            "train_P2_from_1": (abs(u_rwa[2, 1]) ** 2, np.abs(u_full[:, 2, 1]) ** 2),
            "train_process_infidelity_after_z": (0.0, qubit_comparison(u_rwa, u_full)[1])}


def compare_trains(device: Device, gates: pd.DataFrame, settings: dict, log=print) -> pd.DataFrame:
    """The trains of Figs. 2 and S2 (settings['strobe'], the stroboscopic stage's): n Q_a pulses (DRAG and Table S3's
    Wah-Wah, pi and pi/2 at their phase step), each followed by t_b, on both transmons; empty when the stage's bias
    point is not the comparison's (its gates are another bias point's)."""
    strobe = settings["strobe"]
    if strobe["bias_point"] != device.bias_point:
        log(f"trains skipped: stroboscopic.bias_point {strobe['bias_point']} is not {device.bias_point}")
        return pd.DataFrame()
    phases = carrier_phase_grid(settings["carrier_phases"])
    carrier = TWO_PI * device.carrier_GHz("qa")
    rows = []
    for envelope in ("drag", "wahwah"):
        for theta in THETAS:
            row = select_gate(gates, tg_ns=float(strobe["tg_ns"]), target="qa", envelope=envelope, theta=theta,
                              parameters=strobe["pulse_parameters"])
            shape, amplitude = gate_from_row(row)
            phi = np.radians(strobe["phase_step_deg"][theta])
            name = f"train{strobe['n_pulses']}_qa_{envelope}_{theta.replace('/', '')}_tg{float(strobe['tg_ns']):g}"
            for k in TRANSMONS:
                runs = _checked_runs(settings, lambda levels, dt: train_numbers(
                    driven_transmon(device, k, "qa", levels), shape, amplitude, carrier, phi, strobe["n_pulses"],
                    strobe["buffer_ns"], dt, phases))
                rows += _rows(runs, settings, kind="train", bias_point=device.bias_point, tg_ns=float(strobe["tg_ns"]),
                              pulse=name, carrier="qa", envelope=envelope, theta=theta,
                              parameters=strobe["pulse_parameters"], transmon=k, A_theta_MHz=amplitude * MHZ_PER_RAD_NS)
            log(f"{name}: done")
    return pd.DataFrame(rows)


def sequence_bounds(table: pd.DataFrame, settings: dict) -> pd.DataFrame:
    """What the full model can move in alternating RB of Q_b, per gate time and Q_a family (rows of the same table).

    leakage_change_per_sequence: (2 N_max + 1) times the largest |change of P(2_b)| of one Q_a pulse (from |0> or |1>)
    plus that of one Q_b pulse, N_max of the longest sequence (rb.span_us) at the alternating buffer of rb;
    eps_change_bound: per step, the largest leakage change of each pulse plus its process infidelity after the best
    Z plus the residual Z error (change of Q_b's phase)^2 / 6 (average infidelity of a Z of that angle).
    """
    rows = []
    qb = table[(table.transmon == "qb") & (table.kind == "pulse")]
    for tg, group in qb.groupby("tg_ns"):
        n_pulses = 2 * n_max_for(settings["span_ns"], float(tg), settings["alternating_tb_ns"][float(tg)]) + 1

        def worst(sel, quantity):
            return float(np.max(np.abs(sel[sel.quantity == quantity].difference)))

        qb_pulses = group[group.carrier == "qb"]
        for family in sorted(set(group[group.carrier == "qa"].envelope)):
            qa_pulses = group[(group.carrier == "qa") & (group.envelope == family)]
            leak = [max(worst(s, "P2_from_0"), worst(s, "P2_from_1")) for s in (qa_pulses, qb_pulses)]
            eps = sum(l + worst(s, "process_infidelity_after_z") + np.radians(worst(s, "phase_deg")) ** 2 / 6.0
                      for l, s in zip(leak, (qa_pulses, qb_pulses)))
            for quantity, value in (("leakage_change_per_sequence", n_pulses * sum(leak)),
                                    ("eps_change_bound", eps), ("pulses_per_sequence", float(n_pulses))):
                rows.append({"kind": "bound", "bias_point": int(group.bias_point.iloc[0]), "tg_ns": float(tg),
                             "pulse": f"alternating_{family}_tg{float(tg):g}", "carrier": "qa+qb", "envelope": family,
                             "transmon": "qb", "quantity": quantity, "unit": "1", "difference": value,
                             "step_ps": float(group.step_ps.iloc[0])})
    return pd.DataFrame(rows)
