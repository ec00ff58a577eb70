"""The frame-order fast paths of the exact RB quantities (analysis.leakage_rates) against dense products."""

import numpy as np
import pytest

from wahwah.analysis import leakage_rates as lr

from test_leakage_rates import drag_pair  # noqa: F401  (fixture: three levels, Q_a and Q_b DRAG, compensations)


def _channels(drag_pair, target, monkeypatch, fast: bool) -> lr.Channels:
    system, pairs, comp = drag_pair
    monkeypatch.setattr(lr, "SECTORS_FROM", 0 if fast else 10**9)
    return lr.Channels(system, target, pairs, comp)


def _dense_poles(slot, x):
    if isinstance(slot, lr.Fixed):
        return (slot.channel @ x.T).T
    out = np.zeros_like(x)
    for c in slot.choices:
        out[c.perm] += c.prob[:, None] * (c.dense @ x.T).T
    return out


@pytest.mark.parametrize("pauli_set", ["experiment", "corrected"])
def test_sector_slots_equal_their_dense_products(drag_pair, monkeypatch, pauli_set):
    """Own slots by sectors (one read of the shared channel for every drive phase) and fixed slots by
    frame-order blocks give the dense products to 1e-12, poles, twirl and pulled-back functionals alike."""
    rng = np.random.default_rng(7)
    for target in ("qa", "qb"):
        ch = _channels(drag_pair, target, monkeypatch, fast=True)
        model = lr.CaseModel(ch, ("qa", "qb"), pauli_set, 16.0, 2.0)
        slots = model.role("pi2") + model.role("pauli") + model.role("recovery", 1.0)
        assert any(isinstance(s, lr.Own) and s.sectors is not None for s in slots)  # the fast paths are taken
        assert all(s.blocks is not None for s in slots if isinstance(s, lr.Fixed))
        x = rng.normal(size=(6, ch.n)) + 1j * rng.normal(size=(6, ch.n))
        f = rng.normal(size=(6, ch.n)) + 1j * rng.normal(size=(6, ch.n))
        for s in slots:
            y = lr.apply_poles(s, x)
            np.testing.assert_allclose(y, _dense_poles(s, x), atol=1e-12)
            # the pulled-back functional: f . slot(x) for every x
            np.testing.assert_allclose(np.einsum("pi,pi->", lr.pull_back(s, f), x), np.einsum("pi,pi->", f, y),
                                       atol=1e-10)
        for s in model.role("pi2") + model.role("pauli"):
            xt = rng.normal(size=(4, ch.n, 5)) + 0j
            dense = lr.apply_twirl(s if isinstance(s, lr.Fixed) else lr.Own(s.choices), xt)
            if isinstance(s, lr.Fixed):
                dense = np.matmul(s.channel, xt)
            np.testing.assert_allclose(lr.apply_twirl(s, xt), dense, atol=1e-12)


def test_order_breaking_channels_stay_dense(drag_pair, monkeypatch):
    """A drive pulse changes the coherence order: it gets no blocks; an idle and a twirled pulse do, and
    their blockwise product is the dense one."""
    ch = _channels(drag_pair, "qb", monkeypatch, fast=True)
    assert lr.blocked(ch.pulse("qb", "pi/2", 0.0), ch.sectors).blocks is None
    idle, twirl = (lr.blocked(m, ch.sectors) for m in (ch.idle(3.0), ch.twirled("qa", "pi")[0]))
    assert idle.blocks is not None and twirl.blocks is not None
    product = lr._product(idle, twirl)
    assert product.blocks is not None
    np.testing.assert_allclose(product.channel, idle.channel @ twirl.channel, atol=1e-14)
    np.testing.assert_allclose(lr._product(idle, lr.Fixed(twirl.channel)).channel, product.channel, atol=1e-14)


@pytest.mark.parametrize("pauli_set", ["experiment", "corrected"])
def test_case_quantities_by_sectors_equal_the_dense_run(drag_pair, monkeypatch, pauli_set):
    """The whole exact decay and every exact quantity of an alternating case: fast paths against dense."""
    out = {}
    for fast in (True, False):
        ch = _channels(drag_pair, "qb", monkeypatch, fast)
        out[fast] = lr.case_quantities(lr.CaseModel(ch, ("qa", "qb"), pauli_set, 16.0, 2.0), 12)
    (q_fast, d_fast), (q_dense, d_dense) = out[True], out[False]
    for k in ("fidelity", "P2"):
        np.testing.assert_allclose(d_fast[k], d_dense[k], rtol=0, atol=1e-12)
    assert d_dense["P2"].max() > 1e-3  # a leaking case: the check has teeth
    for k, v in q_dense.items():
        assert q_fast[k] == pytest.approx(v, rel=1e-10, abs=1e-12), k
