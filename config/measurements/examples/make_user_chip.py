"""Simulate the example "user chip" measurements: crowded30 with perturbed couplings, seeded noise.

    python config/measurements/examples/make_user_chip.py   # rewrites user_chip.csv (+ .yaml, truth.yaml)

The chip is config/devices/crowded30.yaml with the couplings of the omega_01^a drive changed by the
stated amounts (TRUTH); every measurement is the inference stage's model of it (observables through the
ideal readout chain: SPAM-corrected populations) plus Gaussian noise of the row's uncertainty, seed SEED.
The pulses as played are crowded30's Table S3-like rows (config/crowded30.yaml) at bias point 1, 16 ns.
"""

import csv
from pathlib import Path

import numpy as np
import yaml

from wahwah.analysis.calibrate import ideal_chain, measurement_config
from wahwah.analysis.inference import measured_values
from wahwah.config.configtools import deep_merge, load_yaml, validate
from wahwah.config.devicefile import load_device_file
from wahwah.config.measurements import Measurements
from wahwah.experiments.observables import Setup, procedure_ends, simulate
from wahwah.physics.device import resolve
from wahwah.physics.parameters import supplement_values, with_parameters

HERE = Path(__file__).parent
DEVICE = "config/devices/crowded30.yaml"
SEED = 2026
# relative changes of crowded30's design couplings (lambda1_b 0.5, lambda2_b 1.2, lambda2_a 2.4)
PERTURBATION = {"lambda1_b": -0.10, "lambda2_b": +0.15, "lambda2_a": -0.10}
STROBE = {"n_pulses": 4, "phase_step_deg": {"pi": 237.0, "pi/2": 319.0}}
SIGMA = {"population": 0.01, "phase": 0.5, "beta": 0.05}  # 1 sd: corrected populations, deg, ns
COLUMNS = ["kind", "target", "transmon", "envelope", "theta", "bias_point", "tg_ns", "quantity", "Am", "fm_MHz",
           "beta_ns", "n_pulses", "phase_step_deg", "value", "uncertainty", "source"]
# (kind, target, transmon, envelope, theta, quantity) -> observable of the inference stage
ROWS = [
    (("strobe", "qa", "qb", "drag", "pi", "leaked_fraction"), "fig2_drag_pi_leaked_fraction"),
    (("strobe", "qa", "qb", "wahwah", "pi", "P2"), "fig2_wahwah_pi_P2b"),
    (("strobe", "qa", "qa", "drag", "pi", "P2"), "fig2_drag_pi_P2a"),
    (("strobe", "qa", "qb", "drag", "pi/2", "P2"), "figS2_drag_pi2_P2b"),
    (("strobe", "qa", "qb", "wahwah", "pi/2", "P2"), "figS2_wahwah_pi2_P2b"),
    (("leakage", "qa", "qb", "wahwah", "pi", ""), "figS3_pi_max_P2b"),
    (("leakage", "qa", "qb", "wahwah", "pi/2", ""), "figS3_pi2_max_P2b"),
    (("phase", "qa", "qb", "wahwah", "pi", ""), "phase_qb_wahwah_pi_deg"),
    (("phase", "qa", "qb", "wahwah", "pi/2", ""), "phase_qb_wahwah_pi2_deg"),
    (("phase", "qb", "qa", "drag", "pi", ""), "phase_qa_drag_pi_deg"),
    (("phase", "qb", "qa", "drag", "pi/2", ""), "phase_qa_drag_pi2_deg"),
    (("beta", "qa", "qa", "drag", "pi", ""), "beta_qa_drag_tg16_ns"),
    (("beta", "qb", "qb", "drag", "pi", ""), "beta_qb_drag_tg16_ns"),
]


def main(out: Path = HERE) -> None:
    """Write user_chip.csv, its sidecar and user_chip_truth.yaml into ``out``."""
    raw = load_device_file(DEVICE)
    design = supplement_values(raw, PERTURBATION)
    truth = {n: round(design[n] * (1 + d), 6) for n, d in PERTURBATION.items()}
    chip = with_parameters(raw, truth)
    run_cfg = deep_merge(load_yaml("config/config.yaml"), load_yaml("config/crowded30.yaml"))
    table = [r for r in run_cfg["pulses"]["table"] if r["bias_point"] == 1 and float(r["tg_ns"]) == 16.0]
    run = validate({"device": DEVICE, "bias_points": [1, 2], "gate_times_ns": [16], "pulses": {"table": table},
                    "calibration": {}, "numerics": {}, "stroboscopic": {}}, "config", "<schema>")
    m = Measurements(strobe={"bias_point": 1, "tg_ns": 16.0, **STROBE})
    cfg = measurement_config(run, m, [])
    setup = Setup(cfg["pulses"], cfg["numerics"], cfg["stroboscopic"], cfg["landscape"])
    values = measured_values(simulate(setup, chip, procedure_ends(setup, resolve(chip, 1)), (16.0,)), ideal_chain())
    rng = np.random.default_rng(SEED)
    played = {(r["target"], r["envelope"], r["theta"]): r for r in table}
    rows = []
    for (kind, target, transmon, env, theta, quantity), name in ROWS:
        sigma = SIGMA["phase" if kind == "phase" else "beta" if kind == "beta" else "population"]
        row = dict(zip(COLUMNS, [kind, target, transmon, env, theta, 1, 16, quantity] + [""] * 8))
        if kind != "beta":
            p = played[(target, env, theta)]
            if env == "wahwah":
                row.update(Am=p["Am"], fm_MHz=p["fm_MHz"])
            if kind != "leakage":
                row["beta_ns"] = p["beta_ns"]
        if kind == "strobe":
            row.update(n_pulses=STROBE["n_pulses"], phase_step_deg=STROBE["phase_step_deg"][theta])
        row.update(value=f"{values[name] + sigma * rng.standard_normal():.5g}", uncertainty=sigma,
                   source=f"simulated: {name} of the user chip + N(0, {sigma:g}) noise, seed {SEED}")
        rows.append(row)
    with open(out / "user_chip.csv", "w", newline="") as fh:
        fh.write("# The example user chip (config/measurements/examples/make_user_chip.py; truth: user_chip_truth.yaml)\n")
        writer = csv.DictWriter(fh, COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    (out / "user_chip.yaml").write_text(
        "# Sidecar of user_chip.csv (docs/modelling/measurements.md)\n" + yaml.safe_dump(
            {"description": "Synthetic user chip: crowded30 with the omega_01^a drive's couplings perturbed by "
                            + ", ".join(f"{n} {d:+.0%}" for n, d in PERTURBATION.items())
                            + f"; SPAM-corrected populations with Gaussian noise, seed {SEED}",
             "populations": "corrected", "device": DEVICE}, sort_keys=False))
    (out / "user_chip_truth.yaml").write_text(
        "# The couplings that made user_chip.csv (make_user_chip.py): crowded30's design values changed by\n"
        "# the perturbation (relative); `wahwah calibrate` should recover them within its intervals.\n"
        + yaml.safe_dump({"device": DEVICE, "seed": SEED, "design": design, "perturbation": PERTURBATION,
                          "truth": truth}, sort_keys=False))


if __name__ == "__main__":
    main()
