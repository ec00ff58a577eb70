# The RB number as the experiment measured it (issue 19): exact leakage rates and decay eigenvalues beside
# every fit (§1), the paper's protocol repeated (§2). Settings: config `rb` and `protocol`
# (config/README.md, "RB: exact quantities and the paper's protocol").


rule rb_exact:
    input:
        correlation=NOISE_FIT,
        gates="results/rb/gates/tg{tg}.csv",
        coupling=RB_COUPLING,
        fits="results/rb/fits/tg{tg}_{pauli}.csv",  # after the simulation: its superoperators are cached
        code=src("analysis/leakage_rates", "experiments/virtualz"),
    output:
        exact="results/rb/exact/tg{tg}_{pauli}.csv",
        decays="results/rb/exact/decays_tg{tg}_{pauli}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
    threads: 1
    resources:
        mem_mb=2000,
        runtime=15,
    log:
        "results/logs/rb/exact_tg{tg}_{pauli}.log",
    benchmark:
        "results/benchmarks/rb_exact_tg{tg}_{pauli}.tsv"
    script:
        "../scripts/rb_exact.py"


rule rb_leakage_rates:
    input:
        exact=expand("results/rb/exact/tg{job}.csv", job=[j[2:] for j in RB_JOBS]),
        decays=expand("results/rb/exact/decays_tg{job}.csv", job=[j[2:] for j in RB_JOBS]),
        fits=expand("results/rb/fits/{job}.csv", job=RB_JOBS),
        code=src("analysis/leakage_rates"),
    output:
        table="results/tables/rb_leakage_rates.csv",
        decays="results/rb/exact_decays.csv",
    params:
        rb=RB,
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/rb/leakage_rates.log",
    script:
        "../scripts/rb_leakage_rates.py"


rule fig_rb_leakage_rates:
    input:
        table="results/tables/rb_leakage_rates.csv",
        code=src("figures/leakage_rates"),
    output:
        pdf="results/figures/rb_leakage_rates.pdf",
        png="results/figures/rb_leakage_rates.png",
        csv="results/figures/rb_leakage_rates.csv",
    params:
        tg=RB_MAIN_TG,
        pauli_set=RB["pauli_sets"][0],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/figures/rb_leakage_rates.log",
    script:
        "../scripts/fig_leakage_rates.py"


localrules:
    fig_rb_leakage_rates,


ALL_TARGETS.extend(["results/tables/rb_leakage_rates.csv", "results/rb/exact_decays.csv"])
ALL_TARGETS.extend(expand("results/figures/rb_leakage_rates.{ext}", ext=["pdf", "png", "csv"]))
