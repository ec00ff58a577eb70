"""The mechanical layout rules of every figure (issue 22 §1): ``wahwah.figures.style.layout_problems``.

The rules: no text overlaps other text or a legend, every labelled artist is in a legend and every
marker style (shape and fill) is explained by one, axis labels carry a unit (or name a
dimensionless quantity), and no legend covers a marked data point. ``style.save`` checks each
figure as it writes it and keeps the problems in the PNG; the smoke build's figures must have none.
Deliberately bad figures show that each rule can fail.
"""

from __future__ import annotations

import pytest

from wahwah.figures.style import REPRODUCIBLE_METADATA, layout_problems, plt, save, saved_problems


def _clean():
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot([0, 1, 2], [0, 1, 4], "o-", label="data")
    ax.plot([0, 1, 2], [1, 2, 3], "s", mfc="none", label="other set")
    ax.set_xlabel("time $t$ (ns)")
    ax.set_ylabel("fidelity")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
    return fig, ax


def test_a_clean_figure_has_no_problem():
    fig, _ = _clean()
    assert layout_problems(fig) == []
    plt.close(fig)


@pytest.mark.parametrize("spoil, expected", [
    (lambda fig, ax: (ax.text(0.5, 2.0, "first note"), ax.text(0.5, 2.0, "second note")), "text overlap"),
    (lambda fig, ax: ax.plot([0, 1], [3, 3], label="unlisted"), "is in no legend"),
    (lambda fig, ax: ax.plot([0.5], [0.5], "D"), "explained by no legend"),
    (lambda fig, ax: ax.set_xlabel("time"), "has no unit"),
    (lambda fig, ax: ax.legend(loc="center"), "covers data points"),
    (lambda fig, ax: ax.text(1.05, 0.95, "a note on the legend", transform=ax.transAxes), "overlaps a legend"),
])
def test_each_rule_can_fail(spoil, expected):
    fig, ax = _clean()
    spoil(fig, ax)
    problems = layout_problems(fig)
    plt.close(fig)
    assert any(expected in p for p in problems), problems


def test_open_markers_need_a_fill_key():
    """Open markers of a shape the legend shows only filled are unexplained until a fill key is added."""
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], "v", label="series")
    ax.plot([0, 1], [1, 2], "v", mfc="white")
    ax.set_xlabel("x (ns)")
    ax.set_ylabel("fidelity")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
    assert any("'v' (open)" in p for p in layout_problems(fig))
    handles, labels = ax.get_legend_handles_labels()
    from wahwah.figures.style import fill_key

    ax.legend(handles + fill_key("filled: one set", "open: the other"), labels + ["filled: one set", "open: the other"],
              loc="upper left", bbox_to_anchor=(1.0, 1.0))
    assert layout_problems(fig) == []
    plt.close(fig)


def test_save_records_the_problems_in_the_png(tmp_path):
    fig, ax = _clean()
    ax.set_ylabel("speed")
    with pytest.warns(UserWarning, match="has no unit"):
        save(fig, tmp_path / "f.pdf", tmp_path / "f.png")
    assert saved_problems(tmp_path / "f.png") == ["axis label 'speed' has no unit"]
    assert (tmp_path / "f.pdf").stat().st_size > 0


def test_save_freezes_the_layout_on_a_grid(tmp_path):
    """Same data, same PDF bytes: once saved, the axes stay where constrained layout put them, snapped to
    1e-6 of the figure, so no solver runs again with its address-dependent rounding (a second save of the
    same figure gives the same bytes; with the engine still on, each draw moves the axes)."""
    import numpy as np

    fig, axes = plt.subplots(1, 2, figsize=(5, 2.5), layout="constrained")
    for ax in axes:
        ax.plot([0, 1], [0, 1])
        ax.set_xlabel("time (ns)")
        ax.set_ylabel("population $P_1$")
    fig.colorbar(axes[1].imshow([[0.0, 1.0]]), ax=axes[1], label="leakage (1)")
    save(fig, tmp_path / "a.pdf", tmp_path / "a.png")
    for ax in fig.axes:
        bounds = np.array(ax.get_position(original=True).bounds) * 1e6
        assert np.allclose(bounds, np.round(bounds), rtol=0, atol=1e-6)
    fig.savefig(tmp_path / "b.pdf", bbox_inches="tight", metadata=REPRODUCIBLE_METADATA["pdf"])
    assert (tmp_path / "a.pdf").read_bytes() == (tmp_path / "b.pdf").read_bytes()


def test_every_smoke_figure_obeys_the_layout_rules(smoke_build):
    pngs = sorted((smoke_build / "results" / "figures").glob("*.png"))
    assert len(pngs) > 20
    report = {png.name: saved_problems(png) for png in pngs}
    unchecked = [name for name, problems in report.items() if problems is None]
    assert not unchecked, f"written without figures.style.save: {unchecked}"
    bad = {name: problems for name, problems in report.items() if problems}
    assert not bad, "\n".join(f"{name}: {p}" for name, problems in bad.items() for p in problems)
