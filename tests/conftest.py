"""Shared fixtures. Tests marked ``lammps`` run the real LAMMPS binary."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = Path(__file__).parent / "fixtures"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


@pytest.fixture
def fixtures() -> Path:
    return FIXTURES


@pytest.fixture
def default_config() -> dict:
    """config/config.yaml as written, its named protocol expanded (not yet validated)."""
    import yaml

    from forcechains.config.validate import expand_preset

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    expand_preset(cfg)
    return cfg


def protocol(**settings):
    """The paper's protocol (``presets.PRESETS["paper"]`` and the schema's defaults) with
    ``settings`` on top, not validated: a test may step beyond the schema on purpose."""
    from dataclasses import replace

    from forcechains.config.build import protocol_of

    return replace(protocol_of("paper"), **settings)


def fast(**settings):
    """The default protocol (``fast``) with ``settings`` on top, not validated."""
    from dataclasses import replace

    from forcechains.config.build import protocol_of

    return replace(protocol_of("fast"), **settings)


#: The case of the committed fixtures (tests/fixtures/make_fixtures.py).
FIXTURE_ATTRS = {
    "D_size": 1.0,
    "D_cohesion": 0.5,
    "seed": 7,
    "K_rep": 1e5,
    "pressure": 4.0,
    "delta_cohesion": 0.01,
}


@pytest.fixture
def fixture_state_file(fixtures, tmp_path) -> Path:
    """state.nc extracted from the fixture dumps real LAMMPS wrote (6 x 6, D_size 1,
    D_cohesion 0.5, under the plate, at a strict equilibrium)."""
    from forcechains.steps import extract

    out = tmp_path / "state.nc"
    names = ("small_atoms.dump", "small_pairs.dump", "small_run.json", "small_packing.json")
    extract(*(fixtures / n for n in names), out, dict(FIXTURE_ATTRS), stress_tol=analysis()["stress_tol"])
    return out


@pytest.fixture
def fixture_state(fixture_state_file):
    """The fixture's state, loaded."""
    import xarray as xr

    with xr.open_dataset(fixture_state_file) as ds:
        return ds.load()


def analysis() -> dict:
    """The default config's analysis settings (the schema's defaults)."""
    from forcechains.config.build import default_config

    return default_config()["analysis"]


def model_chains(*args, **kw):
    """``force_chains`` under the default config's chain settings, ``kw`` on top."""
    from forcechains.analyse.chains import force_chains

    a = analysis()
    model = {"min_size": a["min_chain_size"], "tie_tol": a["tie_tol"], "edge_mean": a["edge_mean"]}
    return force_chains(*args, **{**model, **kw})


@pytest.fixture(scope="session")
def pair_library(tmp_path_factory) -> str:
    """The ``linear/cohesive`` plugin, built once per session (CI has g++: a machine without
    a C++ compiler fails here, and ``test_pair_plugin`` shows the fallback on its own)."""
    from forcechains.simulate import pair_plugin

    where = tmp_path_factory.mktemp("pair-plugin")
    made = pair_plugin.build(where)
    assert made.library is not None, made.reason
    return pair_plugin.library(where)


@pytest.fixture(params=["hybrid", "plugin"])
def law_library(request) -> str | None:
    """Each way LAMMPS sums the law: None (the hybrid/overlay of harmonic/cut terms) and the
    plugin's library."""
    return request.getfixturevalue("pair_library") if request.param == "plugin" else None


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist (``make test``: ``-n 2 --dist loadgroup``) the tests that share the
    pipeline's run of the tiny config (the module fixture ``workdir``, which some of them edit
    in turn) stay on one worker, in order; every other test goes to whichever is free."""
    for item in items:
        if "workdir" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("pipeline-workdir"))
