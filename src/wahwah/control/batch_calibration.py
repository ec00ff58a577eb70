"""Batched gate calibration: damped Newton on finite differences of the gate error, many pulses at once.

:func:`calibrate_stack` calibrates A_theta and beta (the criterion of :func:`wahwah.control.gates.calibrate`),
:func:`calibrate_amplitude` A_theta alone at a fixed beta; both take a ``propagate`` callback that returns the
propagators (or qubit blocks) of a subset of the pulses, so any pulse family can use them.
"""

from __future__ import annotations

import numpy as np

from wahwah.control.gates import BatchCalibration, gate_errors


_STENCIL = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0], [1.0, 1.0]])


def calibrate_stack(propagate, theta: float, x0, beta0, tol: float = 1e-7, max_iter: int = 40, step: float = 1e-4,
                    radius=(0.05, 0.3)) -> BatchCalibration:
    """Minimise the gate error of B pulses at once over (x = A / A_est, beta): the criterion of ``gates.calibrate``.

    ``propagate(index, x, beta)`` returns the propagators (or qubit blocks) of pulses ``index``
    with amplitude factor x and DRAG beta (ns). Damped Newton iterations on finite differences
    (spacing ``step``), steps kept in a box ``radius`` (shrunk on rejection), batched over all
    unconverged pulses; converged when the Newton step is below ``tol`` in x and beta. Two savings: the mixed
    second derivative (the fifth stencil point) is taken at a pulse's first iteration and
    after a rejected step only (the gradient and the diagonal of the Hessian are central
    differences at every iteration, so the minimum found is the same; the mixed term only
    sets the rate), and a pulse whose Newton step is already below ``tol`` stops without
    propagating that step.
    """
    p = np.column_stack([np.asarray(x0, float), np.asarray(beta0, float)])
    n = len(p)
    u = propagate(np.arange(n), p[:, 0], p[:, 1])
    f = gate_errors(u, theta)
    box = np.tile(np.asarray(radius, float), (n, 1))
    mixed = np.full(n, np.nan)  # d2f / dx dbeta, NaN: take it afresh
    converged = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=int)
    for _ in range(max_iter):
        a = np.flatnonzero(~converged & np.isfinite(f))
        if not len(a):
            break
        iterations[a] += 1
        fresh = np.isnan(mixed[a])
        counts = np.where(fresh, 5, 4)
        rows = np.repeat(np.arange(len(a)), counts)
        which = np.arange(len(rows)) - np.repeat(np.cumsum(counts) - counts, counts)  # stencil point of each
        index = a[rows]
        pts = p[index] + step * _STENCIL[which]
        fs = np.full((len(a), 5), np.nan)
        fs[rows, which] = gate_errors(propagate(index, pts[:, 0], pts[:, 1]), theta)
        f0 = f[a]
        g = np.column_stack([fs[:, 0] - fs[:, 1], fs[:, 2] - fs[:, 3]]) / (2 * step)
        hxx, hbb = (fs[:, 0] - 2 * f0 + fs[:, 1]) / step**2, (fs[:, 2] - 2 * f0 + fs[:, 3]) / step**2
        mixed[a[fresh]] = ((fs[:, 4] - fs[:, 0] - fs[:, 2] + f0) / step**2)[fresh]
        hxb = mixed[a]
        det = hxx * hbb - hxb**2
        positive = (hxx > 0) & (det > 0)
        newton = -np.column_stack([hbb * g[:, 0] - hxb * g[:, 1], hxx * g[:, 1] - hxb * g[:, 0]])
        newton /= np.where(positive, det, 1.0)[:, None]
        descent = -g / np.maximum(np.abs(np.column_stack([hxx, hbb])), 1e-12)
        s = np.where(positive[:, None], newton, descent)
        s *= np.minimum(1.0, np.min(box[a] / np.maximum(np.abs(s), 1e-300), axis=1))[:, None]
        done = positive & (np.max(np.abs(s), axis=1) < tol)
        converged[a[done]] = True
        t = np.flatnonzero(~done)  # the others try their step
        if not len(t):
            continue
        at, st = a[t], s[t]
        trial = p[at] + st
        ut = propagate(at, trial[:, 0], trial[:, 1])
        ft = gate_errors(ut, theta)
        better = ft < f[at]
        acc = at[better]
        p[acc], f[acc], u[acc] = trial[better], ft[better], ut[better]
        box[acc] = radius
        rejected = at[~better]
        box[rejected] = np.maximum(0.25 * np.abs(st[~better]), 1e-3 * tol)
        mixed[rejected] = np.nan
        converged[rejected[np.max(box[rejected], axis=1) < tol]] = True
    return BatchCalibration(p[:, 0], p[:, 1], u, f, converged, iterations)


def calibrate_amplitude(propagate, theta: float, x0, tol: float = 1e-7, max_iter: int = 40, step: float = 1e-4,
                        radius: float = 0.05) -> BatchCalibration:
    """A_theta alone (x = A / A_est) of B pulses whose beta is fixed: least gate error, damped Newton.

    ``propagate(index, x)`` returns the propagators (or qubit blocks) of pulses ``index``
    with amplitude factor x. Central differences (spacing ``step``), steps within a box
    ``radius`` shrunk on rejection, converged when the Newton step is below ``tol``: the
    one-dimensional form of :func:`calibrate_stack`. ``beta_ns`` of the result is NaN.
    """
    x = np.array(x0, float)
    n = len(x)
    u = propagate(np.arange(n), x)
    f = gate_errors(u, theta)
    box = np.full(n, float(radius))
    converged = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=int)
    for _ in range(max_iter):
        a = np.flatnonzero(~converged & np.isfinite(f))
        if not len(a):
            break
        iterations[a] += 1
        pts = x[a, None] + step * np.array([1.0, -1.0])
        fs = gate_errors(propagate(np.repeat(a, 2), pts.ravel()), theta).reshape(-1, 2)
        g = (fs[:, 0] - fs[:, 1]) / (2 * step)
        hxx = (fs[:, 0] - 2 * f[a] + fs[:, 1]) / step**2
        positive = hxx > 0
        s = -g / np.where(positive, hxx, np.maximum(np.abs(hxx), 1e-12))
        s = np.clip(s, -box[a], box[a])
        done = positive & (np.abs(s) < tol)
        converged[a[done]] = True
        t = np.flatnonzero(~done)
        if not len(t):
            continue
        at, st = a[t], s[t]
        ut = propagate(at, x[at] + st)
        ft = gate_errors(ut, theta)
        better = ft < f[at]
        acc = at[better]
        x[acc], f[acc], u[acc] = x[acc] + st[better], ft[better], ut[better]
        box[acc] = radius
        rejected = at[~better]
        box[rejected] = np.maximum(0.25 * np.abs(st[~better]), 1e-3 * tol)
        converged[rejected[box[rejected] < tol]] = True
    return BatchCalibration(x, np.full(n, np.nan), u, f, converged, iterations)
