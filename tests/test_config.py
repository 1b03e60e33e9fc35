"""Config validation: one clear message naming the key, the value and what is allowed."""

import copy
import pathlib

import pytest

from forcechains.config.build import case_physics
from forcechains.config.errors import ConfigError
from forcechains.config.validate import validate
from forcechains.config.variants import cases
from tests.conftest import SCHEMA


def check(config, *fragments):
    with pytest.raises(ConfigError) as err:
        validate(config, SCHEMA)
    for f in fragments:
        assert f in str(err.value), str(err.value)


def test_default_configs_are_valid(default_config):
    validate(default_config, SCHEMA)
    assert default_config["analysis"]["min_chain_size"] == 4  # defaults filled


@pytest.mark.parametrize(
    "path, value, fragments",
    [
        (("sweeps", "disorder", "D_size", 2), 1.5, ["sweeps.disorder.D_size[2]", "1.5", "<= 1"]),
        (("sweeps", "cohesion", "D_cohesion", 1), 1.2, ["sweeps.cohesion.D_cohesion[1]", "1.2", "<= 1"]),
        (("sweeps", "disorder", "D_size", 0), -0.1, ["D_size[0]", "-0.1", ">= 0"]),
        (("protocol", "timestep"), 0.0, ["protocol.timestep", "0.0", "> 0"]),
        (("protocol", "timestep"), -1e-4, ["protocol.timestep", "> 0"]),
        (("physics", "pressure"), 0, ["physics.pressure", "> 0"]),
        (("physics", "pressure"), "four", ["physics.pressure", "'four'", "number"]),
        (("system", "rows"), 10.5, ["system.rows", "10.5", "integer"]),
        (("protocol", "thermostat"), "nose-hoover", ["protocol.thermostat", "langevin", "viscous"]),
        (("seeds",), [1, 1], ["seeds", "duplicate"]),
        (("protocol", "method"), "fire", ["protocol.method", "'fire'", "['damped']"]),
        (("protocol", "stop"), "energy", ["protocol.stop", "ke", "force", "velocity"]),
        (("protocol", "force_tol"), 0.5, ["protocol.force_tol", "0.5", "<= 0.1"]),
        (("execution", "omp_threads"), 0, ["execution.omp_threads", ">= 1"]),
        (("protocol", "tasks"), 2, ["protocol.tasks is unknown", "skin"]),
        (("protocol",), "papr", ["config key protocol = 'papr'", "named protocols", "paper"]),
        (("physics", "K_rep"), float("nan"), ["physics.K_rep", "nan", "finite"]),
        (("system", "indenter"), "wall", ["config key system.indenter = 'wall'", "['plate', 'points']"]),
        (
            ("analysis", "edge_mean"),
            "median",
            ["analysis.edge_mean = 'median'", "['magnitude', 'signed', 'repulsive']"],
        ),
    ],
)
def test_bad_values(default_config, path, value, fragments):
    cfg = copy.deepcopy(default_config)
    node = cfg
    for p in path[:-1]:
        node = node.setdefault(p, {})
    node[path[-1]] = value
    check(cfg, *fragments)


def test_missing_and_unknown_keys(default_config):
    cfg = copy.deepcopy(default_config)
    del cfg["physics"]["pressure"]
    check(cfg, "physics.pressure", "missing")
    cfg = copy.deepcopy(default_config)
    cfg["physics"]["gravity"] = 9.8
    check(cfg, "physics.gravity", "unknown", "delta_cohesion")


def test_exponent_floats_from_yaml11_are_numbers(default_config):
    cfg = copy.deepcopy(default_config)
    cfg["physics"]["K_rep"] = "1.0e5"  # what PyYAML makes of an unquoted 1.0e5
    validate(cfg, SCHEMA)
    assert cfg["physics"]["K_rep"] == 1.0e5


def test_cases_are_the_union_of_sweeps(default_config):
    cs = cases(default_config)
    # 8 disorder points + 3 x 4 cohesion points, 3 shared (D_cohesion = 0), x 3 seeds
    assert len(cs) == (8 + 12 - 3) * 3
    assert len({c.name for c in cs}) == len(cs)


