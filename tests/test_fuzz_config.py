"""Fuzz the config validation against an oracle written independently of the schema:
the pipeline refuses exactly the configs it should, with a message naming the key."""

import copy
import math
import os
import re

from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from forcechains.config.errors import ConfigError
from forcechains.config.validate import validate
from tests.conftest import SCHEMA

BASE = {
    "system": {"sites_per_row": 10, "rows": 10, "fraction_A": 0.5},
    "physics": {"K_rep": 1.0e5, "pressure": 4.0, "delta_cohesion": 0.01},
    "protocol": {"timestep": 5e-4, "damping": 1.0, "ke_threshold": 1e-9, "max_steps": 1000},
    "analysis": {"rdf_r_max": 3.0},  # g(r) must fit 10 x 10 discs: at most 3.346 at D_size 1
    "sweeps": {"disorder": {"D_size": [0.0, 0.1], "D_cohesion": [0.0]}},
    "seeds": [1, 2],
}
EXP = re.compile(r"^[-+]?(\d+(\.\d*)?|\.\d+)[eE][-+]?\d+$")


def num(v):
    """The number a config value stands for, or None (bools and other strings are not)."""
    if isinstance(v, bool):
        return None
    if isinstance(v, str) and EXP.match(v):
        return float(v)
    if isinstance(v, (int, float)) and math.isfinite(v):
        return v
    return None


def integer(v):
    """Integral numbers, 10.0 and "1e2" included (JSON Schema: 10.0 is an integer)."""
    n = num(v)
    return n is not None and float(n).is_integer()


def in_range(v, lo=None, hi=None, lo_open=False, hi_open=False):
    n = num(v)
    if n is None:
        return False
    if lo is not None and (n <= lo if lo_open else n < lo):
        return False
    return not (hi is not None and (n >= hi if hi_open else n > hi))


#: Optional keys the generator sets (the base config has none of them).
OPTIONAL = [
    ("protocol", k)
    for k in (
        "balance_tol",
        "check_every",
        "thermo_every",
        "thermostat",
        "checkpoint_every",
        "method",
        "stop",
        "force_tol",
        "velocity_tol",
        "skin",
    )
] + [
    ("execution", "tasks"),
    ("execution", "omp_threads"),
    ("system", "indenter"),
    ("system", "indenter_spacing"),
    *[
        ("analysis", k)
        for k in ("min_chain_size", "tie_tol", "stress_tol", "edge_mean", "rdf_r_max", "rdf_dr")
    ],
]


def oracle(c) -> bool:
    """Whether ``c`` is a valid config, by the rules the README states."""
    top = {"system", "physics", "protocol", "execution", "analysis", "sweeps", "seeds"}
    if not isinstance(c, dict) or set(c) - top:
        return False
    if not {"system", "physics", "protocol", "sweeps", "seeds"} <= set(c):
        return False
    s, p, q = c["system"], c["physics"], c["protocol"]
    if not all(isinstance(d, dict) for d in (s, p, q)):
        return False
    if set(s) - {"sites_per_row", "rows", "fraction_A", "indenter_spacing", "indenter"} or not {
        "sites_per_row",
        "rows",
        "fraction_A",
    } <= set(s):
        return False
    if not all(integer(s[k]) and in_range(s[k], 4, 1000) for k in ("sites_per_row", "rows")):
        return False
    if not in_range(s["fraction_A"], 0, 1) or (
        "indenter_spacing" in s and not in_range(s["indenter_spacing"], 0, 0.1, lo_open=True)
    ):
        return False
    if "indenter" in s and s["indenter"] not in ("plate", "points"):  # the two indenter models
        return False
    a = c.get("analysis", {})
    if not isinstance(a, dict) or set(a) - {
        "min_chain_size",
        "tie_tol",
        "stress_tol",
        "edge_mean",
        "rdf_r_max",
        "rdf_dr",
    }:
        return False
    if "edge_mean" in a and a["edge_mean"] not in ("magnitude", "signed", "repulsive"):  # the three readings
        return False
    if "min_chain_size" in a and not (integer(a["min_chain_size"]) and in_range(a["min_chain_size"], 1)):
        return False
    if any(k in a and not in_range(a[k], 0, 0.1) for k in ("tie_tol",)):  # a margin, at most 10 %
        return False
    if "stress_tol" in a and not in_range(a["stress_tol"], 0, 0.1, lo_open=True):
        return False
    if any(k in a and not in_range(a[k], 0, lo_open=True) for k in ("rdf_r_max", "rdf_dr")):
        return False
    if set(p) != {"K_rep", "pressure", "delta_cohesion"}:
        return False
    if not (
        in_range(p["K_rep"], 0, lo_open=True)
        and in_range(p["pressure"], 0, lo_open=True)
        and in_range(p["delta_cohesion"], 0.001, 0.5)
    ):
        return False
    required = {"timestep", "damping", "ke_threshold", "max_steps"}
    optional = {k for section, k in OPTIONAL if section == "protocol"}  # each has its rule below
    if not required <= set(q) or set(q) - required - optional:
        return False
    if not (
        in_range(q["timestep"], 0, 0.0015, lo_open=True)
        and in_range(q["damping"], 0, lo_open=True)
        and in_range(q["ke_threshold"], 0, lo_open=True)
        and integer(q["max_steps"])
        and in_range(q["max_steps"], 1)
    ):
        return False
    if "thermostat" in q and q["thermostat"] not in ("langevin", "viscous"):
        return False
    if "method" in q and q["method"] != "damped":
        return False
    if "stop" in q and q["stop"] not in ("ke", "force", "velocity"):
        return False
    bounds = {"force_tol": (0, 0.1), "velocity_tol": (0, None), "skin": (0, 2)}
    for k, (lo, hi) in bounds.items():
        if k in q and not in_range(q[k], lo, hi, lo_open=True):
            return False
    e = c.get("execution", {})  # MPI ranks and OpenMP threads: positive integers
    if not isinstance(e, dict) or set(e) - {"tasks", "omp_threads"}:
        return False
    if not all(integer(v) and in_range(v, 1) for v in e.values()):
        return False
    if "checkpoint_every" in q and not (
        integer(q["checkpoint_every"]) and in_range(q["checkpoint_every"], 0)
    ):
        return False
    for k in ("check_every", "thermo_every"):
        if k in q and not (integer(q[k]) and in_range(q[k], 1)):
            return False
    if "balance_tol" in q and not in_range(q["balance_tol"], 0, 0.1, lo_open=True):
        return False
    sw = c["sweeps"]
    if not isinstance(sw, dict) or not sw:
        return False
    for v in sw.values():
        if not isinstance(v, dict) or set(v) != {"D_size", "D_cohesion"}:
            return False
        for k in ("D_size", "D_cohesion"):
            lst = v[k]
            if not isinstance(lst, list) or not lst or not all(in_range(x, 0, 1) for x in lst):
                return False
            if len({num(x) for x in lst}) != len(lst):
                return False
    seeds = c["seeds"]
    if not isinstance(seeds, list) or not seeds or not all(integer(x) and in_range(x, 0) for x in seeds):
        return False
    if len({num(x) for x in seeds}) != len(seeds):
        return False
    # small-overlap model: mean lattice overlap P a / (sqrt(3) K) <= 1 % of the small radius
    P, K = num(p["pressure"]), num(p["K_rep"])
    for sweep in sw.values():
        for D in sweep["D_size"]:
            D = num(D)
            if P * (1 + 0.1 * D) / (math.sqrt(3) * K) > 0.01 * 0.5 * (1 - 0.1 * D):
                return False
    sizes = [num(D) for sweep in sw.values() for D in sweep["D_size"]]
    return rdf_fits(num(a.get("rdf_r_max", 5.0)), s, sizes)


