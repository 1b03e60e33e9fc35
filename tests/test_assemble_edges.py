"""The aggregator's rules at their edges (``study.dataset.assemble``): refusals in full, the grid's
fill for a case not run, an axis that sets several keys, a named axis' order, and what a case's
provenance carries (``infra.provenance.provenance``)."""

from __future__ import annotations

import numpy as np
import pytest

from forcechains.infra.provenance import provenance
from forcechains.study.dataset import AggregationError, _attr_name, assemble
from tests.test_dataset import record


def test_no_case_and_cases_on_other_bins_are_refused_in_full():
    """Nothing to aggregate, or a case whose g(r) bins are not the first case's: refused, naming
    the case."""
    with pytest.raises(AggregationError) as err:
        assemble([])
    assert str(err.value) == "no cases to aggregate"
    other = record(1.0, 0.0, 2, 0.4)
    other["r"] = np.array([0.5, 2.5])
    with pytest.raises(AggregationError) as err:
        assemble([record(1.0, 0.0, 1, 0.3), other])
    assert str(err.value) == "case 1.0-0.0-2: g(r) bins differ from the first case's"


def test_cases_must_share_their_system_and_cohesive_cases_their_range():
    """A system setting that differs between cases, or the cohesive range of two cohesive cases,
    stops the aggregation naming the key and the values; cohesionless cases need no range."""
    a, b = record(1.0, 0.0, 1, 0.3), record(1.0, 0.0, 2, 0.4)
    a["attrs"] |= {"system_rows": 40}
    b["attrs"] |= {"system_rows": 50}
    with pytest.raises(AggregationError) as err:
        assemble([a, b])
    assert str(err.value) == "cases disagree on system_rows: ['40', '50']; run them as separate sweeps"
    c, d = record(1.0, 0.1, 1, 0.3), record(1.0, 0.1, 2, 0.4)
    c["attrs"] |= {"delta_cohesion": 0.01}
    d["attrs"] |= {"delta_cohesion": 0.02}
    with pytest.raises(AggregationError) as err:
        assemble([c, d])
    assert str(err.value) == "cohesive cases disagree on delta_cohesion: ['0.01', '0.02']"
    dry = record(1.0, 0.0, 3, 0.2)
    dry["attrs"] |= {"delta_cohesion": 0.05}
    assert assemble([c, dry])["N_F"].sizes["seed"] == 2


def test_an_axis_that_sets_several_keys_lets_each_of_them_vary():
    """An axis whose ``sets`` names two settings (", "-separated) lets both differ between
    cases, the cohesive range among them; its coordinate keeps the axis' description but not its
    name or values."""
    axis = {
        "name": "law",
        "config_key": "physics.delta_cohesion",
        "sets": "physics.delta_cohesion, system.rows",
    }
    axis |= {"units": "1", "description": "the law", "default": 0.01, "values": [0.01, 0.02]}
    recs = []
    for delta, rows in ((0.01, 40), (0.02, 50)):
        r = record(1.0, 0.1, 1, 0.3 + delta)
        r["attrs"] |= {"delta_cohesion": delta, "system_rows": rows}
        recs.append({**r, "axes": {"law": delta}})
    out = assemble(recs, axes=[axis])
    assert list(out["law"].values) == [0.01, 0.02]
    assert dict(out["law"].attrs) == {
        k: axis[k] for k in ("config_key", "sets", "units", "description", "default")
    }
    assert "system_rows" not in out.attrs


def test_a_named_axis_keeps_its_listed_order_and_a_case_not_run_is_blank():
    """Named values sit in the order the axis lists them, not sorted; a grid point no case ran
    is -1 (an 8-bit integer), NaN g(r) and an empty reason; a case's reason is kept."""
    axis = {"name": "indenter", "config_key": "system.indenter", "units": "", "description": "the load"}
    axis |= {"default": "plate", "values": ["plate", "points"]}
    recs = []
    for seed, kind in ((1, "points"), (2, "plate")):
        r = record(1.0, 0.0, seed, 0.3, converged=0)
        r["attrs"] |= {"system_indenter": kind}
        recs.append({**r, "axes": {"indenter": kind}, "reason": f"stopped {seed}"})
    out = assemble(recs, axes=[axis])
    assert list(out["indenter"].values) == ["plate", "points"]
    assert out["converged"].dtype == np.int8
    blank = dict(D_size=1.0, D_cohesion=0.0, indenter="plate", seed=1)
    assert int(out["converged"].sel(**blank)) == -1 and np.isnan(out["g_r"].sel(**blank)).all()
    assert str(out["not_converged_reason"].sel(**blank).values) == ""
    ran = dict(blank, indenter="points")
    assert str(out["not_converged_reason"].sel(**ran).values) == "stopped 1"
    assert list(out["g_r"].sel(**ran).values) == [0.0, 1.0]


def test_a_config_key_names_its_state_attribute():
    """physics.X is the attribute X; any other section's key is section_X."""
    assert _attr_name("physics.pressure") == "pressure"
    assert _attr_name("system.rows") == "system_rows" and _attr_name("protocol.dt") == "protocol_dt"


def test_provenance_is_the_six_keys_that_identify_a_result_as_plain_values():
    """The project and LAMMPS versions, the params hash and the case (D_size, D_cohesion, seed),
    numpy scalars as Python values; other attributes left out, absent ones skipped."""
    attrs = dict(
        project_version="v1", lammps_version="22 Jul 2025", params_hash="abc", D_size=np.float64(1.0)
    )
    attrs |= dict(D_cohesion=0.5, seed=np.int64(7), K_rep=1e5)
    got = provenance(attrs)
    expected = dict(project_version="v1", lammps_version="22 Jul 2025", params_hash="abc", D_size=1.0)
    assert got == expected | dict(D_cohesion=0.5, seed=7)
    assert type(got["D_size"]) is float and type(got["seed"]) is int
    assert provenance({"seed": 3, "K_rep": 1.0}) == {"seed": 3} and provenance({}) == {}
