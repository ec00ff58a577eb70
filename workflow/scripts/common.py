"""Helpers shared by the thin Snakemake scripts (imported first by each of them)."""

import logging
import sys
from pathlib import Path

# The checkout's own library first, so a workflow run uses the code beside it.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))


def logger(snakemake) -> logging.Logger:
    """A logger writing to the rule's log file (and nowhere else)."""
    log = logging.getLogger(snakemake.rule)
    log.setLevel(logging.INFO)
    handler = logging.FileHandler(snakemake.log[0], mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
    log.addHandler(handler)
    return log
