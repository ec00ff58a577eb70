"""Superoperator cache: an unchanged input loads, a changed one recomputes (issue 4, section 3)."""

from dataclasses import replace

import numpy as np

from wahwah.physics.engine import Register, gate_superops, open_system
from wahwah.physics.decoherence import noise_from_table


def test_cache_hit_and_miss(tmp_path, device, system, pulses):
    shape, amp, carrier = pulses[("qa", "wahwah", "pi")]
    first = gate_superops(system, shape, amp, carrier, tmp_path)
    assert not any(first.hits.values())
    again = gate_superops(system, shape, amp, carrier, tmp_path)
    assert all(again.hits.values()) and again.keys == first.keys
    for k in first.superops:
        assert np.array_equal(again.superops[k], first.superops[k])
    assert len(list(tmp_path.glob("*.npz"))) == 2
    # pulse input changed: both transmons recompute
    other = gate_superops(system, shape, amp * 1.001, carrier, tmp_path)
    assert not any(other.hits.values())
    # numerics changed
    finer = gate_superops(replace(system, dt_ns=0.1, _idle_l0={}), shape, amp, carrier, tmp_path)
    assert not any(finer.hits.values())
    # noise of Q_b changed: Q_b recomputes, Q_a loads
    tr = device.transmons["qb"]
    noisy = replace(system, noise={**system.noise, "qb": noise_from_table(replace(tr, T1_us=tr.T1_us / 2))})
    mixed = gate_superops(noisy, shape, amp, carrier, tmp_path)
    assert mixed.hits == {"qa": True, "qb": False}
    # device changed (Q_b frequency): Q_b recomputes
    dev = replace(device, transmons={**device.transmons, "qb": replace(tr, f01_GHz=tr.f01_GHz + 1e-4)})
    moved = gate_superops(open_system(dev, system.levels, system.dt_ns, 4.0, 1e-4), shape, amp, carrier, tmp_path)
    assert moved.hits == {"qa": True, "qb": False}


def test_register_virtual_z_equals_shifted_pulse_phases(system, pulses):
    """A virtual Z on carrier c shifts the phase of later c pulses (on both transmons)."""
    g = gate_superops(system, *pulses[("qa", "wahwah", "pi/2")])
    psi = {"qa": np.array([1, 0, 0]), "qb": np.array([1, 1j, 0]) / np.sqrt(2)}
    a = Register(system, psi).pulse(g).virtual_z("qa", 0.4).pulse(g).idle(7.0).pulse(g)
    b = Register(system, psi).pulse(g).pulse(g, -0.4).idle(7.0).pulse(g, -0.4)
    for k in psi:
        assert np.allclose(a.rho(k), b.rho(k))
    c = Register(system, psi).pulse(g).pulse(g).idle(7.0).pulse(g)
    assert not np.allclose(a.rho("qa"), c.rho("qa"))
