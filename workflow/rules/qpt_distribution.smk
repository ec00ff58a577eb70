# The paper's QPT protocol repeated with fresh seeds (issue 19, §4): the sampling distribution of
# F_gate(Q_a RB) - F_gate(true idle) of Q_b. Part of the target `protocol` (PROTOCOL_FULL).
# Settings: config `qpt.distribution` (docs/modelling/qpt_distribution.md).

QPT_DIST = QPT["distribution"]
QPT_DIST_TG = f"{float(QPT_DIST['tg_ns']):g}"
QPT_DIST_JOBS = [("true_idle", "none"), ("drag_rb", RB["drag_parameters"])] + [
    ("wahwah_rb", w) for w in QPT["wahwah_parameters"]]


rule qpt_distribution_repeat:
    input:
        correlation=NOISE_FIT,
        gates=RB_GATES,
        rb_gates=f"results/rb/gates/tg{QPT_DIST_TG}.csv",
        pulses12="results/readout/pulses12.csv",
        readout="results/tables/readout.csv",
        coupling=RB_COUPLING,
        code=src("experiments/qpt_distribution", "analysis/qpt_distribution", "physics/readout"),
    output:
        "results/protocol/qpt/{scenario}-{parameters}.csv",
    wildcard_constraints:
        scenario="true_idle|drag_rb|wahwah_rb",
        parameters="none|calibrated|paper|optimised",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        qpt={k: v for k, v in QPT.items() if k != "budget"},
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    log:
        "results/logs/protocol/qpt_{scenario}-{parameters}.log",
    benchmark:
        "results/benchmarks/qpt_distribution_{scenario}-{parameters}.tsv"
    script:
        "../scripts/qpt_distribution.py"


rule qpt_distribution_tables:
    input:
        repeats=[f"results/protocol/qpt/{s}-{p}.csv" for s, p in QPT_DIST_JOBS],
        code=src("analysis/qpt_distribution"),
    output:
        distribution="results/tables/qpt_distribution.csv",
        summary="results/tables/qpt_distribution_summary.csv",
    params:
        distribution=QPT_DIST,
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/protocol/qpt_distribution_tables.log",
    script:
        "../scripts/qpt_distribution_tables.py"


rule fig_qpt_distribution:
    input:
        distribution="results/tables/qpt_distribution.csv",
        summary="results/tables/qpt_distribution_summary.csv",
        code=src("figures/qpt_distribution"),
    output:
        pdf="results/figures/qpt_distribution.pdf",
        png="results/figures/qpt_distribution.png",
        csv="results/figures/qpt_distribution.csv",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/figures/qpt_distribution.log",
    script:
        "../scripts/fig_qpt_distribution.py"


# The QPT scorecard rows with the sampling percentile of the paper's "indistinguishable" (the grid-mean dF of the
# paper's estimator): built, and put in the scorecard instead of the plain QPT rows, only where the protocol
# outputs are part of the run (protocol.full.enabled); otherwise `protocol` builds it beside the scorecard.
rule scorecard_qpt_sampling:
    input:
        rows="results/tables/scorecard/qpt.csv",
        summary="results/tables/qpt_distribution_summary.csv",
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/qpt_sampling.csv",
    params:
        tg=float(QPT_DIST["tg_ns"]),
    log:
        "results/logs/scorecard/qpt_sampling.log",
    script:
        "../scripts/scorecard_qpt_sampling.py"


localrules:
    fig_qpt_distribution,
    scorecard_qpt_sampling,


PROTOCOL_FULL.extend(["results/tables/qpt_distribution.csv", "results/tables/qpt_distribution_summary.csv",
                      "results/tables/scorecard/qpt_sampling.csv"])
PROTOCOL_FULL.extend(expand("results/figures/qpt_distribution.{ext}", ext=["pdf", "png", "csv"]))
if PROTO["full"]["enabled"]:
    SCORECARD_PARTS[SCORECARD_PARTS.index("results/tables/scorecard/qpt.csv")] = "results/tables/scorecard/qpt_sampling.csv"
