"""The Snakemake workflow on the smoke config.

The full build is the session's shared one (``smoke_build``: the README's command on a copy of the
workflow); on it, a second run that does nothing. In other copies: a single-figure target that builds only
what it needs, a parameter change that reruns only what depends on it, and a bad config that stops before
anything is written.
"""

from pathlib import Path

import pytest
import yaml
from snakemake.api import SnakemakeApi
from snakemake.settings.enums import Quietness
from snakemake.settings.types import (ConfigSettings, DAGSettings, OutputSettings,
                                      ResourceSettings)

from smoke import content_files, copy_build, copy_workflow


def snakemake(workdir: Path, targets=(), configfiles=()) -> set[str]:
    """Run the workflow; return the outputs it (re)built, relative to ``workdir``."""
    updated: list[str] = []
    files = [workdir / "tests/config/smoke.yaml", *configfiles]
    with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
        wf = api.workflow(resource_settings=ResourceSettings(cores=2),
                          config_settings=ConfigSettings(configfiles=files),
                          snakefile=workdir / "Snakefile", workdir=workdir)
        wf.dag(DAGSettings(targets=set(targets))).execute_workflow(executor="local", updated_files=updated)
    return {str(Path(f)) for f in updated}


def test_single_figure_builds_only_what_it_needs_with_the_full_builds_bytes(tmp_path, smoke_build):
    """One figure in a fresh folder: only its inputs are built, each CSV, NPZ and JSON byte-identical to the
    session's full build in another fresh folder (no timestamps, no run-dependent content)."""
    work = copy_workflow(tmp_path)
    built = snakemake(work, ["results/figures/fig2.pdf"])
    assert "results/figures/fig2.pdf" in built and "results/strobe/pi.csv" in built
    assert "results/gates/bias1.csv" in built
    assert not {"results/figures/fig1.pdf", "results/figures/figS2.pdf", "results/strobe/pi2.csv",
                "results/tables/scorecard.csv"} & built
    mine, full = content_files(work), content_files(smoke_build)
    assert len(mine) > 5 and not [k for k, v in mine.items() if full.get(k) != v]


def _keys(value) -> set:
    if isinstance(value, dict):
        return set(value) | set().union(*map(_keys, value.values()))
    return set().union(*map(_keys, value)) if isinstance(value, list) else set()


def test_artifacts_hold_no_wall_clock_times(smoke_build):
    """Same config, same bytes (issue 25): no JSON artifact or sidecar records how long its job took."""
    import json

    timed = {path: sorted(_keys(json.loads(data)) & {"seconds", "elapsed", "wall_time", "duration_s"})
             for path, data in content_files(smoke_build).items() if path.endswith(".json")}
    assert {p: k for p, k in timed.items() if k} == {}


def test_full_build_then_nothing_to_do(smoke_build):
    workdir = smoke_build
    for name in ("fig1", "fig2", "figS2"):
        for ext in ("pdf", "png", "csv"):
            assert (workdir / f"results/figures/{name}.{ext}").stat().st_size > 0
    assert (workdir / "results/tables/scorecard.csv").exists()
    # the smoke config enables the chip stage (reduced): collision map, designs, simultaneous gates and RB
    for path in ("results/chip/collisions.csv", "results/chip/multi_spectator.csv", "results/chip/simultaneous_rb.csv",
                 "results/figures/chip_map.png", "results/figures/simultaneous_rb.csv"):
        assert (workdir / path).stat().st_size > 0
    assert snakemake(workdir) == set()


