# Beyond the paper: a chip of N transmons on one feedline (docs/modelling/chip.md).
# The collision map of every drive and spectator, pulses that protect several spectators at once, and
# simultaneous gates and RB of a pair, on the chip's own device file (chip.device). Not part of
# `rule all` unless chip.enabled:  snakemake --cores 2 chip
CHIP = RUN["chip"]
CHIP_TARGETS = []  # each part below adds what the target builds


# --- collision map and multi-spectator design ------------------------------------------------
# One job per drive (its designs and their leakage on every spectator, control/chip.py), then the
# tables (collisions, designs, multi-spectator gains) and figure chip_map (docs/modelling/chip.md).
# Settings: chip.collisions, chip.design, and the landscape probe, pulses, numerics and optimal
# sections (experiments.chip.settings_of).
from wahwah.config.devicefile import load_device_file
from wahwah.experiments.chip import settings_of as chip_settings_of

CHIP_SETTINGS = chip_settings_of(RUN)
_CHIP_RAW = load_device_file(CHIP["device"])
CHIP_DRIVES = [k for k in _CHIP_RAW["transmons"] if k in _CHIP_RAW["drives"]]  # as control.chip.drives
CHIP_TARGETS += [
    "results/chip/collisions.csv",
    "results/chip/designs.csv",
    "results/chip/multi_spectator.csv",
    *expand("results/figures/chip_map.{ext}", ext=["pdf", "png", "csv"]),
]


rule chip_collisions_drive:
    input:
        device=CHIP["device"],
        code=src("experiments/chip"),
    output:
        table="results/chip/drives/{drive}.csv",
        designs="results/chip/drives/{drive}_designs.csv",
    wildcard_constraints:
        drive="|".join(CHIP_DRIVES),
    params:
        device=CHIP["device"],
        bias_point=CHIP["bias_point"],
        settings=CHIP_SETTINGS,
    log:
        "results/logs/chip/collisions_{drive}.log",
    benchmark:
        "results/benchmarks/chip_collisions_{drive}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/chip_collisions.py"


rule chip_collisions:
    input:
        tables=expand("results/chip/drives/{drive}.csv", drive=CHIP_DRIVES),
        designs=expand("results/chip/drives/{drive}_designs.csv", drive=CHIP_DRIVES),
        code=src("experiments/chip"),
    output:
        table="results/chip/collisions.csv",
        designs="results/chip/designs.csv",
        gains="results/chip/multi_spectator.csv",
    log:
        "results/logs/chip/collisions.log",
    benchmark:
        "results/benchmarks/chip_collisions.tsv"
    script:
        "../scripts/chip_tables.py"


rule fig_chip_map:
    input:
        table="results/chip/collisions.csv",
        code=src("figures/chip_map"),
    output:
        pdf="results/figures/chip_map.pdf",
        png="results/figures/chip_map.png",
        csv="results/figures/chip_map.csv",
    params:
        theta=CHIP_SETTINGS["collisions"]["thetas"][0],
        endangered_P2=CHIP_SETTINGS["collisions"]["endangered_P2"],
    log:
        "results/logs/chip/fig_chip_map.log",
    benchmark:
        "results/benchmarks/fig_chip_map.tsv"
    script:
        "../scripts/fig_chip_map.py"


localrules:
    chip_collisions,
    fig_chip_map,


# --- simultaneous gates and simultaneous RB --------------------------------------------------
# The pair's pulses calibrated on the chip device, their errors alone and both at once (results/chip/
# simultaneous_gates.csv), and standard, alternating and simultaneous RB on the open-system engine with the
# RB stage's noise, sequences and counts (results/chip/simultaneous_rb.csv; figure simultaneous_rb).
SIM = CHIP["simultaneous"]
SIM_CFG = {k: RUN[k] for k in ("pulses", "numerics", "calibration")}


rule chip_simultaneous_gates:
    input:
        device=CHIP["device"],
        code=src("experiments/simultaneous"),
    output:
        pulses="results/chip/simultaneous_pulses.csv",
        gates="results/chip/simultaneous_gates.csv",
    params:
        chip=CHIP,
        cfg=SIM_CFG,
    log:
        "results/logs/chip/simultaneous_gates.log",
    benchmark:
        "results/benchmarks/chip_simultaneous_gates.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/chip_simultaneous_gates.py"


rule chip_simultaneous_rb:
    input:
        correlation=NOISE_FIT,
        pulses="results/chip/simultaneous_pulses.csv",
        gates="results/chip/simultaneous_gates.csv",
        device=CHIP["device"],
        code=src("experiments/simultaneous", "analysis/rb"),
    output:
        table="results/chip/simultaneous_rb.csv",
        decays="results/chip/simultaneous_rb_decays.csv",
    params:
        device=CHIP["device"],
        overrides={},
        numerics=RUN["numerics"],
        settings=DEC,
        rb=RB,
        chip=CHIP,
    log:
        "results/logs/chip/simultaneous_rb.log",
    benchmark:
        "results/benchmarks/chip_simultaneous_rb.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    script:
        "../scripts/chip_simultaneous_rb.py"


rule fig_simultaneous_rb:
    input:
        table="results/chip/simultaneous_rb.csv",
        decays="results/chip/simultaneous_rb_decays.csv",
        code=src("figures/simultaneous_rb"),
    output:
        pdf="results/figures/simultaneous_rb.pdf",
        png="results/figures/simultaneous_rb.png",
        csv="results/figures/simultaneous_rb.csv",
    log:
        "results/logs/figures/simultaneous_rb.log",
    script:
        "../scripts/fig_simultaneous_rb.py"


localrules:
    fig_simultaneous_rb,


CHIP_TARGETS.extend(["results/chip/simultaneous_gates.csv", "results/chip/simultaneous_rb.csv"]
                    + [f"results/figures/simultaneous_rb.{ext}" for ext in ("pdf", "png", "csv")])




# --- the target ------------------------------------------------------------------------------


rule chip:
    input:
        CHIP_TARGETS,


localrules:
    chip,


if CHIP["enabled"]:
    ALL_TARGETS.extend(CHIP_TARGETS)
