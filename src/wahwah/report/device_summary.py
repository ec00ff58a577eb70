"""A resolved device as plain data: frequencies, frame energies and couplings (for JSON)."""

from __future__ import annotations

from wahwah.physics.device import TRANSMONS, Device
from wahwah.physics.pulses import MHZ_PER_RAD_NS


def device_summary(device: Device, levels: int) -> dict:
    """Parameters and derived quantities of ``device``; frequencies in GHz and MHz."""
    pair = all(k in device.transmons for k in TRANSMONS)
    out = {"name": device.name, "bias_point": device.bias_point, "levels": levels,
           "delta_MHz": device.delta_MHz() if pair else None, "transmons": {}, "drives": {}}
    for name, t in device.transmons.items():
        out["transmons"][name] = {
            "f01_GHz": t.f01_GHz, "f12_GHz": t.f12_GHz, "anharmonicity_MHz": t.anharmonicity_MHz,
            "level_frequencies_GHz": t.level_frequencies_GHz(levels).tolist(),
            "T1_us": t.T1_us, "T1_21_us": t.T1_21_us, "T2_ramsey_us": t.T2_ramsey_us,
            "T2_echo_us": t.T2_echo_us,
        }
    for drive in device.couplings:
        out["drives"][drive] = {
            "carrier_GHz": device.carrier_GHz(drive),
            "couplings": {k: device.lambdas(drive, k, levels).tolist() for k in device.names},
            "frame_energies_MHz": {k: (device.frame_energies(k, drive, levels) * MHZ_PER_RAD_NS).tolist()
                                   for k in device.names},
        }
    return out
