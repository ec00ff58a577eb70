"""Cross-checks of the optimal pulse (control.optimal) at t_g = 16 ns, bias point 1, theta = pi (not a test).

1. The optimum re-simulated by QuTiP's ODE solver (qutip.propagator: sesolve per basis state,
   atol 1e-12, rtol 1e-11), held as the AWG plays it: P2b and gate error against the engine's.
2. qutip-qtrl GRAPE (extra `bench`: pip install -e .[bench]) on the same Hamiltonian, piecewise
   constant on the AWG's samples (t_g * rate slots of 1 / rate), amplitudes within +-max_amplitude
   per quadrature, from the DRAG samples:
   Both optimisers have the same freedom: control.optimal with K = t_g * rate terms (its samples are
   a DST-II of the coefficients, so they span every sample vector).
   a. the gate alone (Q_a, qtrl's own fidelity |Tr(T^dag U)| / 2, T the projected target
      Rz(a) Rx(theta), a the optimum's virtual Z) against control.optimal with leakage_weight 0;
   b. the full objective: Q_a and Q_b (Q_a's carrier) as one block-diagonal system (they share the
      drive and do not interact), qtrl's propagators, their exact gradients and its L-BFGS-B, with a
      fidelity computer that returns control.optimal's objective of the two blocks (gate error up to
      a virtual Z + the smooth max over phi of the train's P2b; no amplitude penalty: qtrl's bounds).

    PYTHONPATH=src python benchmarks/crosscheck_optimal.py
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import qutip
import yaml
from qutip_qtrl.fidcomp import FidCompUnitary
from qutip_qtrl.pulseoptim import create_pulse_optimizer

from wahwah.control import optimal
from wahwah.control.gates import gate_errors, rx, virtual_z
from wahwah.control.landscape import drag_seed, make_panel, train_leakage
from wahwah.physics.batched import fast_propagators
from wahwah.physics.device import load_device
from wahwah.physics.propagate import reference_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples, area_amplitude

ROOT = Path(__file__).resolve().parents[1]


def array(op) -> np.ndarray:
    return op.full() if isinstance(op, qutip.Qobj) else np.asarray(op)


class TrainObjective(FidCompUnitary):
    """qtrl fidelity computer: log of control.optimal's objective (+ 50, qtrl wants an error > 0) of U = U_a (+) U_b."""

    panel = weight = power = None

    def _value_grad(self):
        dyn, pan, d = self.parent, self.panel, self.panel.op_a.levels
        dyn.compute_evolution()
        props = [array(p) for p in dyn._prop]
        before, acc = [], np.eye(2 * d, dtype=complex)
        for p in props:
            before.append(acc)
            acc = p @ acc
        error, w_a = optimal.gate_error_adjoint(acc[:d, :d], pan.theta)
        surrogate = {}

        def weights(p2):
            surrogate["value"], g = optimal.smooth_max(p2, self.power)
            return self.weight * g

        _, w_b = optimal.train_adjoint(pan, acc[d:, d:], weights)
        total = error + self.weight * surrogate["value"] + optimal.FLOOR
        W = np.zeros((2 * d, 2 * d), complex)
        W[:d, :d], W[d:, d:] = w_a / total, w_b / total
        grad, q = np.zeros((len(props), dyn.num_ctrls)), W
        for k in range(len(props) - 1, -1, -1):
            for j in range(dyn.num_ctrls):
                grad[k, j] = np.real(np.sum((q @ before[k].conj().T).conj() * array(dyn._get_prop_grad(k, j))))
            q = props[k].conj().T @ q
        return float(np.log(total)) + 50.0, grad

    def get_fid_err(self):
        return self._value_grad()[0]

    def get_fid_err_gradient(self):
        grad = self._value_grad()[1]
        self.grad_norm = float(np.sqrt(np.sum(grad**2)))
        return grad


def block(a: np.ndarray, b: np.ndarray) -> qutip.Qobj:
    d = len(a)
    out = np.zeros((2 * d, 2 * d), complex)
    out[:d, :d], out[d:, d:] = a, b
    return qutip.Qobj(out)


def engine_numbers(pan, amps: np.ndarray, rate: float) -> tuple[float, float]:
    """(gate error, max P2b) of piecewise-constant slot amplitudes (n, 2) rad/ns, by the engine."""
    times, _, h = optimal.node_grid(pan.tg_ns, pan.dt_ns, rate)
    k = np.floor(times * rate).astype(int)  # the slot (sample) of each Magnus node
    wi, wq = amps[k, 0][None], amps[k, 1][None]
    return (float(gate_errors(fast_propagators(pan.op_a, wi, wq, h), pan.theta)[0]),
            float(train_leakage(pan, fast_propagators(pan.op_b, wi, wq, h))[0].max()))


