"""True idling of one transmon: the ensemble-averaged free-evolution channel in its qubit frame."""

from __future__ import annotations

import numpy as np

from wahwah.physics.engine import OpenSystem


def idle_channels(system: OpenSystem, transmon: str, times_us: np.ndarray) -> np.ndarray:
    """Superoperators (n_t, D, D) of free evolution for each idle time (us)."""
    return np.array([system.idle_channel(transmon, 1e3 * t) for t in times_us])
