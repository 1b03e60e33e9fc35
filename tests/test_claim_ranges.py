"""Which D_size and D_cohesion each of the paper's claims reads (``forcechains.study.claims``):
the rise from 0 to the smallest D_size in (0, 0.01], the plateau over (0, 0.1], the decrease
from 0.1 to the largest beyond it, cohesion from the smallest to the largest D_cohesion run at
every D_size with two; a claim whose points the sweep lacks is not checked, and says why."""

import numpy as np
import xarray as xr

from forcechains.study.verdicts import FAILS, HOLDS, UNCHECKED
from tests.test_claims import check

SEEDS = (1, 2, 3)
NOISE = np.array([-0.004, 0.001, 0.003])


def sweep(nf: dict[float, float], coh: dict[tuple[float, float], float] | None = None) -> xr.Dataset:
    """Cohesionless N_F per D_size (exact at 0, else with the same small seed noise), and N_F
    and tension per (D_size, D_cohesion > 0) from ``coh`` (tension = D_cohesion there)."""
    sizes = sorted(nf)
    cohs = sorted({0.0} | {c for _, c in (coh or {})})
    shape = (len(sizes), len(cohs), len(SEEDS))
    NF, T, conv = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, -1)
    for i, s in enumerate(sizes):
        NF[i, 0] = nf[s] + NOISE * (s > 0)
        T[i, 0], conv[i, 0] = 0.0, 1
    for (s, c), v in (coh or {}).items():
        i, k = sizes.index(s), cohs.index(c)
        NF[i, k], T[i, k], conv[i, k] = v + NOISE, c + NOISE, 1
    dims = ("D_size", "D_cohesion", "seed")
    return xr.Dataset(
        {"N_F": (dims, NF), "fraction_tension": (dims, T), "converged": (dims, conv)},
        coords={"D_size": sizes, "D_cohesion": cohs, "seed": list(SEEDS)},
    )


def claim(ds, name):
    return next(c for c in check(ds) if c.name == name)


def test_the_rise_reads_the_smallest_d_size_up_to_0_01_inclusive():
    """D_size 0.01 is in the rise's range, 0.02 is not; a rise to less than half the largest
    mean N_F is no sharp rise; exactly half is."""
    at = claim(sweep({0.0: 0.0, 0.01: 0.4, 0.1: 0.4}), "rise")
    assert at.verdict == HOLDS and at.statement.startswith("sharp rise of N_F at small D_size (0 -> 0.01,")
    out = claim(sweep({0.0: 0.0, 0.02: 0.4, 0.1: 0.4}), "rise")
    assert (out.name, out.statement, out.verdict, out.numbers) == (
        "rise", "sharp rise of N_F at small D_size", UNCHECKED, "needs D_size 0 and (0, 0.01]"
    )  # fmt: skip
    assert claim(sweep({0.0: 0.0, 0.005: 0.1, 0.1: 0.4}), "rise").verdict == FAILS  # a quarter of the peak
    half = sweep({0.0: 0.0, 0.005: 0.2, 0.1: 0.4})
    half["N_F"].loc[{"D_size": 0.1, "D_cohesion": 0.0}] = 0.4
    half["N_F"].loc[{"D_size": 0.005, "D_cohesion": 0.0}] = 0.2
    assert claim(half, "rise").verdict == HOLDS  # the seeds' mean is exactly half the peak


def test_the_zero_claim_needs_the_perfect_lattice():
    none = claim(sweep({0.05: 0.4, 0.1: 0.4}), "zero")
    assert (none.name, none.verdict, none.numbers) == ("zero", UNCHECKED, "no converged case")
    assert none.statement == "N_F = 0 at D_size = 0 (perfect lattice)"
    some = sweep({0.0: 0.0, 0.1: 0.4})
    some["N_F"].loc[{"D_size": 0.0, "D_cohesion": 0.0, "seed": 2}] = 0.25
    z = claim(some, "zero")
    assert (z.verdict, z.numbers) == (FAILS, "max 0.250")


