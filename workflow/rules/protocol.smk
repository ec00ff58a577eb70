# The RB number as the experiment measured it (issue 19): exact leakage rates and decay eigenvalues beside
# every fit (§1), the paper's protocol repeated (§2). Settings: config `rb` and `protocol`
# (docs/modelling/rb.md, "The paper's protocol, repeated").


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


# §2: the paper's protocol repeated. Variant `run` (the default run, protocol.repeats) and `full` (target
# `protocol`, protocol.full); both at the RB stage's main t_g and shortest t_b of each case.
PROTO = RUN["protocol"]
PROTO_VARIANTS = {"run": {"repeats": PROTO["repeats"], "pauli_sets": PROTO["pauli_sets"], "shots": PROTO["shots"]},
                  "full": PROTO["full"]}
PROTO_TG = f"{RB_MAIN_TG:g}"


# The full study also runs under the inference stage's posterior mean (protocol.full.models: calibrated,
# beside the supplement's model; the run's own model is always the rule protocol_repeat).
PROTO_POSTERIOR = RUN["model"] == "supplement" and "calibrated" in PROTO["full"]["models"]


def protocol_jobs(variant):
    v = PROTO_VARIANTS[variant]
    jobs = expand(f"results/protocol/{variant}/{{case}}_{{pauli}}.csv", case=PROTO["cases"], pauli=v["pauli_sets"])
    if variant == "full" and PROTO_POSTERIOR:
        jobs += expand(f"results/protocol/{variant}/calibrated/{{case}}_{{pauli}}.csv", case=PROTO["cases"],
                       pauli=v["pauli_sets"])
    return jobs


rule protocol_repeat:
    input:
        correlation=NOISE_FIT,
        gates=f"results/rb/gates/tg{PROTO_TG}.csv",
        coupling=RB_COUPLING,
        exact=f"results/rb/exact/tg{PROTO_TG}_{{pauli}}.csv",
        code=src("experiments/protocol", "analysis/protocol", "experiments/virtualz"),
    output:
        "results/protocol/{variant}/{case}_{pauli}.csv",
    wildcard_constraints:
        variant="run|full",
        case="|".join(PROTO["cases"]),
        pauli="experiment|corrected",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        protocol={k: v for k, v in PROTO.items() if k != "full"},
        tg=RB_MAIN_TG,
        repeats=lambda wc: PROTO_VARIANTS[wc.variant]["repeats"],
        shots=lambda wc: PROTO_VARIANTS[wc.variant]["shots"],
        posterior_mean=False,
        device_model=RUN["model"],
        cfg={},
    threads: 1
    resources:
        mem_mb=4000,
        runtime=30,
    log:
        "results/logs/protocol/{variant}_{case}_{pauli}.log",
    benchmark:
        "results/benchmarks/protocol_{variant}_{case}_{pauli}.tsv"
    script:
        "../scripts/protocol_repeat.py"


if PROTO_POSTERIOR:

    use rule protocol_repeat as protocol_repeat_calibrated with:
        input:
            posterior="results/inference/posterior.json",
            correlation=NOISE_FIT,
            code=src("experiments/protocol", "analysis/protocol", "experiments/predictive", "analysis/leakage_rates"),
        output:
            "results/protocol/{variant}/calibrated/{case}_{pauli}.csv",
        params:
            device=SUPPLEMENT_DEVICE["device"],
            overrides=SUPPLEMENT_DEVICE["device_overrides"],
            numerics=RUN["numerics"],
            settings=DEC,
            rb=RB,
            protocol={k: v for k, v in PROTO.items() if k != "full"},
            tg=RB_MAIN_TG,
            repeats=lambda wc: PROTO_VARIANTS[wc.variant]["repeats"],
            shots=lambda wc: PROTO_VARIANTS[wc.variant]["shots"],
            posterior_mean=True,
            device_model="calibrated",
            cfg={k: RUN[k] for k in ("pulses", "numerics", "calibration", "rb")},
        log:
            "results/logs/protocol/{variant}_calibrated_{case}_{pauli}.log",
        benchmark:
            "results/benchmarks/protocol_{variant}_calibrated_{case}_{pauli}.tsv"


rule protocol_tables_run:
    input:
        repeats=protocol_jobs("run"),
        code=src("analysis/protocol"),
    output:
        distribution="results/tables/estimator_distribution.csv",
        summary="results/tables/estimator_summary.csv",
    params:
        protocol=PROTO,
        repeats=PROTO_VARIANTS["run"]["repeats"],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/protocol/tables_run.log",
    script:
        "../scripts/protocol_tables.py"


use rule protocol_tables_run as protocol_tables_full with:
    input:
        repeats=protocol_jobs("full"),
        code=src("analysis/protocol"),
    output:
        distribution="results/protocol/full/estimator_distribution.csv",
        summary="results/protocol/full/estimator_summary.csv",
    params:
        protocol=PROTO,
        repeats=PROTO_VARIANTS["full"]["repeats"],
    log:
        "results/logs/protocol/tables_full.log",


rule fig_estimator_distribution:
    input:
        distribution=lambda wc: ("results/tables" if wc.fig == "estimator_distribution"
                                 else "results/protocol/full") + "/estimator_distribution.csv",
        code=src("figures/protocol"),
    output:
        pdf="results/figures/{fig}.pdf",
        png="results/figures/{fig}.png",
        csv="results/figures/{fig}.csv",
    wildcard_constraints:
        fig="estimator_distribution|estimator_distribution_full",
    params:
        shots=lambda wc: PROTO_VARIANTS["run" if wc.fig == "estimator_distribution" else "full"]["shots"][0],
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    log:
        "results/logs/figures/{fig}.log",
    script:
        "../scripts/fig_estimator_distribution.py"


localrules:
    fig_estimator_distribution,


PROTOCOL_FULL = ["results/protocol/full/estimator_distribution.csv", "results/protocol/full/estimator_summary.csv"]
PROTOCOL_FULL += expand("results/figures/estimator_distribution_full.{ext}", ext=["pdf", "png", "csv"])

# The target `protocol` (all of §2-§4) is defined in the Snakefile, after every stage has added to
# PROTOCOL_FULL.


ALL_TARGETS.extend(["results/tables/estimator_distribution.csv", "results/tables/estimator_summary.csv"])
ALL_TARGETS.extend(expand("results/figures/estimator_distribution.{ext}", ext=["pdf", "png", "csv"]))
