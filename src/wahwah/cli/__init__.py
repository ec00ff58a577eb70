"""The ``wahwah`` console command: design Wah-Wah pulses, check run configs, inspect devices.

The top layer of the package: it imports only the library (config, physics, control,
experiments, analysis, report, io), never the figures or the workflow, and only parses
arguments and formats results (the computations are library functions). One module per
command (:mod:`~wahwah.cli.design`, :mod:`~wahwah.cli.speed_limit`, :mod:`~wahwah.cli.chip`,
:mod:`~wahwah.cli.calibrate`, :mod:`~wahwah.cli.check`, :mod:`~wahwah.cli.device`), the shared arguments and formats in
:mod:`~wahwah.cli.common`. Frequencies f = omega / 2pi: GHz for transitions, MHz for delta,
A_theta and f_m; times in ns.

    wahwah design DEVICE.yaml --bias-point 1 --tg 16 --theta pi   # best Wah-Wah pulse vs DRAG
    wahwah design ... --family optimal --waveform OUT.csv         # optimal sine-series pulse, as played
    wahwah design ... --robust-MHz 2                              # also the worst case over delta +- 2 MHz
    wahwah speed-limit DEVICE.yaml --bias-point 1 --threshold 1e-3  # shortest t_g of DRAG, Wah-Wah, optimal
    wahwah chip DEVICE.yaml --tg 16 [--csv OUT.csv]                 # collision map, multi-spectator designs
    wahwah calibrate DEVICE.yaml MEAS.csv --parameters lambda2_b:0.3  # fit a chip to its measurement files
    wahwah check config/config.yaml [MORE.yaml ...]                # validate as the workflow does
    wahwah device DEVICE.yaml [--bias-point N]                     # frequencies, delta, couplings
"""

from __future__ import annotations

import argparse

from wahwah.cli import calibrate, check, chip, design, device, speed_limit

COMMANDS = (design, speed_limit, chip, calibrate, check, device)  # in the order `wahwah --help` lists them


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="wahwah",
        description="DRAG and Wah-Wah control of two frequency-crowded transmons (Vesterinen et al. 2014). "
                    "Frequencies f = omega/2pi; relative paths as in the workflow (run from the repository root).")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)
