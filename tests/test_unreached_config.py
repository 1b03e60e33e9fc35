"""Parameter objects, rule params and hashes of a validated config (``config.build``,
``config.variants``), and the refusal of an amorphous reference that does not fit."""

from __future__ import annotations

import hashlib
import json

import pytest

from forcechains.config import build
from forcechains.config import variants as fcv
from forcechains.config.errors import ConfigError
from forcechains.model.params import Physics
from forcechains.model.protocol import Execution


def test_the_physics_without_a_case_is_the_configs_whole():
    """Without D_cohesion: every physics value, delta_cohesion too.
    A case without cohesion has no delta_cohesion (None); a cohesive case keeps it."""
    c = build.default_config(physics={"delta_cohesion": 0.02, "pressure": 3.0})
    assert build.physics(c) == Physics(**c["physics"])
    assert build.physics(c).delta_cohesion == 0.02 and build.physics(c).pressure == 3.0
    assert build.physics(c, 0.0).delta_cohesion is None
    assert build.physics(c, 0.5).delta_cohesion == 0.02


def test_execution_is_the_ranks_and_threads():
    """MPI ranks and OpenMP threads of the execution block, nothing else."""
    c = build.default_config(execution={"tasks": 3, "omp_threads": 2})
    assert build.execution(c) == Execution(tasks=3, omp_threads=2)


def test_each_analysis_step_receives_only_the_keys_it_reads():
    """analyse: the eight settings of the case's analysis; claims: the claims' level and margin.
    Keys sorted (canonical); a step with no analysis settings is a KeyError."""
    c = build.default_config(analysis={"claim_alpha": 0.01, "min_chain_size": 5})
    params = build.analysis_params(c, "analyse")
    assert list(params) == sorted(build.ANALYSIS_KEYS["analyse"]) and len(params) == 8
    assert params == {k: c["analysis"][k] for k in build.ANALYSIS_KEYS["analyse"]}
    assert params["min_chain_size"] == 5
    assert build.analysis_params(c, "claims") == {
        "claim_alpha": 0.01,
        "claim_margin": c["analysis"]["claim_margin"],
    }
    with pytest.raises(KeyError):
        build.analysis_params(c, "figures")


def test_the_results_hash_ignores_execution_and_docs_only():
    """Ranks, threads and the docs block leave the results' hash alone; a physics edit does not.
    It is the config hash of the config without those two blocks."""
    base = build.default_config()
    same = build.default_config(execution={"tasks": 2}, docs={"stem": "other"})
    other = build.default_config(physics={"pressure": 5.0})
    assert build.results_hash(base) == build.results_hash(same) != build.results_hash(other)
    rest = {k: v for k, v in base.items() if k not in ("execution", "docs")}
    assert build.results_hash(base) == fcv.config_hash(rest)
    assert fcv.config_hash(same) != fcv.config_hash(base)


def test_the_config_hash_is_the_first_16_hex_digits_of_the_sorted_jsons_sha256():
    """SHA-256 of the JSON with sorted keys, first 16 hex digits: key order does not count."""
    a, b = {"x": 1, "y": [1, {"q": 2, "p": 3}]}, {"y": [1, {"p": 3, "q": 2}], "x": 1}
    text = json.dumps(a, sort_keys=True)
    assert fcv.config_hash(a) == fcv.config_hash(b) == hashlib.sha256(text.encode()).hexdigest()[:16]
    assert len(fcv.config_hash(a)) == 16 and fcv.config_hash(a) != fcv.config_hash({"x": 2})


def test_canonical_sorts_the_keys_of_every_dict_also_inside_lists():
    """Nested dicts, in lists too, get their keys sorted; lists keep their order."""
    got = fcv.canonical({"b": [{"d": 1, "c": [{"f": 0, "e": 1}]}, 3], "a": {"z": 1, "y": 2}})
    assert list(got) == ["a", "b"] and list(got["a"]) == ["y", "z"]
    assert list(got["b"][0]) == ["c", "d"] and list(got["b"][0]["c"][0]) == ["e", "f"]
    assert got["b"][1] == 3 and got == {"b": [{"d": 1, "c": [{"f": 0, "e": 1}]}, 3], "a": {"z": 1, "y": 2}}


def test_a_reference_that_the_schema_refuses_is_named_as_the_order_reference():
    """A 6 x 6 sweep at D_size 0 fits g(r) up to 2.0; its reference at D_size 1 does not.
    The refusal is the reference's own, prefixed "in order_reference: "."""
    six = {"system": {"sites_per_row": 6, "rows": 6}, "analysis": {"rdf_r_max": 2.0}}
    c = build.default_config(
        **six, sweeps={"d": {"D_size": [0.0], "D_cohesion": [0.0]}}, order_reference={"D_size": [1.0]}
    )
    with pytest.raises(ConfigError) as own:
        build.default_config(
            **six, sweeps={"d": {"D_size": [1.0], "D_cohesion": [0.0]}}, order_reference={"D_size": []}
        )
    with pytest.raises(ConfigError) as err:
        fcv.reference_config(c, build.SCHEMA)
    assert str(err.value) == f"in order_reference: {own.value}"
    assert isinstance(err.value.__cause__, ConfigError)
