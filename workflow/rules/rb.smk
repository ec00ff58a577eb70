# Randomized benchmarking (Figs. 3, S4): sequences, the RB gate set with its virtual-Z phases,
# pulse-level simulation per (t_g, Pauli set), fits, tables, figures, scorecard rows.
# Settings: config `rb` (docs/modelling/rb.md).

RB = RUN["rb"]
RB_TG = [f"{float(t):g}" for t in RB["gate_times_ns"]]
RB_JOBS = [f"tg{tg}_{ps}" for tg in RB_TG for ps in RB["pauli_sets"]]
RB_GATES = f"results/gates/bias{RB['bias_point']}.csv"
RB_COUPLING = "results/decoherence/qb_drive_coupling.json"


wildcard_constraints:
    pauli="experiment|corrected",


rule rb_sequences:
    input:
        code=src("experiments/rb_sequences"),
    output:
        table="results/rb/sequences/{pauli}.csv",
        arrays="results/rb/sequences/{pauli}.npz",
    params:
        rb=RB,
        shortest_step=min(float(t) for t in RB["gate_times_ns"]) + RB["standard"]["tb_min_ns"],
    log:
        "results/logs/rb/sequences_{pauli}.log",
    benchmark:
        "results/benchmarks/rb_sequences_{pauli}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/rb_sequences.py"


rule rb_noise:
    input:
        gates=RB_GATES,
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        code=src("experiments/rb", "analysis/rb", "analysis/noise"),
    output:
        scan="results/rb/noise_scan.csv",
        fit="results/decoherence/correlation_time.json",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        tg=16.0 if 16.0 in [float(t) for t in RB["gate_times_ns"]] else float(RB["gate_times_ns"][0]),
    log:
        "results/logs/rb/noise.log",
    benchmark:
        "results/benchmarks/rb_noise.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/rb_noise.py"


rule rb_gates:
    input:
        correlation=NOISE_FIT,
        gates=RB_GATES,
        optima="results/tables/wahwah_optima.csv",
        coupling=RB_COUPLING,
        code=src("control/gateset", "experiments/virtualz"),
    output:
        gates="results/rb/gates/tg{tg}.csv",
        points="results/rb/gates/operating_points_tg{tg}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        cfg={k: RUN[k] for k in ("pulses", "numerics", "calibration")},
        rb=RB,
        n_pulses=RUN["landscape"]["n_pulses"],
    log:
        "results/logs/rb/gates_tg{tg}.log",
    benchmark:
        "results/benchmarks/rb_gates_tg{tg}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/rb_gates.py"


rule rb_simulate:
    input:
        correlation=NOISE_FIT,
        gates="results/rb/gates/tg{tg}.csv",
        sequences="results/rb/sequences/{pauli}.npz",
        coupling=RB_COUPLING,
        code=src("control/gateset", "experiments/rb"),
    output:
        decays="results/rb/decays/tg{tg}_{pauli}.csv",
        arrays="results/rb/decays/tg{tg}_{pauli}.npz",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
    log:
        "results/logs/rb/simulate_tg{tg}_{pauli}.log",
    benchmark:
        "results/benchmarks/rb_simulate_tg{tg}_{pauli}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/rb_simulate.py"


rule rb_fit:
    input:
        arrays="results/rb/decays/tg{tg}_{pauli}.npz",
        code=src("analysis/rb"),
    output:
        "results/rb/fits/tg{tg}_{pauli}.csv",
    params:
        rb=RB,
    log:
        "results/logs/rb/fit_tg{tg}_{pauli}.log",
    benchmark:
        "results/benchmarks/rb_fit_tg{tg}_{pauli}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/rb_fit.py"


rule rb_tables:
    input:
        decays=expand("results/rb/decays/{job}.csv", job=RB_JOBS),
        fits=expand("results/rb/fits/{job}.csv", job=RB_JOBS),
        gates=expand("results/rb/gates/tg{tg}.csv", tg=RB_TG),
        points=expand("results/rb/gates/operating_points_tg{tg}.csv", tg=RB_TG),
        code=src("analysis/rb"),
    output:
        decays="results/rb/decays.csv",
        eps="results/tables/rb_eps.csv",
        extrapolation="results/tables/rb_extrapolation.csv",
        gates="results/tables/rb_gates.csv",
        points="results/tables/rb_operating_points.csv",
    params:
        rb=RB,
    log:
        "results/logs/rb/tables.log",
    script:
        "../scripts/rb_tables.py"


ALL_TARGETS.extend(["results/rb/decays.csv", "results/tables/rb_eps.csv", "results/tables/rb_extrapolation.csv",
                    "results/tables/rb_gates.csv", "results/tables/rb_operating_points.csv"])
ALL_TARGETS.extend(expand("results/rb/sequences/{pauli}.csv", pauli=RB["pauli_sets"]))


RB_MAIN_TG = 16.0 if 16.0 in [float(t) for t in RB["gate_times_ns"]] else float(RB["gate_times_ns"][0])
RB_S4_TG = [float(t) for t in RB["gate_times_ns"] if float(t) != RB_MAIN_TG]
RB_FIGURES = ["fig3", "rb_decays", "rb_budget", "rb_noise"] + (["figS4"] if RB_S4_TG else [])


rule rb_budget:
    input:
        correlation=NOISE_FIT,
        gates=f"results/rb/gates/tg{RB_MAIN_TG:g}.csv",
        sequences=f"results/rb/sequences/{RB['pauli_sets'][0]}.npz",
        coupling=RB_COUPLING,
        code=src("experiments/rb", "analysis/rb"),
    output:
        "results/tables/rb_budget.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        tg=RB_MAIN_TG,
        pauli_set=RB["pauli_sets"][0],
    log:
        "results/logs/rb/budget.log",
    benchmark:
        "results/benchmarks/rb_budget.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/rb_budget.py"


rule fig_rb:
    input:
        eps="results/tables/rb_eps.csv",
        extrapolation="results/tables/rb_extrapolation.csv",
        decays="results/rb/decays.csv",
        budget="results/tables/rb_budget.csv",
        noise="results/rb/noise_scan.csv",
        noise_fit="results/decoherence/correlation_time.json",
        code=src("figures/rb"),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="fig3|figS4|rb_decays|rb_budget|rb_noise",
    params:
        gate_times=lambda wc: [RB_MAIN_TG] if wc.fig != "figS4" else RB_S4_TG,
        pauli_sets=RB["pauli_sets"],
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_rb.py"


rule scorecard_rb:
    input:
        eps="results/tables/rb_eps.csv",
        extrapolation="results/tables/rb_extrapolation.csv",
        noise_fit="results/decoherence/correlation_time.json",
        sampling="results/tables/estimator_summary.csv",  # the paper's protocol repeated (protocol.smk)
        code=src("report/scorecard"),
    output:
        "results/tables/scorecard/rb.csv",
    params:
        main_tg=RB_MAIN_TG,
        fitted=DEC["correlation_time_us"]["qb"] == "fitted",
        pauli_set=RB["pauli_sets"][0],
    log:
        "results/logs/scorecard/rb.log",
    script:
        "../scripts/scorecard_rb.py"


localrules:
    fig_rb,
    rb_tables,
    scorecard_rb,


SCORECARD_PARTS.append("results/tables/scorecard/rb.csv")
ALL_TARGETS.extend(expand("results/figures/{fig}.{ext}", fig=RB_FIGURES, ext=["pdf", "png", "csv"]))
