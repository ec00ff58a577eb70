# Device model per bias point, and calibrated gates (A_theta, beta) with waveforms.


rule device_model:
    input:
        device=RUN["device"],
        code=src("physics/device", "report/device_summary"),
    output:
        "results/device/bias{bias}.json",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        levels=RUN["numerics"]["levels"],
    log:
        "results/logs/device_model/bias{bias}.log",
    script:
        "../scripts/device_model.py"


rule calibrate_gates:
    input:
        device="results/device/bias{bias}.json",
        code=src("control/gateset"),
    output:
        gates="results/gates/bias{bias}.csv",
        waveforms="results/waveforms/bias{bias}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        gate_times_ns=RUN["gate_times_ns"],
        pulses=lambda wc: pulses_for_bias(wc.bias),
        calibration=RUN["calibration"],
        numerics=RUN["numerics"],
    log:
        "results/logs/calibrate_gates/bias{bias}.log",
    benchmark:
        "results/benchmarks/calibrate_gates_bias{bias}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/calibrate_gates.py"


rule gates_table:
    input:
        expand("results/gates/bias{bias}.csv", bias=BIAS_POINTS),
    output:
        "results/tables/gates.csv",
    log:
        "results/logs/gates_table.log",
    script:
        "../scripts/concat_tables.py"


# seconds of work: they run beside Snakemake, never through a cluster's queue
localrules:
    device_model,
    gates_table,


ALL_TARGETS.extend(["results/tables/gates.csv"])
ALL_TARGETS.extend(expand("results/waveforms/bias{bias}.csv", bias=BIAS_POINTS))
