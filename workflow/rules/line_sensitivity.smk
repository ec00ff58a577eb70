# Line distortion's sensitivity (issue 20 §2): the training observables and the held-out numbers at the
# calibrated posterior mean with every pulse through the drive line at each bandwidth of
# `inference.model_comparison.line_bandwidths_MHz` (docs/modelling/model_comparison.md). Target `adequacy`.


rule line_sensitivity:
    input:
        readout="results/tables/readout.csv",
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        pulses12="results/readout/pulses12.csv",
        posterior="results/inference/posterior.json",
        correlation=NOISE_FIT,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("analysis/line_sensitivity", "experiments/predictive", "physics/awg"),
    output:
        "results/tables/line_sensitivity.csv",
    params:
        device=SUPPLEMENT_DEVICE["device"],
        overrides=SUPPLEMENT_DEVICE["device_overrides"],
        cfg={**LOO_CFG, **{k: RUN[k] for k in ("calibration", "rb", "qpt")}},
        settings=DEC,
    log:
        "results/logs/inference/line_sensitivity.log",
    benchmark:
        "results/benchmarks/line_sensitivity.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=15,
    script:
        "../scripts/line_sensitivity.py"


ADEQUACY.append("results/tables/line_sensitivity.csv")
if MC["enabled"] and RUN["inference"]["enabled"]:  # as the comparison itself (the smoke config builds it)
    ALL_TARGETS.append("results/tables/line_sensitivity.csv")
