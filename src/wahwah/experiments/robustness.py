"""Robustness of the Q_a pulse families to device errors, and what an AWG's playback costs them.

Every family's operating point (:data:`FAMILIES`) at each (t_g, theta) is probed as the
landscapes probe it (``n_pulses`` Q_a pulses with phases phi, 2 phi, ... on Q_b, which starts
in (|0> + i|1>)/sqrt 2; max over phi of the final P2b) and by its gate error up to a
virtual Z (:func:`wahwah.control.gates.gate_errors`). A pulse occupies a slot of
t_g + t_b (the analytic pulse is zero in the buffer; a filtered one rings into it), and the
train is back-to-back slots, so the AWG's tail is played where the hardware plays it (the
tail past the slot is dropped).

Perturbations, none of them re-calibrated:

* delta error: Q_b's f12 moved by ``delta_error_MHz`` (level l by l(l-1)/2 times it, as the
  ``delta_offset_MHz`` parameter of :mod:`wahwah.physics.parameters` moves it); Q_a's gate is
  untouched (no coupling), so its gate error is the nominal one;
* amplitude error: A_theta scaled by 1 +- ``amplitude_error`` (both transmons see it);
* Q_b frequency noise: the quasi-static ensemble of Q_b (Table S2's sigma, the Gauss-Hermite
  members of the open system), member m shifting level l by l * delta_omega_m; the
  ensemble-weighted P2b(phi), then its max over phi;
* width: the delta-error range around 0 (MHz) over which max_phi P2b <= ``max_P2b``.

AWG: :mod:`wahwah.physics.awg` (clock, low-pass, DAC bits). The drive phases phi are frame
updates (virtual, in the AWG's upconversion), so the phase-0 waveform is what is quantised.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

import numpy as np
import pandas as pd

from wahwah.control.gates import gate_errors
from wahwah.control.landscape import Panel, make_panel, train_leakage
from wahwah.physics.awg import AWG, node_envelopes
from wahwah.physics.batched import fast_propagators
from wahwah.physics.device import Device
from wahwah.physics.engine import open_system
from wahwah.physics.model import f12_shift, frame_shifted
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples, Shape

ROW_FIELDS = ("family", "theta", "tg_ns", "group", "case", "value", "unit", "max_P2b", "gate_error",
              "delta_low_MHz", "delta_high_MHz")
SCAN_FIELDS = ("family", "theta", "tg_ns", "delta_error_MHz", "max_P2b")
BISECTIONS = 12  # halvings of a grid step locating a width's edge


def _one_row(table: pd.DataFrame, where: dict, what: str) -> pd.Series:
    mask = np.ones(len(table), bool)
    for key, value in where.items():
        column = table[key]
        mask &= np.isclose(column, value) if isinstance(value, float) else (column == value).to_numpy()
    rows = table[mask]
    if len(rows) != 1:
        raise ValueError(f"{what}: {len(rows)} rows match {where}; expected one")
    return rows.iloc[0]


def _drag(table: pd.DataFrame, bias: int, tg_ns: float, theta: str, pulses: dict) -> tuple[Shape, float]:
    r = _one_row(table, {"bias_point": bias, "tg_ns": tg_ns, "theta": theta, "target": "qa", "envelope": "drag",
                         "parameters": "calibrated"}, "gates table (DRAG)")
    return (Shape(tg_ns, 0.0, 0.0, float(r["beta_ns"]), sigma_ns=float(r["sigma_ns"]),
                  edge_offset=bool(r["edge_offset"])), float(r["A_theta_MHz"]) / MHZ_PER_RAD_NS)


def _wahwah(table: pd.DataFrame, bias: int, tg_ns: float, theta: str, pulses: dict) -> tuple[Shape, float]:
    r = _one_row(table, {"bias_point": bias, "tg_ns": tg_ns, "theta": theta}, "Wah-Wah optima table")
    return (Shape(tg_ns, float(r["Am_opt"]), float(r["fm_MHz_opt"]), float(r["beta_ns_opt"]),
                  sigma_ns=pulses["sigma_over_tg"] * tg_ns, edge_offset=pulses["edge_offset"]),
            float(r["A_theta_MHz_opt"]) / MHZ_PER_RAD_NS)


def _optimal(table: pd.DataFrame, bias: int, tg_ns: float, theta: str, pulses: dict) -> tuple[HeldSamples, float]:
    """The exported samples (I_MHz, Q_MHz of one pulse, in time order) held at ``pulses.sample_rate_GSps``."""
    mask = ((table["bias_point"] == bias) & np.isclose(table["tg_ns"], tg_ns) & (table["theta"] == theta)
            & (table["envelope"] == "optimal")).to_numpy()
    if not mask.any():
        raise ValueError(f"optimal waveforms: no samples of bias point {bias}, t_g = {tg_ns:g} ns, {theta}")
    return HeldSamples.from_waveform(table[mask].sort_values("t_ns"), pulses["sample_rate_GSps"]), 1.0


@dataclass(frozen=True)
class Family:
    """A pulse family: its label, the input table it reads, and its operating point from that table.

    ``pulse(table, bias_point, tg_ns, theta, pulses)`` returns (Shape, A_theta in rad/ns);
    ``pulses`` is the config's ``pulses`` section; the Shape may be any pulse with ``tg_ns`` and
    ``unit_envelopes`` (the optimal family's :class:`~wahwah.physics.pulses.HeldSamples`, amplitude 1).
    """

    label: str
    table: str
    pulse: Callable[[pd.DataFrame, int, float, str, dict], tuple[Shape, float]]


# One entry per family; a new family adds its entry and its table (an input of the rule, by that name).
FAMILIES: dict[str, Family] = {
    "drag": Family("DRAG", "gates", _drag),  # results/gates/bias<b>.csv, A and beta calibrated
    "wahwah": Family("Wah-Wah", "optima", _wahwah),  # results/tables/wahwah_optima.csv, the *_opt columns
    "optimal": Family("optimal", "optimal_waveforms", _optimal),  # results/waveforms/optimal_bias<b>.csv, as played
}


def defined(shape, amplitude: float) -> bool:
    """Whether a family's operating point is defined (no NaN in its table): its envelope is finite."""
    return bool(np.all(np.isfinite(amplitude * np.asarray(shape.unit_envelopes(np.linspace(0, shape.tg_ns, 9))))))


def slot_panel(panel: Panel) -> Panel:
    """The panel whose pulses fill slots of t_g + t_b (buffer 0 between slots)."""
    return replace(panel, buffer_ns=0.0)


def slot_envelopes(panel: Panel, shape: Shape, amplitude: float, awg: AWG | None):
    """(Omega_I, Omega_Q) (1, 2, n) on the Magnus nodes of the slot, and h (ns)."""
    oi, oq, h = node_envelopes(shape, amplitude, awg, panel.tg_ns + panel.buffer_ns, panel.dt_ns)
    return oi[None], oq[None], h


def gate_error(panel: Panel, envelopes) -> float:
    """Gate error (up to a virtual Z) of the slot's Q_a propagator."""
    oi, oq, h = envelopes
    return float(gate_errors(fast_propagators(panel.op_a, oi, oq, h, qubit_block=True), panel.theta)[0])


def train_P2b(panel: Panel, envelopes, shift: np.ndarray | None = None) -> np.ndarray:
    """Final P2b per phase (n_phases,) of the slot train, Q_b's levels moved by ``shift`` (rad/ns)."""
    oi, oq, h = envelopes
    slot = slot_panel(panel)
    if shift is not None:
        slot = replace(slot, op_b=frame_shifted(slot.op_b, shift))
    return train_leakage(slot, fast_propagators(slot.op_b, oi, oq, h))[0]


def max_P2b(panel: Panel, envelopes, f12_offset_MHz: float = 0.0) -> float:
    """max over phi of P2b with Q_b's f12 moved by ``f12_offset_MHz``."""
    return float(train_P2b(panel, envelopes, f12_shift(panel.op_b.levels, f12_offset_MHz)).max())


def noisy_max_P2b(panel: Panel, envelopes, detunings: np.ndarray, weights: np.ndarray) -> float:
    """max over phi of the ensemble-averaged P2b(phi), member m moving Q_b's level l by l * detunings[m]."""
    levels = np.arange(panel.op_b.levels)
    p2 = sum(w * train_P2b(panel, envelopes, levels * d) for d, w in zip(detunings, weights))
    return float(np.max(p2))


def width(p2b: Callable[[float], float], threshold: float, max_MHz: float, step_MHz: float):
    """(low, high) MHz: the delta-error range around 0 with p2b(offset) <= threshold, and the scan (offsets, P2b).

    Scanned from 0 outward in steps of ``step_MHz`` up to +-``max_MHz``; each edge is bisected
    between the last pass and the first fail (an edge not reached is +-max_MHz). NaN where
    the nominal pulse fails.
    """
    k = int(np.floor(max_MHz / step_MHz + 1e-9))
    offsets = step_MHz * np.arange(-k, k + 1)
    values = np.array([p2b(float(x)) for x in offsets])
    if values[k] > threshold:
        return (np.nan, np.nan), (offsets, values)
    edges = []
    for direction in (-1, 1):
        j = k
        while 0 <= j + direction <= 2 * k and values[j + direction] <= threshold:
            j += direction
        if j in (0, 2 * k):
            edges.append(float(offsets[j]))
            continue
        good, bad = float(offsets[j]), float(offsets[j + direction])
        for _ in range(BISECTIONS):
            mid = 0.5 * (good + bad)
            good, bad = (mid, bad) if p2b(mid) <= threshold else (good, mid)
        edges.append(good)
    return tuple(edges), (offsets, values)


def qb_noise_members(device: Device, numerics: dict, decoherence: dict) -> tuple[np.ndarray, np.ndarray]:
    """Q_b's quasi-static ensemble (detunings rad/ns, weights) of the open system (Table S2's sigma)."""
    system = open_system(device, numerics["levels"], numerics["dt_ns"], decoherence["t_max_us"],
                         decoherence["quadrature_tol"])
    return system.detunings["qb"], system.weights["qb"]


def awg_cases(settings: dict, sample_rate_GSps: float) -> dict[str, tuple[AWG | None, float | None, str]]:
    """Name -> (AWG or None for the analytic pulse, value, unit) of each AWG case of ``settings['awg']``."""
    awg = settings["awg"]
    rate = awg["sample_rate_GSps"] or sample_rate_GSps
    base = AWG(rate, awg["filter"], full_scale_MHz=awg["full_scale_MHz"])
    cases = {"analytic": (None, np.nan, ""), "zoh": (base, rate, "GS/s"),
             "lowpass": (replace(base, bandwidth_MHz=awg["bandwidth_MHz"]), awg["bandwidth_MHz"], "MHz")}
    cases.update({f"bits{b}": (replace(base, bits=b), b, "bits") for b in awg["bits"]})
    cases["all"] = (replace(base, bandwidth_MHz=awg["bandwidth_MHz"], bits=min(awg["bits"])), min(awg["bits"]), "bits")
    return cases


def robustness(device: Device, tables: dict[str, pd.DataFrame], settings: dict, gate_times_ns, pulses: dict,
               numerics: dict, probe: dict, decoherence: dict, log=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(rows of :data:`ROW_FIELDS`, delta-error scans of :data:`SCAN_FIELDS`) of every family, t_g and theta.

    ``settings``: the config's ``beyond`` section; ``tables``: each family's table by name;
    ``probe``: the landscape's probe settings; ``decoherence``: its section (Q_b's ensemble).
    """
    detunings, weights = qb_noise_members(device, numerics, decoherence)
    sigma_MHz = float(np.sqrt(np.sum(weights * detunings**2))) * MHZ_PER_RAD_NS
    cases = awg_cases(settings, pulses["sample_rate_GSps"])
    d, a = settings["delta_error_MHz"], settings["amplitude_error"]
    rows, scans = [], []
    for name in settings["families"]:
        family = FAMILIES[name]
        for tg in gate_times_ns:
            for theta in settings["thetas"]:
                panel = make_panel(device, float(tg), theta, pulses, numerics, probe)
                shape, amp = family.pulse(tables[family.table], settings["bias_point"], float(tg), theta, pulses)
                if not defined(shape, amp):
                    if log:
                        log(f"{family.label} t_g = {tg:g} ns {theta}: no operating point (NaN in its table), skipped")
                    continue
                keys = {"family": name, "theta": theta, "tg_ns": float(tg)}

                def row(group, case, value, unit, p2b, error, low=np.nan, high=np.nan):
                    rows.append({**keys, "group": group, "case": case, "value": value, "unit": unit,
                                 "max_P2b": p2b, "gate_error": error, "delta_low_MHz": low, "delta_high_MHz": high})

                env = slot_envelopes(panel, shape, amp, None)
                nominal_error = gate_error(panel, env)
                row("perturbation", "nominal", 0.0, "", max_P2b(panel, env), nominal_error)
                for sign in (-1, 1):
                    row("perturbation", "delta", sign * d, "MHz", max_P2b(panel, env, sign * d), nominal_error)
                for sign in (-1, 1):
                    scaled = slot_envelopes(panel, shape, amp * (1 + sign * a), None)
                    row("perturbation", "amplitude", sign * a, "1", max_P2b(panel, scaled), gate_error(panel, scaled))
                row("perturbation", "qb_noise", sigma_MHz, "MHz", noisy_max_P2b(panel, env, detunings, weights),
                    nominal_error)
                (low, high), (offsets, values) = width(lambda x: max_P2b(panel, env, x), settings["max_P2b"],
                                                       settings["width"]["max_MHz"], settings["width"]["step_MHz"])
                row("width", "width", high - low, "MHz", np.nan, np.nan, low, high)
                scans += [{**keys, "delta_error_MHz": float(x), "max_P2b": float(v)} for x, v in zip(offsets, values)]
                for case, (awg, value, unit) in cases.items():
                    played = slot_envelopes(panel, shape, amp, awg)
                    row("awg", case, value, unit, max_P2b(panel, played), gate_error(panel, played))
                if log:
                    done = [r for r in rows if r["family"] == name and r["tg_ns"] == float(tg) and r["theta"] == theta]
                    log(f"{family.label} t_g = {tg:g} ns {theta}: nominal P2b {done[0]['max_P2b']:.3g}, gate error "
                        f"{done[0]['gate_error']:.3g}, width [{low:+.2f}, {high:+.2f}] MHz, ZOH P2b "
                        f"{next(r['max_P2b'] for r in done if r['case'] == 'zoh'):.3g}")
    return pd.DataFrame(rows, columns=ROW_FIELDS), pd.DataFrame(scans, columns=SCAN_FIELDS)


OPTIMAL_FIELDS = ("bias_point", "tg_ns", "theta", "max_P2b", "phase_of_max_rad", "gate_error", "peak_MHz",
                  "objective", "basis", "max_amplitude_MHz", "sample_rate_GSps", "parameters")


def optimal_pulses(device: Device, tables: dict[str, pd.DataFrame], bias_point: int, gate_times_ns, thetas,
                   optimal: dict, pulses: dict, numerics: dict, probe: dict,
                   log=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(rows of :data:`OPTIMAL_FIELDS`, their samples in the ``results/waveforms/`` columns) of the optimal pulse
    at each t_g and theta, seeded from the DRAG and Wah-Wah operating points (``tables`` by name, as
    :data:`FAMILIES` reads them); every number is computed from the exported samples as played. The basis is
    clipped to the pulse's samples (:func:`wahwah.control.speed_settings.optimal_basis`)."""
    from wahwah.control.optimal import optimise, peak_MHz, quality, waveform_table
    from wahwah.control.speed_settings import optimal_basis

    rate = pulses["sample_rate_GSps"]
    rows, waves = [], []
    for tg in gate_times_ns:
        for theta in thetas:
            panel = make_panel(device, float(tg), theta, pulses, numerics, probe)
            seeds = {FAMILIES[f].label: FAMILIES[f].pulse(tables[FAMILIES[f].table], bias_point, float(tg), theta,
                                                          pulses) for f in ("drag", "wahwah")}
            seeds = {k: v for k, v in seeds.items() if defined(*v)}
            settings = optimal_basis(optimal, float(tg), rate)
            best = optimise(panel, settings, seeds, rate)
            wave = waveform_table(best, bias_point, float(tg), theta)
            q = quality(panel, HeldSamples.from_waveform(wave, rate), 1.0, rate)
            rows.append({"bias_point": bias_point, "tg_ns": float(tg), "theta": theta, **q, "peak_MHz": peak_MHz(wave),
                         "objective": best.objective, "basis": settings["basis"],
                         "max_amplitude_MHz": optimal["max_amplitude_MHz"], "sample_rate_GSps": rate,
                         "parameters": wave["parameters"].iloc[0]})
            waves.append(wave)
            if log:
                log(f"optimal t_g = {tg:g} ns {theta}: max P2b {q['max_P2b']:.3g}, gate error {q['gate_error']:.3g}, "
                    f"peak {rows[-1]['peak_MHz']:.1f} MHz (starts: {', '.join(seeds)})")
    return pd.DataFrame(rows, columns=OPTIMAL_FIELDS), pd.concat(waves, ignore_index=True)