def test_the_plateau_needs_two_d_sizes_in_0_to_0_1_inclusive():
    two = claim(sweep({0.0: 0.0, 0.05: 0.4, 0.1: 0.4, 1.0: 0.3}), "plateau")
    assert two.verdict != UNCHECKED and two.tests == 1
    one = claim(sweep({0.0: 0.0, 0.05: 0.4, 0.2: 0.4}), "plateau")
    assert (one.name, one.statement, one.verdict, one.numbers) == (
        "plateau", "N_F constant for 0 < D_size <= 0.1", UNCHECKED, "needs two D_size in (0, 0.1]"
    )  # fmt: skip


def test_the_decrease_runs_from_0_1_to_the_largest_d_size_beyond_it():
    d = claim(sweep({0.0: 0.0, 0.1: 0.4, 0.5: 0.45, 1.0: 0.3}), "decrease")
    assert d.verdict == HOLDS and d.statement == "N_F decreases beyond D_size = 0.1 (0.1 -> 1)"
    none = claim(sweep({0.0: 0.0, 0.05: 0.4, 0.1: 0.4}), "decrease")
    assert (none.name, none.statement, none.verdict, none.numbers) == (
        "decrease", "N_F decreases beyond D_size = 0.1", UNCHECKED, "needs D_size 0.1 and > 0.1"
    )  # fmt: skip


def test_cohesion_reads_the_smallest_and_largest_cohesion_at_every_size_with_two():
    """N_F falls and tension grows from D_cohesion 0 to the largest run (here 1, with 0.5 between
    at D_size 0.1 only); a D_size with one D_cohesion is left out; with none, not checked."""
    ds = sweep({0.0: 0.0, 0.1: 0.4, 1.0: 0.3}, {(0.1, 0.5): 0.45, (0.1, 1.0): 0.3, (1.0, 1.0): 0.2})
    c, t = claim(ds, "cohesion"), claim(ds, "tension")
    assert c.verdict == t.verdict == HOLDS and c.tests == t.tests == 2
    assert "D_size 0.1 (0 -> 1)" in c.numbers and "D_size 1 (0 -> 1)" in c.numbers
    assert "D_size 0 " not in c.numbers and c.numbers.count("; D_size ") == 1
    assert c.statement == "N_F decreases with D_cohesion (every D_size)"
    assert t.statement == "more grains in tension (s < 0) as D_cohesion grows (every D_size)"
    assert c.numbers.split(": ")[0] == "D_size 0.1 (0 -> 1)" and c.numbers.endswith(f" {HOLDS}")
    none = claim(sweep({0.0: 0.0, 0.1: 0.4}), "cohesion")
    assert (none.name, none.verdict, none.numbers) == ("cohesion", UNCHECKED, "needs two D_cohesion values")
    lacking = sweep({0.0: 0.0, 0.1: 0.4}, {(0.1, 1.0): 0.3}).drop_vars("fraction_tension")
    t = claim(lacking, "tension")
    assert (t.name, t.verdict, t.numbers) == ("tension", UNCHECKED, "no fraction_tension in the dataset")
    assert t.statement == "more grains in tension (s < 0) as D_cohesion grows"


def test_the_claims_read_only_the_d_sizes_with_a_converged_cohesionless_case():
    """A D_size whose cohesionless cases all failed counts for no claim: here 0.01 gone, the rise
    has no small D_size to read."""
    ds = sweep({0.0: 0.0, 0.01: 0.4, 0.1: 0.4})
    ds["converged"].loc[{"D_size": 0.01, "D_cohesion": 0.0}] = 0
    ds["N_F"].loc[{"D_size": 0.01, "D_cohesion": 0.0}] = np.nan
    assert claim(ds, "rise").verdict == UNCHECKED