def test_delta_cohesion_only_for_cohesive_cases(default_config):
    assert case_physics(default_config, 0.0)["delta_cohesion"] is None
    assert case_physics(default_config, 0.5)["delta_cohesion"] == 0.01


@pytest.mark.source
def test_code_fingerprints_track_the_files_of_each_step(monkeypatch, tmp_path):
    """A step's fingerprint covers every package module its entry imports (transitively)
    and the LAMMPS templates where it renders them: editing a file changes exactly the
    fingerprints of the steps that depend on it. A module's comments and layout are not its
    code: a comment added to one (a mutation pragma) or a line rewrapped changes none."""
    import shutil

    import forcechains.infra.provenance as pv

    assert {
        "simulate.runner",
        "simulate.lammps_input",
        "simulate.engine",
        "simulate.shortcut",
        "model.lattice",
        "model.contact",
        "model.protocol",
        "simulate.readers",
    } <= pv.imports("simulate.runner")
    fake = tmp_path / "forcechains"
    shutil.copytree(pv.PACKAGE, fake, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(pv, "PACKAGE", fake)
    before = {s: pv.code_fingerprint(s) for s in pv.STEP_ENTRIES}
    assert len(set(before.values())) == len(before)

    def changed_by(name: str, edit: bytes = b"\n_EDITED = 1\n") -> set[str]:
        path = fake / name
        old = path.read_bytes()
        path.write_bytes(old + edit)
        out = {s for s in pv.STEP_ENTRIES if pv.code_fingerprint(s) != before[s]}
        path.write_bytes(old)
        return out

    assert changed_by("simulate/templates/compress.lmp.j2", b"\n# edited\n") == {"simulate"}
    for name in ("model/lattice.py", "analyse/chains.py", "simulate/runner.py"):
        assert changed_by(name, b"\n# edited  # pragma: no mutate\n\n\n") == set()

    assert changed_by("simulate/templates/compress.lmp.j2") == {"simulate"}
    # the docs summary reads datasets through study.dataset, which imports the registry
    assert changed_by("analyse/chains.py") == {"analyse", "summary"}
    assert changed_by("analyse/order.py") == {"analyse", "summary"}
    assert changed_by("analyse/contacts.py") == {"analyse", "summary"}
    assert changed_by("analyse/observables.py") == {"analyse", "summary"}
    assert changed_by("analyse/stress.py") == {"analyse", "summary"}
    assert changed_by("study/summary.py") == {"summary"}
    assert changed_by("study/claims.py") == {"summary"}
    assert changed_by("steps.py") == {"analyse"}
    assert changed_by("model/lattice.py") == {"simulate", "analyse", "summary"}
    assert changed_by("study/figures.py") == set()


def test_protocol_preset_is_one_value(default_config):
    """`protocol: paper` is the paper's protocol as the project reads it (dt 1e-4, the
    authors' damping time 1, KE < 1e-9), expanded before validation so every default is
    filled as for a mapping; `{preset: fast, ...}` overrides single settings of a preset."""
    from forcechains.config.build import protocol
    from forcechains.model.presets import PRESETS

    cfg = copy.deepcopy(default_config)
    cfg["protocol"] = "paper"
    validate(cfg, SCHEMA)
    p = cfg["protocol"]
    assert (p["timestep"], p["damping"], p["ke_threshold"]) == (1e-4, 1.0, 1e-9)
    assert (p["thermostat"], p["method"], p["stop"]) == ("langevin", "damped", "ke")
    assert p["skin"] == 0.3 and cfg["execution"] == {
        "tasks": 1,
        "omp_threads": 1,
        "longest_first": True,
    }  # schema defaults
    for name, values in PRESETS.items():
        cfg = copy.deepcopy(default_config)
        cfg["protocol"] = name
        validate(cfg, SCHEMA)
        assert {k: cfg["protocol"][k] for k in values} == values
        protocol(cfg)  # every field of Protocol is filled: none has a default of its own
    cfg = copy.deepcopy(default_config)
    cfg["protocol"] = {"preset": "fast", "timestep": 5e-4}
    validate(cfg, SCHEMA)
    assert cfg["protocol"] == validate({**copy.deepcopy(default_config), "protocol": "fast"}, SCHEMA)[
        "protocol"
    ] | {"timestep": 5e-4}
    cfg = copy.deepcopy(default_config)
    cfg["protocol"] = {"preset": "quick"}
    with pytest.raises(ConfigError, match=r"protocol.preset = 'quick'.*\['fast', 'paper'\]"):
        validate(cfg, SCHEMA)


def test_defaults_live_in_the_schema_only():
    """Protocol, Physics, System and Execution have no defaults of their own (so they cannot
    disagree with the schema), and the presets name no value equal to the schema's default."""
    import dataclasses

    import yaml

    from forcechains.model.params import Physics, System
    from forcechains.model.presets import PRESETS
    from forcechains.model.protocol import Execution, Protocol

    for cls in (Protocol, Physics, System, Execution):
        own = [f.name for f in dataclasses.fields(cls) if f.default is not dataclasses.MISSING]
        assert own == [], (cls.__name__, own)
    schema = yaml.safe_load(pathlib.Path(SCHEMA).read_text())
    defaults = {
        k: v["default"] for k, v in schema["properties"]["protocol"]["properties"].items() if "default" in v
    }
    for name, values in PRESETS.items():
        assert not {k for k, v in values.items() if defaults.get(k) == v}, name


def test_default_config_runs_the_fast_preset():
    """config/config.yaml names the "fast" preset (so the two cannot drift apart): the
    reference's damping time, on the plate, edges by magnitude."""
    import yaml

    from forcechains.model.presets import PRESETS

    cfg = yaml.safe_load((pathlib.Path(SCHEMA).parents[2] / "config" / "config.yaml").read_text())
    assert cfg["protocol"] == "fast"
    validate(cfg, SCHEMA)
    assert {k: cfg["protocol"][k] for k in PRESETS["fast"]} == PRESETS["fast"]
    assert cfg["protocol"]["damping"] == PRESETS["paper"]["damping"] == 1.0
    assert cfg["system"]["indenter"] == "plate" and cfg["analysis"]["edge_mean"] == "magnitude"


def benchmark_config(default_config, **bench):
    """config/config.yaml as a benchmark over seeds 1-6 with variants ref (paper), ref_skin
    (its twin) and fast; ``bench`` sets benchmark keys."""
    cfg = copy.deepcopy(default_config)
    cfg["seeds"] = [1, 2, 3, 4, 5, 6]
    cfg["study"] = {"name": "b", "x": "variant"}
    cfg["variants"] = {
        "ref": {"protocol": "paper"},
        "ref_skin": {"protocol": {"preset": "paper", "skin": 0.6}},
    }
    cfg["variants"]["fast"] = {}
    cfg["benchmark"] = {"reference": "ref", "twin": "ref_skin", **bench}
    return cfg


def test_benchmark_reference_must_be_a_variant(default_config):
    """benchmark.reference, .twin and .viscous_reference name variants (the message lists
    them); the twin is not the reference itself; a variant may name a preset."""
    from forcechains.config.variants import variant_configs

    for key in ("reference", "twin", "viscous_reference"):
        cfg = benchmark_config(default_config, **{key: "paper"})
        validate(cfg, SCHEMA)
        with pytest.raises(ConfigError, match=rf"benchmark.{key} = 'paper'.*\['fast', 'ref', 'ref_skin'\]"):
            variant_configs(cfg, SCHEMA)
    cfg = benchmark_config(default_config, twin="ref")
    with pytest.raises(ConfigError, match="benchmark.twin = 'ref': allowed is a variant other than"):
        variant_configs(validate(cfg, SCHEMA), SCHEMA)
    v = variant_configs(validate(benchmark_config(default_config), SCHEMA), SCHEMA)
    assert v["variants/ref/"]["protocol"]["timestep"] == 1e-4  # a variant may name a preset
    assert v["variants/ref_skin/"]["protocol"] == {**v["variants/ref/"]["protocol"], "skin": 0.6}


def test_benchmark_needs_a_twin(default_config):
    """A benchmark without benchmark.twin is refused by the schema, naming the key."""
    cfg = benchmark_config(default_config)
    del cfg["benchmark"]["twin"]
    check(cfg, "config key benchmark.twin is missing", "required")


@pytest.mark.parametrize(
    "bench, fragments",
    [
        (
            {"choose_seeds": [1, 2, 7]},
            ["config key benchmark.choose_seeds = [1, 2, 7]", "subset of seeds [1, 2, 3, 4, 5, 6]", "[7]"],
        ),
        (
            {"confirm_seeds": [4, 9]},
            ["config key benchmark.confirm_seeds = [4, 9]", "subset of seeds", "[9]"],
        ),
        (
            {"choose_seeds": [1, 2, 3], "confirm_seeds": [3, 4]},
            [
                "config key benchmark.confirm_seeds = [3, 4]",
                "disjoint from benchmark.choose_seeds [1, 2, 3]",
                "[3]",
            ],
        ),
        ({"confirm_seeds": [4]}, ["benchmark.confirm_seeds = [4]", "disjoint", "[4] in both"]),  # choose: all
    ],
)
def test_benchmark_seed_sets_are_disjoint_subsets_of_the_seeds(default_config, bench, fragments):
    """choose_seeds and confirm_seeds must be subsets of seeds and disjoint (absent
    choose_seeds: all of seeds); the message names the key, the value and what is allowed."""
    from forcechains.config.variants import variant_configs

    cfg = validate(benchmark_config(default_config, **bench), SCHEMA)
    with pytest.raises(ConfigError) as err:
        variant_configs(cfg, SCHEMA)
    for f in fragments:
        assert f in str(err.value), str(err.value)


def test_benchmark_seed_sets_default_to_all_seeds_without_confirmation(default_config):
    """Without choose_seeds every seed is a choose seed; an empty or absent confirm_seeds
    means no confirmation set."""
    from forcechains.config.variants import benchmark_seed_sets

    assert benchmark_seed_sets(benchmark_config(default_config)) == {"choose": [1, 2, 3, 4, 5, 6]}
    cfg = benchmark_config(default_config, choose_seeds=[1, 2], confirm_seeds=[])
    assert benchmark_seed_sets(cfg) == {"choose": [1, 2]}
    cfg = benchmark_config(default_config, choose_seeds=[1, 2], confirm_seeds=[5, 6])
    assert benchmark_seed_sets(cfg) == {"choose": [1, 2], "confirm": [5, 6]}


def test_benchmark_config_pairs_its_twin_with_the_paper_reference():
    """config/benchmarks/benchmark.yaml is valid; its reference is the paper's protocol with the
    Langevin drag at T = 0 written as viscous drag (the same trajectories: the pipeline's
    benchmark test checks it), its twin differs from the reference in the skin only; the
    choose and confirm seeds split the seeds."""

    from forcechains.config.variants import benchmark_seed_sets, layered, read_yaml, variant_configs

    config_dir = pathlib.Path(SCHEMA).parents[2] / "config"
    cfg = layered(
        read_yaml(config_dir / "config.yaml"), read_yaml(config_dir / "benchmarks" / "benchmark.yaml")
    )
    v = variant_configs(validate(cfg, SCHEMA), SCHEMA)
    b = cfg["benchmark"]
    base = {k: val for k, val in copy.deepcopy(cfg).items() if k not in ("variants", "benchmark", "study")}
    paper = validate(base, SCHEMA)["protocol"]
    ref, twin = v[f"variants/{b['reference']}/"]["protocol"], v[f"variants/{b['twin']}/"]["protocol"]
    assert paper["thermostat"] == "langevin" and paper["timestep"] == 1e-4
    assert {k for k in paper if ref[k] != paper[k]} == {"thermostat"} and ref["thermostat"] == "viscous"
    assert {k for k in ref if twin[k] != ref[k]} == {"skin"}
    sets = benchmark_seed_sets(cfg)
    assert sorted(sets["choose"] + sets["confirm"]) == cfg["seeds"]


def test_variants_merge_validate_and_name_the_variant(default_config):
    from forcechains.config.variants import variant_configs

    cfg = copy.deepcopy(default_config)
    assert list(variant_configs(cfg, SCHEMA)) == [""]
    cfg["study"] = {"name": "s", "x": "variant"}
    cfg["variants"] = {"small": {"system": {"rows": 16}}, "wide": {"physics": {"delta_cohesion": 0.02}}}
    validate(cfg, SCHEMA)
    v = variant_configs(cfg, SCHEMA)
    assert set(v) == {"variants/small/", "variants/wide/"}
    assert (
        v["variants/small/"]["system"]["rows"] == 16
        and v["variants/small/"]["system"]["sites_per_row"] == cfg["system"]["sites_per_row"]
    )
    assert v["variants/wide/"]["physics"]["delta_cohesion"] == 0.02
    assert "variants" not in v["variants/wide/"]
    cfg["variants"]["bad"] = {"physics": {"pressure": -1}}
    with pytest.raises(ConfigError, match=r"in variants.bad: config key physics.pressure = -1"):
        variant_configs(cfg, SCHEMA)
    del cfg["variants"]["bad"]
    del cfg["study"]
    with pytest.raises(ConfigError, match="study is missing"):
        variant_configs(cfg, SCHEMA)


def test_shipped_configs_are_valid():
    import yaml

    from forcechains.config.variants import layered, read_yaml, variant_configs
    from tests.conftest import ROOT

    for name in ("config.yaml", "studies/paper.yaml", "studies/size.yaml", "studies/sensitivity.yaml"):
        cfg = layered(read_yaml(ROOT / "config" / "config.yaml"), read_yaml(ROOT / "config" / name))
        validate(cfg, SCHEMA)
        assert variant_configs(cfg, SCHEMA)
    paper = yaml.safe_load((ROOT / "config" / "studies" / "paper.yaml").read_text())
    assert paper["system"]["sites_per_row"] * paper["system"]["rows"] == 10_000 and len(paper["seeds"]) >= 5


def test_pressure_outside_the_small_overlap_model_is_refused(default_config):
    """P = 4000 with K_rep = 1e5: the mean overlap P a/(sqrt(3) K) = 0.025 is over 1 % of
    R_B = 0.45: refused with the reason and the largest allowed pressure."""
    cfg = copy.deepcopy(default_config)
    cfg["physics"]["pressure"] = 4000.0
    check(cfg, "physics.pressure = 4000.0", "overlap", "allowed is pressure <=")
    cfg["physics"]["pressure"] = 400.0  # 0.25 % of R_B: accepted
    validate(cfg, SCHEMA)


def test_config_reference_is_generated_from_the_schema():
    """config/README.md is what `python -m forcechains.config.schema_doc` makes of the schema now
    (regenerate it after editing the schema), and names every key the schema allows."""
    import yaml

    from forcechains.config.schema_doc import render

    text = (pathlib.Path(SCHEMA).parents[2] / "config" / "README.md").read_text()
    assert text == render(SCHEMA)
    schema = yaml.safe_load(pathlib.Path(SCHEMA).read_text())
    for section, spec in schema["properties"].items():
        for key in spec.get("properties", {}):
            assert f"| `{key}` |" in text, (section, key)


def test_the_config_list_names_every_config_from_its_header(tmp_path):
    """config/README.md lists every config under config/ (the default, studies/, benchmarks/)
    by the first sentence of its header comment and its Run: line; a config without them, or
    in a folder of its own, is refused naming the file."""
    from forcechains.config.catalogue import entries, render
    from tests.conftest import ROOT

    text = (ROOT / "config" / "README.md").read_text()
    shipped = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "config").rglob("*.yaml"))
    assert sorted(e.path for e in entries(ROOT / "config")) == shipped
    for e in entries(ROOT / "config"):
        assert f"| [`{e.path}`]" in text and e.what in text and e.run in text, e.path
        assert e.what.endswith(".") and len(e.what.split()) <= 30, e.path
    (tmp_path / "config" / "studies").mkdir(parents=True)
    (tmp_path / "config" / "config.yaml").write_text("# The default.\n# Run: `make run`\nseeds: [1]\n")
    assert "| `make run` |" in "\n".join(render(tmp_path / "config"))
    (tmp_path / "config" / "studies" / "bare.yaml").write_text("seeds: [1]\n")
    with pytest.raises(ValueError, match="config/studies/bare.yaml: its header comment"):
        render(tmp_path / "config")
    (tmp_path / "config" / "studies" / "bare.yaml").unlink()
    (tmp_path / "config" / "other").mkdir()
    (tmp_path / "config" / "other" / "x.yaml").write_text("# X.\n# Run: x\n")
    with pytest.raises(ValueError, match="a config belongs in config/"):
        render(tmp_path / "config")


