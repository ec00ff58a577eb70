"""Operators of the paper's Hamiltonian: two transmons, d levels each, one feedline.

In the frame rotating at a drive's carrier w_c (RWA), transmon k has
    H_k(t) = sum_l E_l |l><l| + Omega_I(t)/2 sum_l lambda_l sx_l + Omega_Q(t)/2 sum_l lambda_l sy_l
with E_l = l*w01 + l(l-1)/2*Delta - l*w_c, sx_l = |l><l-1| + h.c., sy_l = i|l><l-1| + h.c.
The transmons share the drive but not a coupling, so H = H_a x 1 + 1 x H_b (the paper's
Eq. (S-h) corrected so that every transition sits where the frequency table puts it).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from wahwah.physics.device import TRANSMONS, TWO_PI, Device

if TYPE_CHECKING:  # annotations only: QuTiP is imported where it is used
    import qutip


@dataclass(frozen=True)
class DrivenTransmon:
    """Single-transmon operators under one carrier (rad/ns, numpy arrays d x d).

    h0: diagonal energies in the carrier frame; hx, hy: multiply Omega_I and Omega_Q. line: the drive line
    every pulse passes (a :class:`wahwah.physics.awg.AWG`, the device's ``extensions.line_*``; None: the
    analytic envelope reaches the transmon, the supplement's model).
    """

    h0: np.ndarray
    hx: np.ndarray
    hy: np.ndarray
    line: object = None

    @property
    def levels(self) -> int:
        return self.h0.shape[0]

    @property
    def energies(self) -> np.ndarray:
        return np.real(np.diag(self.h0))


def frame_shifted(op: DrivenTransmon, shift: np.ndarray) -> DrivenTransmon:
    """``op`` with level l's frame energy moved by shift[l] (rad/ns)."""
    return replace(op, h0=op.h0 + np.diag(np.asarray(shift, float)))


def f12_shift(levels: int, offset_MHz: float) -> np.ndarray:
    """Level shifts (rad/ns) moving f12 by ``offset_MHz``, f01 kept: l(l-1)/2 times it (an anharmonicity change,
    the ``delta_offset_MHz`` parameter of :mod:`wahwah.physics.parameters` on Q_b)."""
    l = np.arange(levels)
    return 0.5 * l * (l - 1) * TWO_PI * 1e-3 * offset_MHz


def ladder_terms(lambdas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(sum_l lambda_l sx_l / 2, sum_l lambda_l sy_l / 2) for d = len(lambdas) + 1 levels."""
    d = len(lambdas) + 1
    raise_op = np.zeros((d, d), dtype=complex)
    raise_op[np.arange(1, d), np.arange(d - 1)] = lambdas
    hx = 0.5 * (raise_op + raise_op.conj().T)
    hy = 0.5 * (1j * raise_op - 1j * raise_op.conj().T)
    return hx, hy


def driven_transmon(device: Device, transmon: str, drive: str, levels: int) -> DrivenTransmon:
    """Operators of ``transmon`` driven by the carrier of ``drive``."""
    hx, hy = ladder_terms(device.lambdas(drive, transmon, levels))
    h0 = np.diag(device.frame_energies(transmon, drive, levels)).astype(complex)
    return DrivenTransmon(h0, hx, hy, drive_line_of(device.extensions))


def drive_line_of(extensions):
    """The AWG model (:class:`wahwah.physics.awg.AWG`) of the device's drive line, None without line distortion."""
    if extensions.line_bandwidth_MHz is None:
        return None
    from wahwah.physics.awg import AWG  # imported where used: awg imports propagate, which imports this module

    return AWG(extensions.line_sample_rate_GSps, extensions.line_filter, extensions.line_bandwidth_MHz)


def driven_pair(device: Device, drive: str, levels: int) -> dict[str, DrivenTransmon]:
    """Both transmons under one drive carrier."""
    return {k: driven_transmon(device, k, drive, levels) for k in TRANSMONS}


def two_transmon_operators(device: Device, drive: str, levels: int) -> tuple[qutip.Qobj, qutip.Qobj, qutip.Qobj]:
    """QuTiP (H0, Hx, Hy) of the full two-transmon Hamiltonian (Q_a first in the tensor)."""
    import qutip  # imported where used: QuTiP costs a second per process, and most jobs never need it
    pair = driven_pair(device, drive, levels)
    eye = qutip.qeye(levels)

    def full(attr: str) -> qutip.Qobj:
        a, b = (qutip.Qobj(getattr(pair[k], attr)) for k in TRANSMONS)
        return qutip.tensor(a, eye) + qutip.tensor(eye, b)

    return full("h0"), full("hx"), full("hy")


def number_operator(levels: int) -> np.ndarray:
    """Diagonal of the excitation-number operator n of one transmon."""
    return np.arange(levels, dtype=float)
