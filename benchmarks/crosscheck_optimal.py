"""Cross-checks of the optimal pulse (control.optimal) at t_g = 16 ns, bias point 1, theta = pi (not a test).

1. The optimum re-simulated by QuTiP's ODE solver (qutip.propagator: sesolve per basis state,
   atol 1e-12, rtol 1e-11), held as the AWG plays it: P2b and gate error against the engine's.
2. qutip-qtrl GRAPE (extra `bench`: pip install -e .[bench]) on the same Hamiltonian (Q_a, d levels,
   under its carrier), piecewise constant on the AWG's samples (t_g * rate slots of 1 / rate),
   amplitudes within +-max_amplitude per quadrature, from the DRAG samples. qtrl's fidelity is
   |Tr(T^dag U)| / 2 with T the projected target Rz(a) Rx(theta) (a: the optimum's virtual Z); it
   cannot express the train's max over phi of P2b, so the comparison is the gate-error objective
   (control.optimal with leakage_weight 0), with both pulses' full numbers beside it.

    PYTHONPATH=src python benchmarks/crosscheck_optimal.py
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import qutip
import yaml
from qutip_qtrl.pulseoptim import create_pulse_optimizer

from wahwah.control import optimal
from wahwah.control.gates import gate_errors, rx, virtual_z
from wahwah.control.landscape import drag_seed, fast_propagators, make_panel, train_leakage
from wahwah.physics.device import load_device
from wahwah.physics.propagate import reference_propagator
from wahwah.physics.pulses import MHZ_PER_RAD_NS, HeldSamples, area_amplitude

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    rate, settings = cfg["pulses"]["sample_rate_GSps"], cfg["optimal"]
    pan = make_panel(load_device(str(ROOT / cfg["device"]), 1), 16.0, "pi", cfg["pulses"], cfg["numerics"],
                     cfg["landscape"])
    x, beta = drag_seed(pan)
    shape = pan.shape(0.0, 0.0, beta)
    seeds = {"DRAG": (shape, x * area_amplitude(shape, pan.theta, pan.lambda1))}

    start = time.perf_counter()
    best = optimal.optimise(pan, settings, seeds, rate)
    print(f"optimal (leakage weight {settings['leakage_weight']:g}): max P2b {best.max_P2b:.4e}, gate error "
          f"{best.gate_error:.4e}, peak {best.peak_MHz:.2f} MHz ({time.perf_counter() - start:.1f} s)")

    u = {name: reference_propagator(*(qutip.Qobj(m) for m in (op.h0, op.hx, op.hy)), HeldSamples.from_waveform(best.waveform, rate), 1.0)
         for name, op in (("a", pan.op_a), ("b", pan.op_b))}
    p2 = float(train_leakage(pan, u["b"][None])[0].max())
    ge = float(gate_errors(u["a"], pan.theta))
    print(f"QuTiP ODE (held samples): max P2b {p2:.4e} (diff {p2 - best.max_P2b:+.2e}), gate error {ge:.4e} "
          f"(diff {ge - best.gate_error:+.2e})")

    gate_only = optimal.optimise(pan, {**settings, "leakage_weight": 0.0}, seeds, rate)
    print(f"optimal, gate error only: gate error {gate_only.gate_error:.4e}, max P2b {gate_only.max_P2b:.4e}")

    n = round(pan.tg_ns * rate)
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
    amps = res.final_amps  # (n, 2) rad/ns, slot k = sample k
    times, _, h = optimal.node_grid(pan.tg_ns, pan.dt_ns, rate)
    k = np.floor(times * rate).astype(int)  # the slot (sample) of each Magnus node
    wi, wq = amps[k, 0][None], amps[k, 1][None]
    g_q = float(gate_errors(fast_propagators(pan.op_a, wi, wq, h), pan.theta)[0])
    p_q = float(train_leakage(pan, fast_propagators(pan.op_b, wi, wq, h))[0].max())
    print(f"qutip-qtrl GRAPE ({n} slots, {res.num_iter} iterations, {time.perf_counter() - start:.1f} s, "
          f"{res.termination_reason}): qtrl fid err {res.fid_err:.3e}; engine: gate error {g_q:.4e}, "
          f"max P2b {p_q:.4e}, peak {np.max(np.hypot(*amps.T)) * MHZ_PER_RAD_NS:.2f} MHz")
    print(f"gate-error objective, qtrl / ours: {g_q / gate_only.gate_error:.3g}; full objective (gate error + "
          f"max P2b) qtrl {g_q + p_q:.3e}, ours {best.gate_error + best.max_P2b:.3e}")


if __name__ == "__main__":
    main()
