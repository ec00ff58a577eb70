"""The gate set of a run: which pulses to calibrate, their calibration, and lookup.

For every bias point and gate time: Q_a DRAG and Q_b DRAG pi and pi/2 pulses, and the
Q_a Wah-Wah pulses that Table S3 lists. Each gate is calibrated twice where Table S3
gives beta: ``paper`` (beta from the table, A_theta calibrated) and ``calibrated``
(A_theta and beta calibrated); gates without a table row get ``calibrated`` only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from wahwah.physics.device import Device
from wahwah.control.gates import CalibratedGate, CalibrationError, calibrate
from wahwah.physics.engine import GateSuperops, OpenSystem, gate_superops
from wahwah.physics.model import driven_transmon
from wahwah.physics.pulses import MHZ_PER_RAD_NS, THETAS, Shape, sampled_waveform
from wahwah.config.pulsetable import table_key



@dataclass(frozen=True)
class GateSpec:
    """One gate to calibrate; beta_ns is the starting (or, for ``paper``, fixed) beta."""

    bias_point: int
    tg_ns: float
    target: str
    envelope: str
    theta: str
    parameters: str
    Am: float
    fm_MHz: float
    beta_ns: float
    beta_paper_ns: float | None


def gate_specs(cfg: dict, bias_point: int) -> list[GateSpec]:
    """All gates of ``bias_point`` at every configured gate time."""
    table = {table_key(r): r for r in cfg["pulses"]["table"]}
    specs = []
    for tg in cfg["gate_times_ns"]:
        for target, envelope in (("qa", "drag"), ("qa", "wahwah"), ("qb", "drag")):
            for theta in THETAS:
                row = table.get((bias_point, float(tg), target, envelope, theta))
                if row is None and envelope == "wahwah":
                    continue
                am, fm = (row["Am"], row["fm_MHz"]) if row else (0.0, 0.0)
                beta = row["beta_ns"] if row else None
                modes = ("paper", "calibrated") if row else ("calibrated",)
                for mode in modes:
                    specs.append(GateSpec(bias_point, float(tg), target, envelope, theta, mode,
                                          am, fm, beta if beta is not None else 0.0, beta))
    return specs


def spec_shape(spec: GateSpec, pulses_cfg: dict) -> Shape:
    """Envelope shape of a spec with the run's sigma and edge convention."""
    return Shape(spec.tg_ns, spec.Am, spec.fm_MHz, spec.beta_ns,
                 sigma_ns=pulses_cfg["sigma_over_tg"] * spec.tg_ns, edge_offset=pulses_cfg["edge_offset"])


def calibrate_spec(device: Device, spec: GateSpec, pulses_cfg: dict, numerics: dict,
                   xtol: float) -> CalibratedGate:
    """Calibrate one gate on its target transmon, in the frame of its own carrier."""
    levels, dt = numerics["levels"], numerics["dt_ns"]
    op = driven_transmon(device, spec.target, spec.target, levels)
    lambda1 = device.lambdas(spec.target, spec.target, levels)[0]
    return calibrate(op, spec_shape(spec, pulses_cfg), THETAS[spec.theta], lambda1, dt,
                     fix_beta=spec.parameters == "paper", tol=xtol)


def gate_row(spec: GateSpec, gate: CalibratedGate) -> dict:
    """Tidy row of the gates table (amplitudes as Omega / 2pi in MHz)."""
    return {
        "bias_point": spec.bias_point, "tg_ns": spec.tg_ns, "target": spec.target,
        "envelope": spec.envelope, "theta": spec.theta, "parameters": spec.parameters,
        "Am": spec.Am, "fm_MHz": spec.fm_MHz, "sigma_ns": gate.shape.sigma,
        "edge_offset": gate.shape.edge_offset,
        "beta_ns": gate.shape.beta_ns, "beta_paper_ns": spec.beta_paper_ns,
        "A_first_estimate_MHz": gate.first_estimate * MHZ_PER_RAD_NS,
        "A_theta_MHz": gate.amplitude * MHZ_PER_RAD_NS,
        "area_estimate_error": gate.amplitude / gate.first_estimate - 1.0,
        "rotation_angle_rad": gate.rotation_angle, "gate_error": gate.gate_error,
        "internal_leakage": gate.internal_leakage, "virtual_z_rad": gate.virtual_z_rad,
    }


def calibrate_bias_point(device: Device, cfg: dict, log=print) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(gates table, sampled waveforms) of every gate at the device's bias point."""
    rows, waves = [], []
    specs = gate_specs(cfg, device.bias_point)
    for k, spec in enumerate(specs, 1):
        try:
            gate = calibrate_spec(device, spec, cfg["pulses"], cfg["numerics"], cfg["calibration"]["xtol"])
        except CalibrationError as exc:
            raise CalibrationError(f"{device.source}: bias point {spec.bias_point}, {spec.target} {spec.envelope} "
                                   f"{spec.theta} at t_g = {spec.tg_ns:g} ns ({spec.parameters}, beta {spec.beta_ns:g} ns):"
                                   f" {exc}") from None
        row = gate_row(spec, gate)
        rows.append(row)
        log(f"[{k}/{len(specs)}] {spec.target} {spec.envelope} {spec.theta} tg={spec.tg_ns:g} ns "
            f"{spec.parameters}: beta={row['beta_ns']:.4f} ns, error={row['gate_error']:.2e}, "
            f"leakage={row['internal_leakage']:.2e}")
        wave = sampled_waveform(gate.shape, gate.amplitude, cfg["pulses"]["sample_rate_GSps"])
        for key in ("bias_point", "tg_ns", "target", "envelope", "theta", "parameters"):
            wave.insert(0, key, row[key])
        waves.append(wave)
    key_cols = ["bias_point", "tg_ns", "target", "envelope", "theta", "parameters"]
    waves_frame = pd.concat(waves, ignore_index=True)
    return pd.DataFrame(rows), waves_frame[key_cols + ["t_ns", "I_MHz", "Q_MHz"]]


