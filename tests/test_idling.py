"""True idling against the supplement's F1/F2 model (issue 4, section 6)."""

import numpy as np
import pytest

from wahwah.analysis.idling import idle_fidelities
from wahwah.analysis.qpt import f1_f2, transfer_matrix


def test_identity_channel_has_unit_fidelities():
    r = transfer_matrix(np.eye(9), 3)
    assert f1_f2(r) == pytest.approx((1.0, 1.0))
    assert r.shape == (9, 4)


def test_qb_idling_against_the_analytic_model(system, device):
    tr = device.transmons["qb"]
    frame = idle_fidelities(system, "qb", np.array([0.0, 0.3, tr.T2_ramsey_us, 1.0, 2.0, 4.0]))
    f1 = frame[frame.quantity == "F1"]
    assert np.allclose(f1.simulated, f1.model, atol=1e-9)  # relaxation only: exact
    f2 = frame[frame.quantity == "F2"].set_index("t_idle_us")
    # both have their 1/e time at T2Ramsey by construction of the noise model
    assert f2.loc[tr.T2_ramsey_us, "simulated"] == pytest.approx(np.exp(-1), rel=1e-3)
    assert f2.loc[tr.T2_ramsey_us, "model"] == pytest.approx(np.exp(-1), rel=1e-9)
    # the supplement's F2 has no white part (which the echo time requires): they differ by < 0.1
    assert np.abs(f2.simulated - f2.model).max() < 0.1
    assert abs(f2.loc[4.0, "simulated"]) < 1e-4  # no quadrature revival up to t_max
