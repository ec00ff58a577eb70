"""How the training observables and the held-out RB move with the drive line's bandwidth (issue 20 §2).

At one parameter set (the calibrated posterior mean) the device's ``extensions.line_bandwidth_MHz`` is set to
each bandwidth (first-order low-pass of the AWG's held 1.2 GS/s samples, :mod:`wahwah.physics.awg`) and every
observable is simulated again: each pulse is re-calibrated as the experiment would (A_theta, and beta where the
observable calibrates it) on the distorted pulse, and the training observables and the held-out RB/QPT see the
same pulses (:class:`wahwah.physics.model.DrivenTransmon` carries the line). Nothing is fitted; no held-out
number enters a choice. Row ``bandwidth_MHz`` NaN: no line (the supplement's model).
Units: populations 1, phases deg, beta ns, EPS 1, amplitudes MHz (Omega / 2pi).
"""

from __future__ import annotations

import copy

import numpy as np

from wahwah.analysis.inference import Problem
from wahwah.analysis.inference_loo import chi2, group_of
from wahwah.analysis.predictions import eps_rows, held_out_models, held_out_values, qpt_rows
from wahwah.control.gateset import gate_from_row
from wahwah.experiments import bus
from wahwah.experiments.predictive import Reduced, gate_set, member_system, simulate_member
from wahwah.physics.device import resolve
from wahwah.physics.model import driven_transmon
from wahwah.physics.parameters import with_parameters
from wahwah.physics.propagate import pulse_propagator


def with_line(raw: dict, bandwidth_MHz: float | None) -> dict:
    """A copy of the device mapping ``raw`` with the line's bandwidth set (None: no line distortion)."""
    out = copy.deepcopy(raw)
    ext = out.setdefault("extensions", {})
    ext.pop("line_bandwidth_MHz", None)
    if bandwidth_MHz is not None:
        ext["line_bandwidth_MHz"] = float(bandwidth_MHz)
    return out


def training_row(problem: Problem, raw: dict, theta: dict[str, float]) -> dict[str, float]:
    """Every training observable of ``raw`` at ``theta``, the chi2 of each group and in all, Q_b's phase ratio
    (pi / pi/2 Wah-Wah) and Q_b's 1 -> 2 probability per Q_a DRAG pulse of Fig. 2 (Table S3's beta)."""
    from dataclasses import replace

    values = replace(problem, raw=raw).predict(theta)
    out = {n: values[n] for n in problem.observations}
    groups: dict[str, list] = {}
    for n in problem.observations:
        groups.setdefault(group_of(n), []).append(n)
    out.update({f"chi2_{g}": chi2(problem, values, names) for g, names in groups.items()})
    out["chi2_total"] = chi2(problem, values, problem.observations)
    out["phase_ratio_qb"] = values["phase_qb_wahwah_pi_deg"] / values["phase_qb_wahwah_pi2_deg"]
    device = resolve(with_parameters(raw, theta), problem.setup.strobe["bias_point"])
    out.update({k[: -len("_product")]: v for k, v in bus.qb_leakage_per_qa_pulse(problem.setup, device).items()
                if k.endswith("_product")})
    return out


def held_out_row(raw: dict, theta: dict[str, float], cfg: dict, settings: dict, reduced: Reduced,
                 cache_dir=None) -> dict[str, float]:
    """The held-out numbers (:func:`wahwah.analysis.predictions.held_out_values`) of ``raw`` at ``theta`` at the
    ``reduced`` counts, and each RB gate's A_theta, beta and (Q_a pulses) Q_b's 1 -> 2 probability per pulse."""
    device, system = member_system(raw, theta, cfg, settings)
    tg = float(cfg["inference"]["predictive"]["tg_ns"])
    table = gate_set(device, cfg, tg)
    out = simulate_member(system, table, reduced, cache_dir)
    row = held_out_values(eps_rows(out["decays"], held_out_models), qpt_rows(out["t_idle_ns"], out["qpt"]),
                          cfg["rb"]["extrapolation_points"])
    levels, dt = cfg["numerics"]["levels"], cfg["numerics"]["dt_ns"]
    spectator = driven_transmon(device, "qb", "qa", levels)
    for r in table.to_dict("records"):
        tag = f"{r['carrier']}_{r['envelope']}_{'pi' if r['theta'] == 'pi' else 'pi2'}"
        row[f"gate_{tag}_A_MHz"], row[f"gate_{tag}_beta_ns"] = r["A_theta_MHz"], r["beta_ns"]
        if r["carrier"] == "qa":
            shape, amp = gate_from_row(r)
            row[f"gate_{tag}_qb_leak_per_pulse"] = float(abs(pulse_propagator(spectator, shape, amp, dt)[2, 1]) ** 2)
    return row


def sensitivity_rows(problem: Problem, theta: dict[str, float], bandwidths_MHz, held_out=None) -> list[dict]:
    """One row per bandwidth (None first: no line): :func:`training_row`, and ``held_out(raw)``'s values."""
    rows = []
    for bw in [None] + [float(b) for b in bandwidths_MHz]:
        raw = with_line(problem.raw, bw)
        row = {"bandwidth_MHz": np.nan if bw is None else bw, **training_row(problem, raw, theta)}
        if held_out is not None:
            row.update(held_out(raw))
        rows.append(row)
    return rows
