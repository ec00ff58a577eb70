"""The ``inference`` and ``predictions`` figures of one ``wahwah calibrate`` run, from the tables in its folder.

    python -m wahwah.figures.calibrate OUT_DIR   # the command's last step (a process of its own: the console
                                                 # command imports no figure module)

The same figures as the inference stage's (:mod:`wahwah.figures.inference`): the priors, Laplace posterior,
weighted importance draws and likelihood profile; the pull of every measurement (fit and held-out rows), the
chip's measured values taking the paper's place. Each beside its tidy CSV.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd

from wahwah.figures import inference
from wahwah.figures.style import save
from wahwah.io import write_table


def as_stage_predictions(table: pd.DataFrame) -> pd.DataFrame:
    """``predictions.csv`` of the command in the columns of the stage's ``results/tables/predictions.csv``."""
    return pd.DataFrame({"quantity": table.quantity, "role": table.role.replace({"fit": "train"}),
                         "paper_value": table.value, "paper_uncertainty": table.uncertainty,
                         "supplement_value": table.prior_centre_model, "calibrated_value": table.calibrated,
                         "calibrated_ci68_low": table.ci68_low, "calibrated_ci68_high": table.ci68_high,
                         "unit": ""})


def render(out: str | Path) -> list[Path]:
    """Write ``inference`` and ``predictions`` (pdf, png, csv) into ``out``; return the PNG paths."""
    out = Path(out)
    data = inference.posterior_frame(pd.read_csv(out / "inference.csv"), pd.read_csv(out / "samples.csv"),
                                     pd.read_csv(out / "profile.csv"))
    figures = {"inference": (inference.plot_posteriors(data), data)}
    data = inference.predictions_frame(as_stage_predictions(pd.read_csv(out / "predictions.csv")))
    figures["predictions"] = (inference.plot_predictions(data, reference="measured",
                                                         model_labels={"supplement": "prior centre"}), data)
    for name, (fig, frame) in figures.items():
        save(fig, out / f"{name}.pdf", out / f"{name}.png")
        write_table(out / f"{name}_figure.csv", frame)
    return [out / f"{name}.png" for name in figures]


if __name__ == "__main__":
    for png in render(sys.argv[1]):
        print(f"wrote {png}")
