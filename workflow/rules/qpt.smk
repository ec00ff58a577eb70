# Process tomography of idling Q_b (Figs. 4, S5): simulation per t_g (all scenarios), readout and
# inversion (least squares, CPTP, exact), tables, figures and scorecard rows.
# Settings: config `qpt` (docs/modelling/qpt.md).

QPT = RUN["qpt"]
QPT_TG = [f"{float(t):g}" for t in QPT["gate_times_ns"]]


rule qpt_simulate:
    input:
        correlation=NOISE_FIT,
        gates=RB_GATES,
        rb_gates="results/rb/gates/tg{tg}.csv",
        pulses12="results/readout/pulses12.csv",
        coupling=RB_COUPLING,
        code=src("experiments/qpt"),
    output:
        "results/qpt/raw_tg{tg}.npz",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        qpt=QPT,
        rb=RB,
    log:
        "results/logs/qpt/simulate_tg{tg}.log",
    benchmark:
        "results/benchmarks/qpt_simulate_tg{tg}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/qpt_simulate.py"


rule qpt_analyse:
    input:
        raw="results/qpt/raw_tg{tg}.npz",
        readout="results/tables/readout.csv",
        t2="results/tables/t2.csv",
        code=src("analysis/qpt", "physics/readout"),
    output:
        table="results/qpt/qpt_tg{tg}.csv",
        ptm="results/qpt/ptm_tg{tg}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        bias_point=RB["bias_point"],
        qpt=QPT,
    log:
        "results/logs/qpt/analyse_tg{tg}.log",
    benchmark:
        "results/benchmarks/qpt_analyse_tg{tg}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/qpt_analyse.py"


rule qpt_tables:
    input:
        tables=expand("results/qpt/qpt_tg{tg}.csv", tg=QPT_TG),
        ptm=expand("results/qpt/ptm_tg{tg}.csv", tg=QPT_TG),
    output:
        table="results/tables/qpt.csv",
        ptm="results/qpt/ptm.csv",
    log:
        "results/logs/qpt/tables.log",
    script:
        "../scripts/qpt_tables.py"


rule fig_qpt:
    input:
        table="results/tables/qpt.csv",
        ptm="results/qpt/ptm.csv",
        code=src("figures/qpt"),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="fig4|figS5|qpt_ptm",
    params:
        heatmap_t_idle_us=QPT["heatmap_t_idle_us"],
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_qpt.py"


rule scorecard_qpt:
    input:
        table="results/tables/qpt.csv",
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/qpt.csv",
    log:
        "results/logs/scorecard/qpt.log",
    script:
        "../scripts/scorecard_qpt.py"


localrules:
    fig_qpt,
    qpt_tables,
    scorecard_qpt,


SCORECARD_PARTS.append("results/tables/scorecard/qpt.csv")
ALL_TARGETS.extend(["results/tables/qpt.csv", "results/qpt/ptm.csv"])
ALL_TARGETS.extend(expand("results/figures/{fig}.{ext}", fig=["fig4", "figS5", "qpt_ptm"], ext=["pdf", "png", "csv"]))


QPT_BUDGET = QPT["budget"]


rule qpt_budget:
    input:
        correlation=NOISE_FIT,
        rb_gates=[f"results/rb/gates/tg{float(t):g}.csv" for t in QPT_BUDGET["gate_times_ns"]],
        coupling=RB_COUPLING,
        code=src("experiments/qpt_budget", "analysis/qpt_budget"),
    output:
        "results/tables/qpt_budget.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        qpt=QPT,
        rb=RB,
    log:
        "results/logs/qpt/budget.log",
    benchmark:
        "results/benchmarks/qpt_budget.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/qpt_budget.py"


rule fig_qpt_budget:
    input:
        budget="results/tables/qpt_budget.csv",
        code=src("figures/qpt"),
    output:
        pdf="results/figures/qpt_budget.pdf",
        png="results/figures/qpt_budget.png",
        csv="results/figures/qpt_budget.csv",
    log:
        "results/logs/figures/qpt_budget.log",
    script:
        "../scripts/fig_qpt.py"


localrules:
    fig_qpt_budget,


ALL_TARGETS.append("results/tables/qpt_budget.csv")
ALL_TARGETS.extend(expand("results/figures/qpt_budget.{ext}", ext=["pdf", "png", "csv"]))
