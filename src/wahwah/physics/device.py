"""Device parameters: a validated device file resolved at one bias point.

Frequencies in the file are in GHz/MHz; the model works in rad/ns (``2*pi*GHz``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wahwah.config.configtools import ConfigError, deep_merge
from wahwah.config.devicefile import RESERVED_SUFFIX, TRANSMONS, load_device_file  # noqa: F401 (TRANSMONS re-exported)

TWO_PI = 2.0 * np.pi
CARRIER_12_SUFFIX = RESERVED_SUFFIX  # drive "<k>12": the carrier at f12 of transmon k (1-2 pulses)


def carrier_12(transmon: str) -> str:
    """Name of the drive carrier at the 1-2 transition of ``transmon`` (e.g. ``"qb12"``)."""
    return f"{transmon}{CARRIER_12_SUFFIX}"


def drive_line(drive: str) -> str:
    """The drive whose couplings a carrier uses: ``"<k>12"`` -> ``k``, any other name itself.

    A 1-2 tone of transmon k reaches both transmons through the same feedline as its 0-1
    tone; the couplings are per transition, so it takes those of drive k (config/README.md,
    "Readout (issue 9)").
    """
    base = drive[: -len(CARRIER_12_SUFFIX)]
    return base if drive.endswith(CARRIER_12_SUFFIX) and base else drive


@dataclass(frozen=True)
class Transmon:
    """One transmon at one bias point.

    f01_GHz, anharmonicity_MHz (f12 - f01), coherence times in us, Rabi ratios (01, 12).
    """

    name: str
    f01_GHz: float
    anharmonicity_MHz: float
    T1_us: float | None = None
    T1_21_us: float | None = None
    T2_ramsey_us: float | None = None
    T2_echo_us: float | None = None
    rabi_01: float = 1.0
    rabi_12: float = np.sqrt(2.0)

    @property
    def f12_GHz(self) -> float:
        return self.f01_GHz + self.anharmonicity_MHz * 1e-3

    def level_frequencies_GHz(self, levels: int) -> np.ndarray:
        """Level energies E_l / h in GHz, Duffing form l*f01 + l(l-1)/2 * anharmonicity."""
        n = np.arange(levels)
        return n * self.f01_GHz + 0.5 * n * (n - 1) * self.anharmonicity_MHz * 1e-3


@dataclass(frozen=True)
class Extensions:
    """Physics beyond the supplement's model (device file ``extensions``; defaults: none of it).

    bus_coupling_MHz: J/2pi of the Q_a-Q_b exchange through the bus; line_bandwidth_MHz (None: no line
    distortion), line_filter, line_sample_rate_GSps: the drive line as the AWG model plays it;
    coupling_slopes_per_GHz: drive -> transmon -> d lambda_l / d f (1/GHz) at the carrier.
    """

    bus_coupling_MHz: float = 0.0
    line_bandwidth_MHz: float | None = None
    line_filter: str = "first_order"
    line_sample_rate_GSps: float = 1.2
    coupling_slopes_per_GHz: dict = field(default_factory=dict)

    @property
    def active(self) -> tuple[str, ...]:
        """Names of the switches that differ from the supplement's model."""
        return tuple(n for n, on in (("bus", self.bus_coupling_MHz != 0), ("line", self.line_bandwidth_MHz is not None),
                                     ("slopes", any(any(v) for t in self.coupling_slopes_per_GHz.values()
                                                    for v in t.values()))) if on)


@dataclass(frozen=True)
class Device:
    """The transmons at one bias point and the couplings of each drive carrier to every transmon.

    couplings[drive][transmon] lists lambda_1, lambda_2, ... (relative units).
    """

    name: str
    bias_point: int
    transmons: dict
    couplings: dict
    source: str = ""
    extensions: Extensions = field(default_factory=Extensions)

    @property
    def names(self) -> tuple[str, ...]:
        """Every transmon of the device, in file order."""
        return tuple(self.transmons)

    def carrier_GHz(self, drive: str) -> float:
        """Carrier of a drive: the f01 of the transmon it is named after, or its f12 for ``"<k>12"``."""
        line = drive_line(drive)
        return self.transmons[line].f12_GHz if drive != line else self.transmons[line].f01_GHz

    def delta_MHz(self) -> float:
        """delta = f12 of Q_b - f01 of Q_a, in MHz."""
        return (self.transmons["qb"].f12_GHz - self.transmons["qa"].f01_GHz) * 1e3

    def frame_energies(self, transmon: str, drive: str, levels: int) -> np.ndarray:
        """Level energies (rad/ns) of ``transmon`` in the frame rotating at ``drive``'s carrier."""
        n = np.arange(levels)
        f = self.transmons[transmon].level_frequencies_GHz(levels) - n * self.carrier_GHz(drive)
        return TWO_PI * f

    def lambdas(self, drive: str, transmon: str, levels: int) -> np.ndarray:
        """Couplings lambda_l, l = 1 .. levels-1; beyond the listed ones extended as sqrt(l).

        A 1-2 carrier ``"<k>12"`` couples as drive ``k`` (same feedline, see :func:`drive_line`).
        """
        given = list(self.couplings[drive_line(drive)][transmon])
        while len(given) < levels - 1:
            last = len(given)
            given.append(given[-1] * np.sqrt((last + 1) / last))
        return np.array(given[: levels - 1], dtype=float)


def derived_couplings(transmons: dict) -> dict:
    """Couplings of a drive without a coupling table: the measured Rabi ratios.

    The Rabi table gives each transition's Rabi frequency for equal-amplitude drives at
    that transition; assuming a flat feedline response between the transition and the
    carrier, this is the drive's coupling to it (config/README.md).
    """
    return {k: [t.rabi_01, t.rabi_12] for k, t in transmons.items()}


def resolve(raw: dict, bias_point: int, source: str = "") -> Device:
    """The Device of a validated device mapping at ``bias_point``."""
    key = str(bias_point)
    if key not in raw["bias_points"]:
        raise ConfigError(
            f"{source}: bias point {bias_point} is not in the device file; "
            f"allowed: {sorted(int(k) for k in raw['bias_points'])}"
        )
    transmons = {}
    for name in raw["transmons"]:
        merged = deep_merge(raw["transmons"][name], raw["bias_points"][key].get(name, {}))
        coh = merged.get("coherence", {})
        rabi = merged.get("rabi_ratio", {"01": 1.0, "12": np.sqrt(2.0)})
        transmons[name] = Transmon(
            name=name,
            f01_GHz=float(merged["f01_GHz"]),
            anharmonicity_MHz=float(merged["anharmonicity_MHz"]),
            T1_us=coh.get("T1_us"),
            T1_21_us=coh.get("T1_21_us"),
            T2_ramsey_us=coh.get("T2_ramsey_us"),
            T2_echo_us=coh.get("T2_echo_us"),
            rabi_01=float(rabi["01"]),
            rabi_12=float(rabi["12"]),
        )
    couplings = {}
    for drive in raw["drives"]:
        table = raw["drives"][drive].get("couplings")
        couplings[drive] = table if table else derived_couplings(transmons)
    return Device(raw["name"], int(bias_point), transmons, couplings, source, Extensions(**raw.get("extensions", {})))


def load_device(path: str | Path, bias_point: int, overrides: dict | None = None) -> Device:
    """Load and validate a device file and resolve it at ``bias_point``."""
    return resolve(load_device_file(path, overrides), bias_point, str(path))
