# Anatomy of the alternating-DRAG error (issue 19, §3): Q_b's error per step in alternating RB with Q_a DRAG pulses at
# the RB stage's main t_g and shortest alternating t_b, split into its parts from the stage's own superoperators.
# Part of the target `protocol`. Settings: config `protocol.anatomy` (docs/modelling/alt_drag_anatomy.md).

ANATOMY = PROTO["anatomy"]
ANATOMY_PAULI = RB["pauli_sets"][0]
ANATOMY_JOB = f"tg{RB_MAIN_TG:g}_{ANATOMY_PAULI}"


rule alt_drag_anatomy:
    input:
        correlation=NOISE_FIT,
        gates=f"results/rb/gates/tg{RB_MAIN_TG:g}.csv",
        coupling=RB_COUPLING,
        decays=f"results/rb/decays/{ANATOMY_JOB}.npz",
        sequences=f"results/rb/sequences/{ANATOMY_PAULI}.npz",
        exact=f"results/rb/exact/{ANATOMY_JOB}.csv",
        exact_decays=f"results/rb/exact/decays_{ANATOMY_JOB}.csv",
        code=src("analysis/anatomy", "experiments/anatomy", "experiments/protocol", "experiments/virtualz"),
    output:
        table="results/tables/alt_drag_anatomy.csv",
        curves="results/anatomy/alt_drag_curves.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        anatomy=ANATOMY,
        train={k: RUN["stroboscopic"][k] for k in ("n_pulses", "buffer_ns", "phase_step_deg")},
        tg=RB_MAIN_TG,
        pauli_set=ANATOMY_PAULI,
    threads: 1
    resources:
        mem_mb=2000,
        runtime=15,
    log:
        "results/logs/anatomy/alt_drag_anatomy.log",
    benchmark:
        "results/benchmarks/alt_drag_anatomy.tsv"
    script:
        "../scripts/alt_drag_anatomy.py"


rule fig_alt_drag_anatomy:
    input:
        table="results/tables/alt_drag_anatomy.csv",
        curves="results/anatomy/alt_drag_curves.csv",
        code=src("figures/anatomy"),
    output:
        pdf="results/figures/alt_drag_anatomy.pdf",
        png="results/figures/alt_drag_anatomy.png",
        csv="results/figures/alt_drag_anatomy.csv",
    log:
        "results/logs/figures/alt_drag_anatomy.log",
    script:
        "../scripts/fig_alt_drag_anatomy.py"


localrules:
    fig_alt_drag_anatomy,


PROTOCOL_FULL.extend(["results/tables/alt_drag_anatomy.csv"])
PROTOCOL_FULL.extend(expand("results/figures/alt_drag_anatomy.{ext}", ext=["pdf", "png", "csv"]))
