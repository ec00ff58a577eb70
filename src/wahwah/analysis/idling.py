"""True idling against the supplement's model: F1 = (1 + exp(-t/T1))/2,
F2 = exp(-t/(2 T1)) exp(-t^2/T_phi^2), F_gate = (F1 + F2 + 1)/3.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from wahwah.analysis.qpt import f1_f2, idle_model, transfer_matrix
from wahwah.experiments.idling import idle_channels
from wahwah.physics.decoherence import gaussian_tphi_us
from wahwah.physics.engine import OpenSystem


def idle_fidelities(system: OpenSystem, transmon: str, times_us: np.ndarray) -> pd.DataFrame:
    """Simulated F1, F2, F_gate of true idling and the supplement's model at each time (us)."""
    tr = system.device.transmons[transmon]
    tphi = gaussian_tphi_us(tr)
    rows = []
    for t, channel in zip(times_us, idle_channels(system, transmon, times_us)):
        f1, f2 = f1_f2(transfer_matrix(channel, system.levels))
        m = idle_model(np.asarray(t), tr.T1_us, tphi)
        for q, sim, model in (("F1", f1, m["F1"]), ("F2", f2, m["F2"]), ("F_gate", (f1 + f2 + 1) / 3, m["F_gate"])):
            rows.append({"transmon": transmon, "t_idle_us": t, "quantity": q, "simulated": sim, "model": model,
                         "T1_us": tr.T1_us, "Tphi_us": tphi})
    return pd.DataFrame(rows)
