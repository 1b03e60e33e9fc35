"""Each simulate job receives only the protocol keys its stop reads (model/protocol.py,
``COMMON_KEYS`` and ``STOP_KEYS``): editing another stop's tolerance leaves a case's params
(and state attributes) as they were and changes those of a case with that stop; and every
key the table omits for a stop is unused by it: the LAMMPS input the job renders is the same
text for two values of each omitted key, and for ``None`` (what the job gets), for every
stop, unloaded stage and hold, on a bidisperse case and on the perfect lattice (its shortcut)."""

from __future__ import annotations

import itertools
from dataclasses import fields, replace

import pytest

from forcechains.config import build
from forcechains.model.lattice import build_packing
from forcechains.model.params import Case
from forcechains.model.protocol import STOP_KEYS, Protocol, read_keys
from forcechains.simulate.lammps_input import render
from forcechains.simulate.shortcut import lattice_equilibrium

#: Another valid value of each key (enum keys: another choice; switches: flipped).
OTHER = {
    "checkpoint_every": 12_345,
    "force_tol": 7.5e-3,
    "velocity_tol": 3.3e-5,
}


def other(key: str, value):
    return (not value) if isinstance(value, bool) else OTHER[key]


def job_input(config: dict, case: Case):
    """The LAMMPS input the simulate job renders for ``case``, as a function of protocol
    values set on the job's Protocol (runner.simulate's path: params -> objects, the lattice
    shortcut, checkpoints for damped dynamics)."""
    system, physics, job_proto, case = build.from_simulate_params(build.simulate_params(config, case))
    packing = build_packing(system, case.D_size, case.seed)
    equilibrium = lattice_equilibrium(packing, physics)

    def text(**protocol) -> str:
        proto = replace(job_proto, **protocol)
        if equilibrium is not None:
            proto = replace(proto, max_steps=0, checkpoint_every=0)
        return render(
            case,
            equilibrium or packing,
            physics,
            proto,
            data_file="in.data",
            atoms_dump="atoms.dump",
            pairs_dump="pairs.dump",
            summary_file="summary.json",
            checkpoint_pattern="ckpt/ckpt.*" if proto.checkpoint_every else None,
        )

    return text


def small(**protocol) -> dict:
    """The default sweep at 8 x 8 discs (g(r) to r_max 2, which that packing fits:
    config.lengths) under ``fast`` with ``protocol`` on top."""
    return build.default_config(
        system={"sites_per_row": 8, "rows": 8},
        protocol={"preset": "fast", **protocol},
        analysis={"rdf_r_max": 2.0},
    )


def test_the_table_covers_every_protocol_field_and_none_is_refused_where_read():
    names = {f.name for f in fields(Protocol)}
    assert set().union(*(read_keys(stop) for stop in STOP_KEYS)) == names
    proto = build.protocol(small(stop="force"))
    with pytest.raises(ValueError, match="force_tol is None"):
        replace(proto, force_tol=None)
    with pytest.raises(ValueError, match="checkpoint_every is None"):
        replace(proto, checkpoint_every=None)
    replace(proto, velocity_tol=None)  # not read by the force stop
    with pytest.raises(ValueError, match=r"protocol.method = 'fire': allowed are \['damped'\]"):
        replace(proto, method="fire")  # a retired method (docs/model.md, "Rejected methods")


def test_a_stop_only_key_reruns_only_the_cases_that_read_it():
    case = Case(0.1, 0.0, 1)
    for stop, reads in (("force", False), ("ke", False), ("velocity", True)):
        a, b = small(stop=stop), small(stop=stop, velocity_tol=1e-3)
        same = build.simulate_params(a, case) == build.simulate_params(b, case)
        assert same != reads, stop
        assert (build.case_attrs(a, case) == build.case_attrs(b, case)) != reads, stop
    a, b = small(stop="ke"), small(stop="ke", force_tol=3e-2)  # stop force only
    assert build.simulate_params(a, case) == build.simulate_params(b, case)


@pytest.mark.parametrize("stop", ["ke", "force", "velocity"])
def test_every_key_the_table_omits_is_unused_by_the_stop(stop):
    omitted = sorted({f.name for f in fields(Protocol)} - set(read_keys(stop)))
    for settle, hold, D_size in itertools.product([True, False], [0.0, 1.0], [0.1, 0.0]):
        config = small(stop=stop, settle=settle, hold=hold)
        case = Case(D_size, 0.01, 2)
        rendered = job_input(config, case)
        text = rendered()
        full = build.protocol(config)  # every key at the config's value
        for values in (
            {k: getattr(full, k) for k in omitted},
            {k: other(k, getattr(full, k)) for k in omitted},
        ):
            if rendered(**values) != text:  # name the key
                used = [k for k, v in values.items() if rendered(**{k: v}) != text]
                pytest.fail(f"stop {stop}, settle {settle}, hold {hold}, D_size {D_size}: reads {used}")


@pytest.mark.parametrize(
    "key, value, allowed",
    [
        ("method", "fire", "['damped']"),
        ("stop", "energy", "['ke', 'force', 'velocity']"),
        ("pair_style", "gpu", "['plugin', 'hybrid']"),
        ("thermostat", "nose-hoover", "['langevin', 'viscous']"),
    ],
)
def test_a_bad_choice_is_refused_naming_key_value_and_what_is_allowed(key, value, allowed):
    """Each choice of the protocol outside its allowed values raises, and the message names
    the key, the value given and the values allowed."""
    from dataclasses import replace

    from forcechains.config.build import protocol_of

    with pytest.raises(ValueError) as err:
        replace(protocol_of("fast"), **{key: value})
    assert str(err.value) == f"protocol.{key} = {value!r}: allowed are {allowed}"