def rdf_fits(r_max, s, sizes) -> bool:
    """g(r) fits every packing (README, "Making a sweep"): r_max below half the box width
    sites x 2 R_A, and at most half the least height less R_A (rounded down to 1e-3), the
    least height being the discs' area, radii 1 % short, at the densest fraction pi/sqrt(12)."""
    n, sites = num(s["sites_per_row"]) * num(s["rows"]), num(s["sites_per_row"])
    n_A = round(num(s["fraction_A"]) * n)
    for D in sizes:
        R_A, R_B = 0.5 + 0.05 * D, 0.5 - 0.05 * D
        width = 2 * R_A * sites
        height = math.pi * 0.99**2 * (n_A * R_A**2 + (n - n_A) * R_B**2) / (math.pi / math.sqrt(12) * width)
        if r_max >= width / 2 or r_max > math.floor((height / 2 - R_A) * 1000) / 1000:
            return False
    return True


VALUES = st.one_of(
    st.integers(-5, 2000),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(
        [
            0,
            1,
            4,
            0.5,
            1.0,
            1.5,
            -1,
            1e-3,
            2e-3,
            3e-3,
            0.1,
            "1.0e5",
            "4",
            "abc",
            None,
            True,
            [],
            [0.5],
            [0.5, 0.5],
            [1, 2],
            [-1],
            {},
            "langevin",
            "viscous",
            "nose",
            "plate",
            "points",
            "magnitude",
            "signed",
            "repulsive",
            "damped",
            "fire",  # a retired method: refused
            "ke",
            "force",
            "velocity",
            False,
            2.6,
            5.0,
            0.05,
            0.2,
            1e-5,
            10.0,
            60,
        ]
    ),
)


def paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from paths(v, (*prefix, i))


@st.composite
def configs(draw):
    cfg = copy.deepcopy(BASE)
    for _ in range(draw(st.integers(0, 3))):  # optional keys of every section, any value
        section, key = draw(st.sampled_from(OPTIONAL))
        cfg.setdefault(section, {})[key] = copy.deepcopy(draw(VALUES))
    for _ in range(draw(st.integers(0, 2))):
        all_paths = [p for p in paths(cfg) if p]
        path = draw(st.sampled_from(all_paths))
        node = cfg
        for k in path[:-1]:
            node = node[k]
        action = draw(st.sampled_from(["set", "set", "delete", "add"]))
        if action == "set":
            node[path[-1]] = copy.deepcopy(draw(VALUES))
        elif action == "delete" and isinstance(node, dict):
            del node[path[-1]]
        elif isinstance(node, dict):
            node["unknown_key"] = 1
    return cfg


#: Under mutmut (which sets MUTANT_UNDER_TEST) a mutant is judged on 100 configs and its
#: counterexample is not shrunk: a kill needs one failure, not the smallest one.
UNDER_MUTMUT = bool(os.environ.get("MUTANT_UNDER_TEST"))
PHASES = (Phase.explicit, Phase.reuse, Phase.generate) if UNDER_MUTMUT else tuple(Phase)


@settings(
    max_examples=100 if UNDER_MUTMUT else 400,
    phases=PHASES,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(configs())
def test_validation_matches_oracle(cfg):
    expected = oracle(copy.deepcopy(cfg))
    try:
        validate(copy.deepcopy(cfg), SCHEMA)
        accepted = True
    except ConfigError as err:
        accepted = False
        assert str(err).startswith("config key"), str(err)
    assert accepted == expected, cfg
    if accepted:  # integer fields are handed on as int
        out = validate(copy.deepcopy(cfg), SCHEMA)
        assert all(isinstance(s, int) for s in out["seeds"])
        assert isinstance(out["system"]["rows"], int) and isinstance(out["protocol"]["max_steps"], int)
