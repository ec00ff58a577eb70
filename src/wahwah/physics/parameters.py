"""Uncertain device parameters that the inference stage fits, as edits of a device mapping.

Each parameter reads its supplement value from a validated device mapping (the prior
centre) and writes a new value into a copy of it, so that a fitted parameter set is an
ordinary device file that every stage can load. Units: couplings relative (lambda of the
drive, Q_a 0-1 of the omega_01^a drive = 1), frequencies in MHz.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Callable

from wahwah.config.configtools import deep_merge
from wahwah.physics.device import derived_couplings, resolve


@dataclass(frozen=True)
class Parameter:
    """One fitted parameter: unit, meaning, and how it reads and edits a device mapping."""

    unit: str
    description: str
    read: Callable[[dict], float]
    write: Callable[[dict, float], None]
    lower: float = float("-inf")  # physical bound (a coupling is positive)


def _coupling(drive: str, transmon: str, index: int) -> tuple[Callable, Callable]:
    """(read, write) of lambda_{index+1} of ``drive`` on ``transmon`` (a listed coupling)."""

    def read(raw: dict) -> float:
        return float(_couplings(raw, drive)[transmon][index])

    def write(raw: dict, value: float) -> None:
        table = _couplings(raw, drive)
        row = list(table[transmon])
        row[index] = float(value)
        table[transmon] = row
        raw["drives"][drive]["couplings"] = table

    return read, write


def _couplings(raw: dict, drive: str) -> dict:
    """The coupling table of ``drive``; a drive without one gets its Rabi-derived table materialised."""
    table = raw["drives"][drive].get("couplings")
    if table:
        return {k: list(v) for k, v in table.items()}
    device = resolve(raw, int(next(iter(raw["bias_points"]))))
    return {k: list(v) for k, v in derived_couplings(device.transmons).items()}


def _scaled_coupling(drive: str, transmon: str) -> tuple[Callable, Callable]:
    """(read, write) of lambda_1 of ``drive`` on ``transmon``, lambda_2 / lambda_1 kept (the virtual-Z fit)."""

    def read(raw: dict) -> float:
        return float(_couplings(raw, drive)[transmon][0])

    def write(raw: dict, value: float) -> None:
        table = _couplings(raw, drive)
        old = table[transmon]
        table[transmon] = [float(value) * x / old[0] for x in old]
        raw["drives"][drive]["couplings"] = table

    return read, write


def _f12_offset(transmon: str) -> tuple[Callable, Callable]:
    """(read, write) of an offset (MHz) of ``transmon``'s f12 at every bias point, f01 kept (moves delta).

    The offset is relative to the mapping it is written into: it reads as 0 on any mapping.
    """

    def read(raw: dict) -> float:
        return 0.0

    def write(raw: dict, value: float) -> None:
        for per in raw["bias_points"].values():
            merged = deep_merge(raw["transmons"][transmon], per.get(transmon, {}))
            per.setdefault(transmon, {})["anharmonicity_MHz"] = float(merged["anharmonicity_MHz"]) + float(value)

    return read, write


def _extension(key: str) -> tuple[Callable, Callable]:
    """(read, write) of the device's ``extensions.<key>`` (absent: the schema's default, 0)."""

    def read(raw: dict) -> float:
        return float(raw.get("extensions", {}).get(key, 0.0))

    def write(raw: dict, value: float) -> None:
        raw.setdefault("extensions", {})[key] = float(value)

    return read, write


def _log_line_bandwidth() -> tuple[Callable, Callable]:
    """(read, write) of log10 of the device's ``extensions.line_bandwidth_MHz`` (absent: no line, +inf)."""

    def read(raw: dict) -> float:
        bandwidth = raw.get("extensions", {}).get("line_bandwidth_MHz")
        return float("inf") if bandwidth is None else math.log10(float(bandwidth))

    def write(raw: dict, value: float) -> None:
        raw.setdefault("extensions", {})["line_bandwidth_MHz"] = float(10.0 ** value)

    return read, write


PARAMETERS: dict[str, Parameter] = {
    "lambda1_b": Parameter("1", "coupling of the omega_01^a drive to Q_b's 0-1 transition (supplement: 0.5)",
                           *_coupling("qa", "qb", 0), lower=0.0),
    "lambda2_b": Parameter("1", "coupling of the omega_01^a drive to Q_b's 1-2 transition (supplement: 1.2)",
                           *_coupling("qa", "qb", 1), lower=0.0),
    "lambda2_a": Parameter("1", "coupling of the omega_01^a drive to Q_a's 1-2 transition (supplement: 2.4)",
                           *_coupling("qa", "qa", 1), lower=0.0),
    "lambda1_qb_drive_on_qa": Parameter(
        "1", "coupling of the omega_01^b drive to Q_a's 0-1 transition, lambda_2/lambda_1 kept (Rabi-derived: 1.0)",
        *_scaled_coupling("qb", "qa"), lower=0.0),
    "lambda2_qb_drive_on_qb": Parameter(
        "1", "coupling of the omega_01^b drive to Q_b's 1-2 transition (Rabi-derived: 1.25; sets Q_b's DRAG beta)",
        *_coupling("qb", "qb", 1), lower=0.0),
    "delta_offset_MHz": Parameter("MHz", "offset of Q_b's f12 at every bias point, f01 kept: delta moves by it",
                                  *_f12_offset("qb")),
    "bus_coupling_MHz": Parameter("MHz", "J/2pi of the Q_a-Q_b exchange through the bus (device extension; "
                                  "supplement: 0)", *_extension("bus_coupling_MHz")),
    "log10_line_bandwidth_MHz": Parameter(
        "log10 MHz", "log10 of the drive line's 3 dB bandwidth in MHz (device extension line_bandwidth_MHz; "
        "supplement: no line, +inf)", *_log_line_bandwidth(), lower=1.0),
}


# Parameters of a device extension (issue 20 §2): fitted only by the model comparison, whose observables
# simulate the extension (the inference stage's product model would leave them unconstrained).
EXTENSION_PARAMETERS = ("bus_coupling_MHz", "log10_line_bandwidth_MHz")


def unknown(names) -> list[str]:
    """Names that are not fittable parameters."""
    return [n for n in names if n not in PARAMETERS]


def supplement_values(raw: dict, names) -> dict[str, float]:
    """The device mapping's value of each parameter (the supplement's, for the paper's device)."""
    return {n: PARAMETERS[n].read(raw) for n in names}


def with_parameters(raw: dict, values: dict[str, float]) -> dict:
    """A copy of the device mapping ``raw`` with ``values`` (name -> value) written in."""
    out = copy.deepcopy(raw)
    for name, value in values.items():
        PARAMETERS[name].write(out, float(value))
    return out
