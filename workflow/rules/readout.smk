# Readout (issue 9): 1-2 DRAG pulses, the dispersive measurement model and its beta calibration,
# and the pulse tune-up sequence, at rb.bias_point. Settings: config `readout`
# (docs/modelling/readout.md).

RO = RUN["readout"]
RO_BIAS = RUN["rb"]["bias_point"]
RO_GATES = f"results/gates/bias{RO_BIAS}.csv"
RO_PULSES12 = "results/readout/pulses12.csv"
RO_TABLE = "results/tables/readout.csv"
RO_TUNEUP = "results/readout/tuneup.csv"


rule readout_pulses12:
    input:
        code=src("control/gates12"),
    output:
        RO_PULSES12,
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        bias_point=RO_BIAS,
        gate_times=RUN["gate_times_ns"],
        pulses={k: RUN["pulses"][k] for k in ("sigma_over_tg", "edge_offset")},
        numerics=RUN["numerics"],
        xtol=RUN["calibration"]["xtol"],
        beta_start=RO["beta12_start_ns"],
    log:
        "results/logs/readout/pulses12.log",
    benchmark:
        "results/benchmarks/readout_pulses12.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/readout_pulses12.py"


rule readout_calibration:
    input:
        correlation=NOISE_FIT,
        gates=RO_GATES,
        pulses12=RO_PULSES12,
        code=src("experiments/readout"),
    output:
        RO_TABLE,
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        bias_point=RO_BIAS,
        readout=RO,
    log:
        "results/logs/readout/calibration.log",
    benchmark:
        "results/benchmarks/readout_calibration.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/readout_calibration.py"


rule readout_tuneup:
    input:
        correlation=NOISE_FIT,
        gates=RO_GATES,
        pulses12=RO_PULSES12,
        table=RO_TABLE,
        code=src("experiments/readout"),
    output:
        RO_TUNEUP,
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        bias_point=RO_BIAS,
        readout=RO,
    log:
        "results/logs/readout/tuneup.log",
    benchmark:
        "results/benchmarks/readout_tuneup.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/readout_tuneup.py"


rule fig_tuneup:
    input:
        data=RO_TUNEUP,
        code=src("figures/style", "figures/tuneup"),
    output:
        pdf="results/figures/tuneup.pdf",
        png="results/figures/tuneup.png",
        csv="results/figures/tuneup.csv",
    log:
        "results/logs/figures/tuneup.log",
    script:
        "../scripts/fig_tuneup.py"


localrules:
    fig_tuneup,


ALL_TARGETS.extend([RO_PULSES12, RO_TABLE, RO_TUNEUP])
ALL_TARGETS.extend(expand("results/figures/tuneup.{ext}", ext=["pdf", "png", "csv"]))
