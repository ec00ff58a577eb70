"""Helpers shared by the thin Snakemake scripts."""

import logging


def logger(snakemake) -> logging.Logger:
    """A logger writing to the rule's log file (and nowhere else)."""
    log = logging.getLogger(snakemake.rule)
    log.setLevel(logging.INFO)
    handler = logging.FileHandler(snakemake.log[0], mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(handler)
    return log