def gate_from_row(row: pd.Series | dict) -> tuple[Shape, float]:
    """(shape, amplitude in rad/ns) of a row of the gates table."""
    shape = Shape(float(row["tg_ns"]), float(row["Am"]), float(row["fm_MHz"]), float(row["beta_ns"]),
                  sigma_ns=float(row["sigma_ns"]), edge_offset=bool(row.get("edge_offset", False)))
    return shape, float(row["A_theta_MHz"]) / MHZ_PER_RAD_NS


def select_gate(table: pd.DataFrame, **keys) -> pd.Series:
    """The single row of a gates table matching ``keys`` (e.g. target='qa', theta='pi')."""
    mask = np.ones(len(table), dtype=bool)
    for key, value in keys.items():
        mask &= (table[key] == value).to_numpy()
    rows = table[mask]
    if len(rows) != 1:
        raise KeyError(f"{len(rows)} gates match {keys}")
    return rows.iloc[0]


def row_superops(system: OpenSystem, row, cache_dir=None) -> GateSuperops:
    """Superoperators of a row of the gates table (its carrier is its target's f01)."""
    shape, amplitude = gate_from_row(row)
    return gate_superops(system, shape, amplitude, str(row["target"]), cache_dir)


def optimised_gates(optima: pd.DataFrame, bias_point: int, tg_ns: float, sigma_over_tg: float,
                    edge_offset: bool) -> dict[str, tuple[Shape, float]]:
    """theta -> (shape, amplitude rad/ns) of the optimised Wah-Wah pulses of an optima table.

    Columns used: bias_point, tg_ns, theta, Am_opt, fm_MHz_opt, beta_ns_opt, A_theta_MHz_opt.
    """
    sel = optima[(optima.bias_point == bias_point) & np.isclose(optima.tg_ns, tg_ns)]
    out = {}
    for _, r in sel.iterrows():
        shape = Shape(float(tg_ns), float(r.Am_opt), float(r.fm_MHz_opt), float(r.beta_ns_opt),
                      sigma_ns=sigma_over_tg * tg_ns, edge_offset=edge_offset)
        out[str(r.theta)] = (shape, float(r.A_theta_MHz_opt) / MHZ_PER_RAD_NS)
    return out


# Per-step cost of an RB operating point: Q_a gate error plus the Q_b leakage of one pulse
# (the landscape's max_phi P2b after n_pulses pulses, divided by n_pulses).
OPERATING_CANDIDATES = ("opt", "local")


def rb_operating_points(optima: pd.DataFrame, n_pulses: int) -> pd.DataFrame:
    """Per optima row and candidate (``opt``: least P2b under the gate-error cap, ``local``: the
    valley bottom without the cap): its per-step cost, and ``selected`` for the cheapest one."""
    rows = []
    for _, r in optima.iterrows():
        costs = {c: float(r[f"gate_error_{c}"]) + float(r[f"max_P2b_{c}"]) / n_pulses for c in OPERATING_CANDIDATES}
        best = min(costs, key=costs.get)
        for c in OPERATING_CANDIDATES:
            rows.append({"bias_point": r.bias_point, "tg_ns": r.tg_ns, "theta": r.theta, "candidate": c,
                         "Am": r[f"Am_{c}"], "fm_MHz": r[f"fm_MHz_{c}"], "beta_ns": r[f"beta_ns_{c}"],
                         "gate_error": r[f"gate_error_{c}"], "max_P2b": r[f"max_P2b_{c}"],
                         "cost_per_pulse": costs[c], "selected": c == best})
    return pd.DataFrame(rows)


@dataclass(frozen=True)
class Pulse:
    """One pulse of an RB gate set: its carrier, kind and (shape, amplitude in rad/ns)."""

    carrier: str
    envelope: str
    parameters: str
    theta: str
    shape: Shape
    amplitude: float


def rb_pulses(device: Device, gates: pd.DataFrame, points: pd.DataFrame, tg_ns: float, drag_parameters: str,
              wahwah_parameters: list[str], cfg: dict) -> list[Pulse]:
    """The pulses RB uses at ``tg_ns``: Q_a and Q_b DRAG (gates-table rows of ``drag_parameters``), Q_a
    Wah-Wah from Table S3 (``paper``) and at the selected operating point (``optimised``; A_theta
    calibrated there with beta fixed, as the gate stage does)."""
    out = []
    for target in ("qa", "qb"):
        for theta in THETAS:
            row = select_gate(gates, tg_ns=tg_ns, target=target, envelope="drag", theta=theta,
                              parameters=drag_parameters)
            out.append(Pulse(target, "drag", drag_parameters, theta, *gate_from_row(row)))
    for params in wahwah_parameters:
        for theta in THETAS:
            if params == "paper":
                row = select_gate(gates, tg_ns=tg_ns, target="qa", envelope="wahwah", theta=theta, parameters="paper")
                out.append(Pulse("qa", "wahwah", "paper", theta, *gate_from_row(row)))
                continue
            sel = points[np.isclose(points.tg_ns, tg_ns) & (points.theta == theta) & points.selected].iloc[0]
            spec = GateSpec(device.bias_point, float(tg_ns), "qa", "wahwah", theta, "paper", float(sel.Am),
                            float(sel.fm_MHz), float(sel.beta_ns), float(sel.beta_ns))
            gate = calibrate_spec(device, spec, cfg["pulses"], cfg["numerics"], cfg["calibration"]["xtol"])
            out.append(Pulse("qa", "wahwah", "optimised", theta, gate.shape, gate.amplitude))
    return out