def main() -> None:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    rate = cfg["pulses"]["sample_rate_GSps"]
    pan = make_panel(load_device(str(ROOT / cfg["device"]), 1), 16.0, "pi", cfg["pulses"], cfg["numerics"],
                     cfg["landscape"])
    n = round(pan.tg_ns * rate)
    settings = {**cfg["optimal"], "basis": n}  # K = samples: the sine samples span every sample vector (DST-II)
    x, beta = drag_seed(pan)
    shape = pan.shape(0.0, 0.0, beta)
    seeds = {"DRAG": (shape, x * area_amplitude(shape, pan.theta, pan.lambda1))}

    start = time.perf_counter()
    best = optimal.optimise(pan, settings, seeds, rate)
    print(f"optimal ({n} terms, leakage weight {settings['leakage_weight']:g}): max P2b {best.max_P2b:.4e}, gate error "
          f"{best.gate_error:.4e}, peak {best.peak_MHz:.2f} MHz ({time.perf_counter() - start:.1f} s)")

    u = {name: reference_propagator(*(qutip.Qobj(m) for m in (op.h0, op.hx, op.hy)), HeldSamples.from_waveform(best.waveform, rate), 1.0)
         for name, op in (("a", pan.op_a), ("b", pan.op_b))}
    p2 = float(train_leakage(pan, u["b"][None])[0].max())
    ge = float(gate_errors(u["a"], pan.theta))
    print(f"QuTiP ODE (held samples): max P2b {p2:.4e} (diff {p2 - best.max_P2b:+.2e}), gate error {ge:.4e} "
          f"(diff {ge - best.gate_error:+.2e})")

    gate_only = optimal.optimise(pan, {**settings, "leakage_weight": 0.0}, seeds, rate)
    print(f"optimal, gate error only: gate error {gate_only.gate_error:.4e}, max P2b {gate_only.max_P2b:.4e}")

    t = (np.arange(n) + 0.5) / rate
    amax = settings["max_amplitude_MHz"] / MHZ_PER_RAD_NS
    a = virtual_z(u["a"], pan.theta)
    target = np.zeros((pan.op_a.levels,) * 2, complex)
    target[:2, :2] = np.diag([np.exp(-0.5j * a), np.exp(0.5j * a)]) @ rx(pan.theta)
    optim = create_pulse_optimizer(qutip.Qobj(pan.op_a.h0), [qutip.Qobj(pan.op_a.hx), qutip.Qobj(pan.op_a.hy)],
                                   qutip.qeye(pan.op_a.levels), qutip.Qobj(target), num_tslots=n,
                                   evo_time=pan.tg_ns, amp_lbound=-amax, amp_ubound=amax, fid_err_targ=1e-14,
                                   min_grad=1e-14, max_iter=2000, max_wall_time=120, dyn_type="UNIT", fid_type="UNIT", accuracy_factor=1.0,
                                   fid_params={"phase_option": "PSU"})
    omega = np.column_stack(shape.unit_envelopes(t)) * seeds["DRAG"][1]
    optim.dynamics.initialize_controls(omega)
    start = time.perf_counter()
    res = optim.run_optimization()
    g_q, p_q = engine_numbers(pan, res.final_amps, rate)
    print(f"a. qutip-qtrl GRAPE, gate only ({n} slots, {res.num_iter} iterations, {time.perf_counter() - start:.1f} s, "
          f"{res.termination_reason}): qtrl fid err {res.fid_err:.3e}; engine: gate error {g_q:.4e}, "
          f"max P2b {p_q:.4e}, peak {np.max(np.hypot(*res.final_amps.T)) * MHZ_PER_RAD_NS:.2f} MHz; "
          f"ours (leakage weight 0): gate error {gate_only.gate_error:.4e}")

    ops = [block(getattr(pan.op_a, m), getattr(pan.op_b, m)) for m in ("h0", "hx", "hy")]
    optim = create_pulse_optimizer(ops[0], ops[1:], qutip.qeye(2 * pan.op_a.levels), qutip.qeye(2 * pan.op_a.levels),
                                   num_tslots=n, evo_time=pan.tg_ns, amp_lbound=-amax, amp_ubound=amax,
                                   fid_err_targ=1e-30, min_grad=1e-30, max_iter=3000,
                                   max_wall_time=300, dyn_type="UNIT", fid_type="UNIT", accuracy_factor=1.0)
    fid = TrainObjective(optim.dynamics)
    fid.panel, fid.weight, fid.power = pan, settings["leakage_weight"], settings["smooth_max_power"]
    optim.dynamics.fid_computer = fid
    optim.dynamics.initialize_controls(omega)
    start = time.perf_counter()
    res = optim.run_optimization()
    g_q, p_q = engine_numbers(pan, res.final_amps, rate)
    ours = best.gate_error + settings["leakage_weight"] * best.max_P2b
    theirs = g_q + settings["leakage_weight"] * p_q
    print(f"b. qutip-qtrl GRAPE, full objective ({n} slots, {res.num_iter} iterations, "
          f"{time.perf_counter() - start:.1f} s, {res.termination_reason}): gate error {g_q:.4e}, max P2b {p_q:.4e}, "
          f"peak {np.max(np.hypot(*res.final_amps.T)) * MHZ_PER_RAD_NS:.2f} MHz; gate error + max P2b: qtrl "
          f"{theirs:.3e}, ours {ours:.3e} (ratio {theirs / ours:.3g}); the objective E + w S_q: qtrl "
          f"{np.exp(res.fid_err - 50.0):.3e}, ours {np.exp(best.objective):.3e} "
          f"(ratio {np.exp(res.fid_err - 50.0 - best.objective):.3g})")


if __name__ == "__main__":
    main()