def test_a_study_config_is_layered_on_the_default_section_by_section():
    """config.variants.layered: a study's nested sections override the default key by key, while its
    protocol, sweeps, seeds and variants replace the default's whole (merging sweeps would add
    the default's cases to the study)."""
    from forcechains.config.variants import layered

    base = {
        "system": {"sites_per_row": 40, "rows": 40, "indenter": "plate"},
        "protocol": {"preset": "fast", "damping": 1.0},
        "sweeps": {"disorder": {"D_size": [0.0, 1.0]}, "cohesion": {"D_size": [0.1]}},
        "seeds": [1, 2, 3],
    }
    study = {
        "system": {"rows": 100},
        "protocol": {"timestep": 1e-4},
        "sweeps": {"check": {"D_size": [1.0]}},
        "seeds": [7],
    }
    out = layered(base, study)
    assert out["system"] == {"sites_per_row": 40, "rows": 100, "indenter": "plate"}
    assert out["protocol"] == {"timestep": 1e-4}
    assert out["sweeps"] == {"check": {"D_size": [1.0]}}
    assert out["seeds"] == [7]
    assert base["system"]["rows"] == 40  # the default is not changed in place


def _leaves(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_leaves(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def test_shipped_study_configs_state_only_what_they_change():
    """No study config under config/ repeats a setting of the default config with the same
    value (outside the sections it replaces whole): the default has one home, and a study
    layered on it (config.variants.layered) still validates."""
    import yaml

    from forcechains.config.build import load
    from forcechains.config.variants import REPLACED_WHOLE

    config_dir = pathlib.Path(SCHEMA).parents[2] / "config"
    default = _leaves(
        {
            k: v
            for k, v in yaml.safe_load((config_dir / "config.yaml").read_text()).items()
            if k not in REPLACED_WHOLE
        }
    )
    for path in sorted(config_dir.rglob("*.yaml")):
        if path.name == "config.yaml":
            continue
        study = yaml.safe_load(path.read_text())
        mine = _leaves({k: v for k, v in study.items() if k not in REPLACED_WHOLE})
        repeated = {k: v for k, v in mine.items() if k in default and default[k] == v}
        assert repeated == {}, (path.name, repeated)
        if "sweeps" in study:  # a study that names no sweeps runs the default's
            assert load(path)["sweeps"] == study["sweeps"]


def test_the_order_reference_is_the_sweep_from_random_positions():
    """order_reference: the sweep's validated config with system.start amorphous, one sweep of
    the reference's D_size without cohesion, its seeds (absent: the sweep's); the system,
    physics, protocol and analysis are the sweep's; it has no reference of its own. An empty
    D_size list turns it off; each variant of a study gets its own under its directory."""
    from forcechains.config.build import SCHEMA, default_config
    from forcechains.config.variants import (
        cases,
        reference_config,
        reference_configs,
        sweep_configs,
        variant_configs,
    )

    c = default_config()
    assert c["order_reference"] == {"D_size": [1.0], "seeds": [1, 2, 3]}
    assert c["system"]["start"] == "lattice"
    ref = reference_config(c, SCHEMA)
    assert ref["system"] == {**c["system"], "start": "amorphous"}
    for key in ("physics", "protocol", "analysis", "execution"):
        assert ref[key] == c[key], key
    assert [(k.D_size, k.D_cohesion, k.seed) for k in cases(ref)] == [(1.0, 0.0, s) for s in (1, 2, 3)]
    assert reference_config(ref, SCHEMA) is None
    mine = default_config(seeds=[4, 5], order_reference={"D_size": [0.1, 1.0], "seeds": [7, 8, 9]})
    assert {(k.D_size, k.seed) for k in cases(reference_config(mine, SCHEMA))} == {
        (d, s) for d in (0.1, 1.0) for s in (7, 8, 9)
    }
    assert default_config(seeds=[4, 5])["order_reference"]["seeds"] == [4, 5]
    assert reference_config(default_config(order_reference={"D_size": []}), SCHEMA) is None
    variants = {"a": {}, "b": {"system": {"rows": 20}}}
    study = default_config(study={"name": "s", "x": "variant"}, variants=variants)
    refs = reference_configs(variant_configs(study, SCHEMA), SCHEMA)
    assert sorted(refs) == ["variants/a/reference/", "variants/b/reference/"]
    assert refs["variants/b/reference/"]["system"]["rows"] == 20
    # every sweep a run makes: the variants, then their references, each at its own folder
    sweeps = sweep_configs(study, SCHEMA)
    assert list(sweeps) == ["variants/a/", "variants/b/", "variants/a/reference/", "variants/b/reference/"]
    assert sweeps["variants/b/reference/"]["system"] == {
        **sweeps["variants/b/"]["system"],
        "start": "amorphous",
    }
    assert list(sweep_configs(default_config(), SCHEMA)) == ["", "reference/"]
    assert list(sweep_configs(default_config(order_reference={"D_size": []}), SCHEMA)) == [""]


def test_shipped_configs_choose_their_order_reference():
    """The default sweep, the paper's study and the robustness study (claims under each
    choice) build the amorphous reference at D_size 1 (the paper study on 3 of its 5 seeds: each
    case costs about 1 M steps at 10,000 discs); the studies of N_F alone and the benchmarks of
    protocols and wall time build none."""
    from forcechains.config.build import SCHEMA, load
    from forcechains.config.variants import reference_config

    config_dir = pathlib.Path(SCHEMA).parents[2] / "config"
    assert load(config_dir / "config.yaml")["order_reference"] == {"D_size": [1.0], "seeds": [1, 2, 3]}
    assert load(config_dir / "studies/paper.yaml")["order_reference"] == {"D_size": [1.0], "seeds": [1, 2, 3]}
    assert load(config_dir / "studies/robustness.yaml")["order_reference"]["D_size"] == [1.0]
    off = ("benchmarks/benchmark", "benchmarks/paper_check", "benchmarks/hold_check", "studies/stages")
    off += ("studies/size", "studies/sensitivity", "studies/indenter", "studies/size_default")
    for name in off:
        assert reference_config(load(config_dir / f"{name}.yaml"), SCHEMA) is None, name


def test_the_references_config_has_no_study_benchmark_or_docs_of_its_own():
    """The amorphous reference of a study variant runs one sweep named order_reference; the
    sweep's variants, study, benchmark and docs blocks are not carried over (its docs are the
    schema's defaults, not the study's stem); a config with no order_reference block has none."""
    from forcechains.config.build import SCHEMA, default_config
    from forcechains.config.variants import reference_config

    study = default_config(
        study={"name": "s", "x": "variant"},
        variants={"a": {}, "b": {}},
        docs={"summary": "none", "stem": "mine"},
    )
    ref = reference_config(study, SCHEMA)
    assert ref["sweeps"] == {"order_reference": {"D_size": [1.0], "D_cohesion": [0.0]}}
    assert "variants" not in ref and "study" not in ref
    assert ref["docs"] == default_config()["docs"] and ref["docs"]["stem"] != "mine"
    from forcechains.config.build import load

    bench = load(pathlib.Path(__file__).resolve().parents[1] / "config" / "benchmarks" / "benchmark.yaml")
    bench["order_reference"] = {"D_size": [1.0], "seeds": [1, 2, 3]}  # the benchmark config has none
    assert "benchmark" in bench and "benchmark" not in reference_config(bench, SCHEMA)
    assert (
        reference_config({k: v for k, v in default_config().items() if k != "order_reference"}, SCHEMA)
        is None
    )
