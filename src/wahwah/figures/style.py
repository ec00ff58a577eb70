"""Shared figure style and atomic saving of PDF + PNG."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from wahwah.io import atomic_path  # noqa: E402

COLORS = {"0": "#1f77b4", "1": "#d62728", "2": "#2ca02c", "3": "#9467bd"}
ENVELOPE_STYLE = {"drag": {"ls": "--", "label": "DRAG"}, "wahwah": {"ls": "-", "label": "Wah-Wah"}}
QUADRATURE_COLORS = {"I": "#1f77b4", "Q": "#ff7f0e"}

plt.rcParams.update({
    "figure.dpi": 150, "savefig.dpi": 200, "font.size": 9, "axes.labelsize": 9,
    "legend.fontsize": 8, "axes.spines.top": False, "axes.spines.right": False,
    "pdf.fonttype": 42,
})


# no creation date or software version in the files: the same data give the same bytes
REPRODUCIBLE_METADATA = {"pdf": {"CreationDate": None, "Producer": None, "Creator": None},
                         "png": {"Software": None}}


def save(fig, pdf: str | Path, png: str | Path) -> None:
    """Write a figure as PDF and PNG, each atomically, without timestamps, and close it."""
    for path in (pdf, png):
        fmt = Path(path).suffix[1:]
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, bbox_inches="tight", metadata=REPRODUCIBLE_METADATA[fmt])
    plt.close(fig)
