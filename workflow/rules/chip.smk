# Beyond the paper: a chip of N transmons on one feedline (config/README.md, "Chips of N transmons").
# The collision map of every drive and spectator, pulses that protect several spectators at once, and
# simultaneous gates and RB of a pair, on the chip's own device file (chip.device). Not part of
# `rule all` unless chip.enabled:  snakemake --cores 2 chip
CHIP = RUN["chip"]
CHIP_TARGETS = []  # each part below adds what the target builds


# --- collision map and multi-spectator design ------------------------------------------------




# --- simultaneous gates and simultaneous RB --------------------------------------------------




# --- the target ------------------------------------------------------------------------------


rule chip:
    input:
        CHIP_TARGETS,


localrules:
    chip,


if CHIP["enabled"]:
    ALL_TARGETS.extend(CHIP_TARGETS)
