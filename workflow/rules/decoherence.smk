# Open-system engine: gate superoperators (cached), Ramsey/echo (Table S2), virtual-Z
# calibration and true idling. Settings: config `decoherence` (docs/modelling/decoherence.md).

DEC = RUN["decoherence"]
DEC_GATES = f"results/gates/bias{DEC['bias_point']}.csv"
DEC_SUPEROPS = f"results/superops/bias{DEC['bias_point']}.csv"
DEC_OPTIMA = DEC["virtual_z"]["optima_table"]
ENGINE = ("physics/engine", "control/gateset")
# A fitted correlation time (decoherence.correlation_time_us: fitted) comes from the RB stage's noise fit.
NOISE_FIT = ["results/decoherence/correlation_time.json"] if "fitted" in DEC["correlation_time_us"].values() else []


rule superops:
    input:
        correlation=NOISE_FIT,
        gates="results/gates/bias{bias}.csv",
        code=src(*ENGINE),
    output:
        "results/superops/bias{bias}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
    log:
        "results/logs/superops/bias{bias}.log",
    benchmark:
        "results/benchmarks/superops_bias{bias}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/superops.py"


rule coherence:
    input:
        correlation=NOISE_FIT,
        gates=DEC_GATES,
        superops=DEC_SUPEROPS,
        code=src(*ENGINE, "analysis/coherence"),
    output:
        traces="results/decoherence/coherence.csv",
        t2="results/tables/t2.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
    log:
        "results/logs/decoherence/coherence.log",
    benchmark:
        "results/benchmarks/coherence.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/coherence.py"


rule virtual_z:
    input:
        correlation=NOISE_FIT,
        gates=DEC_GATES,
        superops=DEC_SUPEROPS,
        optima=[DEC_OPTIMA] if DEC_OPTIMA else [],
        posterior=["results/inference/posterior.json"] if DEC["virtual_z"]["qb_drive_coupling_to_qa"] == "fitted" else [],
        code=src(*ENGINE, "experiments/virtualz"),
    output:
        table="results/tables/virtual_z.csv",
        traces="results/decoherence/virtual_z_traces.csv",
        scan="results/decoherence/qa_phase_vs_coupling.csv",
        coupling="results/decoherence/qb_drive_coupling.json",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        pulses=RUN["pulses"],
        settings=DEC,
    log:
        "results/logs/decoherence/virtual_z.log",
    benchmark:
        "results/benchmarks/virtual_z.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/virtual_z.py"


rule idling:
    input:
        correlation=NOISE_FIT,
        code=src(*ENGINE, "analysis/idling"),
    output:
        "results/decoherence/idling.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
    log:
        "results/logs/decoherence/idling.log",
    benchmark:
        "results/benchmarks/idling.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/idling.py"


DEC_FIGURE_INPUTS = {
    "coherence": {"traces": "results/decoherence/coherence.csv", "t2": "results/tables/t2.csv"},
    "virtual_z": {"traces": "results/decoherence/virtual_z_traces.csv", "table": "results/tables/virtual_z.csv",
                  "scan": "results/decoherence/qa_phase_vs_coupling.csv",
                  "coupling": "results/decoherence/qb_drive_coupling.json"},
    "idle_model": {"data": "results/decoherence/idling.csv"},
}
DEC_FIGURE_CODE = {"coherence": "figures/coherence", "virtual_z": "figures/virtual_z", "idle_model": "figures/idle_model"}


rule fig_decoherence:
    input:
        unpack(lambda wc: DEC_FIGURE_INPUTS[wc.fig]),
        code=lambda wc: src("figures/style", DEC_FIGURE_CODE[wc.fig]),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="|".join(DEC_FIGURE_INPUTS),
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_decoherence.py"


rule scorecard_decoherence:
    input:
        t2="results/tables/t2.csv",
        table="results/tables/virtual_z.csv",
        coupling="results/decoherence/qb_drive_coupling.json",
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/decoherence.csv",
    log:
        "results/logs/scorecard/decoherence.log",
    script:
        "../scripts/scorecard_decoherence.py"


localrules:
    fig_decoherence,
    scorecard_decoherence,


SCORECARD_PARTS.append("results/tables/scorecard/decoherence.csv")
ALL_TARGETS.extend(expand("results/superops/bias{bias}.csv", bias=BIAS_POINTS))
ALL_TARGETS.extend(expand("results/figures/{fig}.{ext}", fig=list(DEC_FIGURE_INPUTS), ext=["pdf", "png", "csv"]))
ALL_TARGETS.extend(["results/tables/virtual_z.csv", "results/tables/t2.csv"])
