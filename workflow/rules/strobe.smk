# Stroboscopic level populations during four Q_a pulses (Figs. 2 and S2).


rule stroboscopic:
    input:
        gates=f"results/gates/bias{RUN['stroboscopic']['bias_point']}.csv",
        code=src("control/gateset", "experiments/strobe"),
    output:
        "results/strobe/{theta}.csv",
    params:
        device=RUN["device"],
        overrides=RUN["device_overrides"],
        strobe={k: v for k, v in RUN["stroboscopic"].items() if k != "phase_step_deg"},
        phase_step_deg=lambda wc: RUN["stroboscopic"]["phase_step_deg"][THETA_FILES[wc.theta]],
        numerics=RUN["numerics"],
        theta=lambda wc: THETA_FILES[wc.theta],
    log:
        "results/logs/stroboscopic/{theta}.log",
    benchmark:
        "results/benchmarks/stroboscopic_{theta}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/stroboscopic.py"