def test_parameter_change_reruns_only_dependents(smoke_build, tmp_path):
    workdir = copy_build(smoke_build, tmp_path)
    change = workdir / "phase.yaml"
    change.write_text(yaml.safe_dump({"stroboscopic": {"phase_step_deg": {"pi": 200.0}}}))
    built = snakemake(workdir, configfiles=[change])
    assert {"results/strobe/pi.csv", "results/figures/fig2.pdf", "results/tables/scorecard.csv"} <= built
    # the inference stage plays the trains at the measurement file's phase steps: it does not rerun
    assert not {"results/gates/bias1.csv", "results/strobe/pi2.csv", "results/figures/fig1.pdf",
                "results/figures/figS2.pdf", "results/device/bias1.json", "results/inference/posterior.json"} & built


def test_a_study_setting_reruns_the_study_not_the_default_fit(smoke_build, tmp_path):
    """inference.loo and inference.model_comparison set issue 20's studies (target adequacy): a change reruns the
    study's jobs, never the default model's fit, profile or predictions (a dry run on a copy of the build)."""
    import re
    import subprocess
    import sys

    workdir = copy_build(smoke_build, tmp_path)
    change = workdir / "study.yaml"
    change.write_text(yaml.safe_dump({"inference": {"model_comparison": {"line_bandwidths_MHz": [150.0]},
                                                    "loo": {"profile": {"points": 5}}}}))
    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile", "tests/config/smoke.yaml",
                          str(change)], cwd=workdir, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    jobs = set(re.findall(r"^(?:local)?rule (\w+):", out.stdout, flags=re.M))
    assert {"line_sensitivity", "inference_loo_profile"} <= jobs
    assert not {"inference_fit", "inference_profile", "inference_predict"} & jobs


def test_bad_config_stops_before_any_result(tmp_path):
    fresh = copy_workflow(tmp_path)
    bad = fresh / "bad.yaml"
    bad.write_text(yaml.safe_dump({"numerics": {"dt_ns": -0.1}}))
    with pytest.raises(Exception, match=r"bad\.yaml: key 'numerics\.dt_ns'"):
        snakemake(fresh, configfiles=[bad])
    assert not (fresh / "results").exists()


def test_bad_chip_device_stops_before_any_result(tmp_path):
    """A chip device whose drive table leaves out a transmon: one error naming the device file and the key."""
    fresh = copy_workflow(tmp_path)
    device = yaml.safe_load((fresh / "config/devices/four_transmon_example.yaml").read_text())
    del device["drives"]["qc"]["couplings"]["qd"]
    (fresh / "chip.yaml").write_text(yaml.safe_dump(device))
    bad = fresh / "bad.yaml"
    bad.write_text(yaml.safe_dump({"chip": {"device": "chip.yaml"}}))
    with pytest.raises(Exception, match=r"key 'chip\.device': chip\.yaml is not a valid device file: chip\.yaml: key "
                                         r"'drives\.qc\.couplings\.qd': missing"):
        snakemake(fresh, configfiles=[bad])
    assert not (fresh / "results").exists()


def test_second_device_runs_landscapes_optimum_and_rb(tmp_path):
    """config/crowded30.yaml (|delta|/2pi = 30 MHz) through the landscape, optimiser and RB stages, smoke size."""
    import pandas as pd

    fresh = copy_workflow(tmp_path)
    small = fresh / "small.yaml"
    small.write_text(yaml.safe_dump({"gate_times_ns": [16], "rb": {"gate_times_ns": [16]},
                                     "qpt": {"gate_times_ns": [16]}}))
    built = snakemake(fresh, ["results/tables/wahwah_optima.csv", "results/tables/rb_eps.csv"],
                      configfiles=[fresh / "config/crowded30.yaml", small])
    assert {"results/tables/wahwah_optima.csv", "results/tables/rb_eps.csv"} <= built
    assert '"crowded30"' in (fresh / "results/device/bias1.json").read_text()
    optima = pd.read_csv(fresh / "results/tables/wahwah_optima.csv")
    assert (optima.max_P2b_opt <= optima.max_P2b_drag).all()
    eps = pd.read_csv(fresh / "results/tables/rb_eps.csv")
    assert set(eps.target) == {"qa", "qb"} and (eps.eps > 0).all()
