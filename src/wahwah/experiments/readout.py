"""Readout experiments on the simulated device: beta calibration, pre-rotations and the pulse tune-up.

Each transmon runs alone on the open-system engine (``Batch``, its qubit frame; the
transmons share no coupling): pulses of its 0-1 carrier ``k`` and 1-2 carrier ``k12``, each
followed by ``buffer_ns``; an identity is an idle of t_g. After a pulse of carrier c the
later pulses of c get phase + virtual_z (the gate's own Rz, as in the RB stage). The final
populations go through a :class:`~wahwah.physics.readout.ReadoutModel`.

* beta calibration (supplement, "Measurement model"): prepare |0> (nothing), |1>
  (Rx01(pi)) and |2> (Rx12(pi) Rx01(pi)), read each out with ``shots`` shots; the mean
  voltages are beta_cal (the preparation errors, T1 during the pulses included, go into it).
* pre-rotations I, Rx01(pi), Rx12(pi) before readout (the 7-equation extraction).
* tune-up ("Pulse tuning"): 21 pairs from {I, Rx(pi/2), Ry(pi/2), Rx(pi), Ry(pi)} on |0>
  (0-1), or after Rx01(pi) with the 1-2 set (1-2), ordered so the ideal Bloch vector sits at
  the north pole (5 pairs), the equator (12) and the south pole (4): a three-level staircase.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from wahwah.control.gateset import gate_from_row, select_gate
from wahwah.physics.device import carrier_12
from wahwah.physics.engine import Batch, GateSuperops, OpenSystem, gate_superops
from wahwah.physics.pulses import Shape
from wahwah.physics.readout import (LEVELS, ReadoutModel, dispersive_shifts, fold_levels, readout_model,
                                   resonator_of)

TRANSITIONS = ("01", "12")
THETAS = ("pi", "pi/2")
TRANSITION_LABELS = {"01": "0-1", "12": "1-2"}  # in tables (a CSV reader would take "01" for the number 1)
AXES = {"x": 0.0, "y": np.pi / 2}  # drive phase of an x / y rotation

# An operation: None (identity, an idle of t_g) or (transition, theta, axis).
PREPARATIONS = {0: [], 1: [("01", "pi", "x")], 2: [("01", "pi", "x"), ("12", "pi", "x")]}

# Ideal pre-rotations as population maps P' = R P (Rx01(pi) swaps P0, P1; Rx12(pi) swaps P1, P2).
PRE_ROTATIONS = {"I": np.eye(LEVELS), "X01": np.eye(LEVELS)[[1, 0, 2]], "X12": np.eye(LEVELS)[[0, 2, 1]]}
PRE_ROTATION_OPS = {"I": [], "X01": [("01", "pi", "x")], "X12": [("12", "pi", "x")]}

# The 21 pairs (first, second): capitals pi, lower case pi/2 (Reed, PhD thesis 2013).
_SYMBOL = {"I": None, "X": ("pi", "x"), "Y": ("pi", "y"), "x": ("pi/2", "x"), "y": ("pi/2", "y")}
TUNEUP_PAIRS = (["II", "XX", "YY", "XY", "YX"]
                + ["xI", "yI", "xy", "yx", "xY", "yX", "Xy", "Yx", "xX", "Xx", "yY", "Yy"]
                + ["XI", "YI", "xx", "yy"])
TUNEUP_IDEAL = np.array([0.0] * 5 + [0.5] * 12 + [1.0] * 4)  # ideal upper-level population of the pair


def pulse_name(symbol: str, transition: str) -> str:
    """``'x'`` -> ``'X90'``, ``'Y'`` -> ``'Y180'``, ``'I'`` -> ``'I'``; 1-2 names end in ``_12``."""
    if symbol == "I":
        return "I"
    name = f"{symbol.upper()}{'180' if symbol.isupper() else '90'}"
    return name if transition == "01" else f"{name}_12"


def tuneup_sequences(transition: str) -> list[list]:
    """The 21 operation lists of the tune-up of ``transition`` ('01' or '12', the latter after Rx01(pi))."""
    if transition not in TRANSITIONS:
        raise ValueError(f"transition must be one of {TRANSITIONS}")
    pre = [("01", "pi", "x")] if transition == "12" else []
    out = []
    for pair in TUNEUP_PAIRS:
        ops = [None if _SYMBOL[s] is None else (transition, *_SYMBOL[s]) for s in pair]
        out.append(pre + ops)
    return out


@dataclass(frozen=True)
class PulseSpec:
    """One pulse: envelope shape, amplitude (rad/ns), carrier, and its virtual Z (rad)."""

    shape: Shape
    amplitude: float
    carrier: str
    virtual_z_rad: float = 0.0


def pulse_specs(gates: pd.DataFrame, pulses12: pd.DataFrame, transmon: str, tg_ns: float,
                parameters: str = "calibrated") -> dict:
    """(transition, theta) -> PulseSpec of ``transmon``: 0-1 DRAG from the gates table (rows of
    ``parameters``), 1-2 DRAG from the 1-2 pulse table (``pulses12.csv``)."""
    out = {}
    for theta in THETAS:
        row = select_gate(gates, tg_ns=float(tg_ns), target=transmon, envelope="drag", theta=theta,
                          parameters=parameters)
        out[("01", theta)] = PulseSpec(*gate_from_row(row), transmon, float(row["virtual_z_rad"]))
        row = select_gate(pulses12, tg_ns=float(tg_ns), target=transmon, theta=theta)
        out[("12", theta)] = PulseSpec(*gate_from_row(row), str(row["carrier"]), float(row["virtual_z_rad"]))
    if out[("12", "pi")].carrier != carrier_12(transmon):
        raise ValueError(f"1-2 pulses of {transmon} must use carrier {carrier_12(transmon)}")
    return out


def mis_set(specs: dict, transition: str, amplitude_factor: float = 1.0, beta_factor: float = 1.0) -> dict:
    """``specs`` with A_theta and beta of every pulse of ``transition`` scaled (virtual Zs kept: the
    experimenter's frame updates are those of the calibrated pulses)."""
    out = dict(specs)
    for (tr, theta), s in specs.items():
        if tr == transition:
            out[(tr, theta)] = replace(s, shape=s.shape.with_beta(s.shape.beta_ns * beta_factor),
                                       amplitude=s.amplitude * amplitude_factor)
    return out


@dataclass(frozen=True)
class TransmonPulses:
    """Superoperators of one transmon's 0-1 and 1-2 pi and pi/2 pulses, keyed (transition, theta)."""

    transmon: str
    gates: dict
    virtual_z: dict

    @property
    def tg_ns(self) -> float:
        return next(iter(self.gates.values())).tg_ns


def superops_of(system: OpenSystem, transmon: str, specs: dict, cache_dir=None) -> TransmonPulses:
    """Open-system superoperators of ``specs`` (cached in ``cache_dir`` like every gate)."""
    gates = {key: gate_superops(system, s.shape, s.amplitude, s.carrier, cache_dir) for key, s in specs.items()}
    tgs = {g.tg_ns for g in gates.values()}
    if len(tgs) != 1:
        raise ValueError(f"all pulses of a readout experiment share t_g; got {sorted(tgs)}")
    return TransmonPulses(transmon, gates, {key: s.virtual_z_rad for key, s in specs.items()})


def run_sequence(system: OpenSystem, pulses: TransmonPulses, ops: list, buffer_ns: float = 0.0,
                 initial: np.ndarray | None = None) -> np.ndarray:
    """Level populations (d,) of the transmon after ``ops`` (from |0> or the state ``initial``)."""
    k = pulses.transmon
    if initial is None:
        initial = np.zeros(system.levels)
        initial[0] = 1.0
    batch = Batch(system, k, initial, 1)
    frame = {}
    for op in ops:
        if op is None:
            batch.idle(pulses.tg_ns)
        else:
            transition, theta, axis = op
            gate: GateSuperops = pulses.gates[(transition, theta)]
            phase = AXES[axis] + frame.get(gate.carrier, 0.0)
            batch.pulse(gate, np.array([phase]))
            frame[gate.carrier] = frame.get(gate.carrier, 0.0) + pulses.virtual_z[(transition, theta)]
        batch.idle(buffer_ns)
    return batch.populations()[0]


def prepared_populations(system: OpenSystem, pulses: TransmonPulses, buffer_ns: float = 0.0) -> np.ndarray:
    """(3, d) populations after preparing |0>, |1> and |2> (rows)."""
    return np.array([run_sequence(system, pulses, PREPARATIONS[j], buffer_ns) for j in range(LEVELS)])


def calibrate_beta(model: ReadoutModel, prepared: np.ndarray, shots: int | None = None,
                   rng: np.random.Generator | None = None) -> np.ndarray:
    """beta_cal (2, 3): column j the voltages measured after preparing |j> (``prepared`` (3, d)).

    ``shots`` None: the mean voltages (no shot noise); otherwise averaged over ``shots`` shots.
    """
    v = model.mean(prepared) if shots is None else model.sample(prepared, shots, rng)
    return np.asarray(v).T


def prerotated_voltages(model: ReadoutModel, pops: np.ndarray, shots: int | None = None,
                        rng: np.random.Generator | None = None, prerotations=("I", "X01", "X12")) -> np.ndarray:
    """Voltages (..., m, 2) of populations (..., 3) after ideal pre-rotations (``PRE_ROTATIONS`` names)."""
    p = fold_levels(pops)
    rotated = np.stack([p @ PRE_ROTATIONS[name].T for name in prerotations], axis=-2)
    return model.mean(rotated) if shots is None else model.sample(rotated, shots, rng)


def ideal_populations(transition: str) -> np.ndarray:
    """(21, 3) populations of the ideal tune-up: the staircase between |0> and |1> (0-1) or |1> and |2> (1-2)."""
    low = 0 if transition == "01" else 1
    pops = np.zeros((len(TUNEUP_PAIRS), LEVELS))
    pops[:, low] = 1.0 - TUNEUP_IDEAL
    pops[:, low + 1] = TUNEUP_IDEAL
    return pops


def tuneup_variants(fraction: float) -> dict[str, tuple[float, float]]:
    """name -> (A_theta factor, beta factor): calibrated and each of A_theta, beta mis-set by +-fraction."""
    return {"calibrated": (1.0, 1.0), "A_high": (1 + fraction, 1.0), "A_low": (1 - fraction, 1.0),
            "beta_high": (1.0, 1 + fraction), "beta_low": (1.0, 1 - fraction)}


def tuneup(system: OpenSystem, transmon: str, specs: dict, transition: str, model: ReadoutModel, shots: int,
           rng: np.random.Generator, fraction: float, buffer_ns: float = 0.0, cache_dir=None) -> pd.DataFrame:
    """The tune-up of ``transition`` for the calibrated pulses and each mis-set variant, in voltages.

    Tidy rows: variant, factors, index, pair, first, second, ideal (upper-level population),
    P0..P2, and per quadrature the ideal staircase's voltage, the mean voltage (no shot
    noise) and one ``shots``-shot average.
    """
    rows = []
    sequences = tuneup_sequences(transition)
    for variant, (fa, fb) in tuneup_variants(fraction).items():
        pulses = superops_of(system, transmon, mis_set(specs, transition, fa, fb), cache_dir)
        pops = fold_levels(np.array([run_sequence(system, pulses, ops, buffer_ns) for ops in sequences]))
        mean, sampled = model.mean(pops), model.sample(pops, shots, rng)
        ideal = model.mean(ideal_populations(transition))
        for i, pair in enumerate(TUNEUP_PAIRS):
            base = {"transmon": transmon, "transition": TRANSITION_LABELS[transition], "variant": variant, "amplitude_factor": fa,
                    "beta_factor": fb, "index": i, "pair": pair, "first": pulse_name(pair[0], transition),
                    "second": pulse_name(pair[1], transition), "ideal": TUNEUP_IDEAL[i],
                    "P0": pops[i, 0], "P1": pops[i, 1], "P2": pops[i, 2], "shots": shots}
            for q, quad in enumerate(("I", "Q")):
                rows.append({**base, "quadrature": quad, "V_ideal": ideal[i, q], "V_mean": mean[i, q],
                             "V_sampled": sampled[i, q]})
    return pd.DataFrame(rows)


def calibration_rows(system: OpenSystem, raw: dict, specs: dict, transmon: str, shots: int,
                     rng: np.random.Generator, buffer_ns: float = 0.0, cache_dir=None) -> list[dict]:
    """Rows of the readout table for ``transmon``: per quadrature and level the true and calibrated beta.

    ``raw``: the validated device mapping (its ``readout`` blocks); ``specs``: :func:`pulse_specs`.
    """
    device = system.device
    model = readout_model(device, raw, transmon)
    res = resonator_of(raw, transmon, device.bias_point)
    disp = dispersive_shifts(device.transmons[transmon], res)
    prepared = fold_levels(prepared_populations(system, superops_of(system, transmon, specs, cache_dir), buffer_ns))
    beta_cal = calibrate_beta(model, prepared, shots, rng)
    rows = []
    for q, quad in enumerate(("I", "Q")):
        for j in range(LEVELS):
            rows.append({"transmon": transmon, "quadrature": quad, "level": j, "beta_true": model.beta[q, j],
                         "beta_calibrated": beta_cal[q, j], "sigma_shot": model.sigma, "shots": int(shots),
                         "single_shot_fidelity": res.single_shot_fidelity, "bias_point": device.bias_point,
                         "tg_ns": specs[("01", "pi")].shape.tg_ns, "prepared_population": prepared[j, j],
                         "pull_MHz": disp.pulls_MHz[j], "partial_chi_MHz": disp.partial_chi_MHz[j],
                         "g_MHz": disp.g_MHz, "tone_GHz": res.tone_GHz, "kappa_MHz": res.kappa_MHz})
    return rows


def model_from_table(table: pd.DataFrame, transmon: str, column: str = "beta_true") -> ReadoutModel:
    """The readout model of ``transmon`` from the readout table (``beta_true`` or ``beta_calibrated``)."""
    rows = table[table.transmon == transmon]
    beta = np.zeros((2, LEVELS))
    for _, r in rows.iterrows():
        beta[("I", "Q").index(r.quadrature), int(r.level)] = r[column]
    return ReadoutModel(beta, float(rows.sigma_shot.iloc[0]))
