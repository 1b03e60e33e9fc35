"""The conda environments (for --sdm conda) agree with the pip requirements."""

import re
import tomllib
from importlib.metadata import version

import yaml

from tests.conftest import ROOT

ENVS = ROOT / "workflow" / "envs"
# conda-forge name -> distribution name where they differ
PIP_NAME = {"netcdf4": "netCDF4", "pyyaml": "PyYAML"}


def conda_pins(path):
    deps = yaml.safe_load(path.read_text())["dependencies"]
    pins, pip = {}, []
    for d in deps:
        if isinstance(d, dict):
            pip += d.get("pip", [])
        elif "=" in d:
            name, ver = d.split("=", 1)
            pins[name] = ver
    return pins, pip


def test_conda_pins_match_the_installed_pip_stack():
    """Every conda pin (name=version prefix) matches the version pip installed from
    pyproject.toml, so both routes run the same libraries."""
    for env in sorted(ENVS.glob("*.yaml")):
        pins, _ = conda_pins(env)
        for name, ver in pins.items():
            if name == "python":
                continue
            installed = version(PIP_NAME.get(name, name))
            assert installed == ver or installed.startswith(ver + "."), (
                f"{env.name}: {name}={ver} vs {installed}"
            )


def test_lammps_pin_is_the_same_everywhere():
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    (pin,) = [d for d in deps if d.startswith("lammps")]
    _, pip = conda_pins(ENVS / "lammps.yaml")
    assert pin in pip, (pin, pip)
    assert version("lammps") == re.search(r"==([\d.]+)", pin).group(1)


def test_every_rule_names_an_env_that_exists():
    for rules in (ROOT / "workflow" / "rules").glob("*.smk"):
        for env in re.findall(r'"\.\./envs/([^"]+)"', rules.read_text()):
            assert (ENVS / env).exists(), (rules.name, env)
