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

    from forcechains.config import expand_preset

    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    expand_preset(cfg)
    return cfg


def protocol(**settings):
    """The paper's protocol (``presets.PRESETS["paper"]`` and the schema's defaults) with
    ``settings`` on top, not validated: a test may step beyond the schema on purpose."""
    from dataclasses import replace

    from forcechains.build import protocol_of

    return replace(protocol_of("paper"), **settings)


def fast(**settings):
    """The default protocol (``fast``) with ``settings`` on top, not validated."""
    from dataclasses import replace

    from forcechains.build import protocol_of

    return replace(protocol_of("fast"), **settings)
