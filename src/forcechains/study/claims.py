"""The paper's qualitative claims as statistical tests on a sweep's dataset.

Rules (also written in the table's header):
- Comparisons are paired by seed: the same seed gives the same A/B assignment at every
  D_size and the same packing at every D_cohesion. Only converged cases enter.
- "rises" / "decreases": a one-sided paired t-test at level ``alpha`` on the seed
  differences. It **holds** when significant; **does not hold** when the opposite direction
  is significant or the two are equivalent within ``margin`` (TOST: any change is smaller
  than the margin, so not the paper's rise or fall); otherwise **not resolved**. A
  significant change smaller than the margin still holds (the direction is tested first).
- "constant within ±margin": an equivalence test against ``margin``, declared in the config
  before the run (``analysis.claim_margin``). It **holds** when every pair passes TOST (two
  one-sided tests, each at ``alpha``); **does not hold** only when a pair lies significantly
  *outside* ±margin (the one-sided test of mean < -margin or of mean > +margin); otherwise
  **not resolved**: a significant difference inside the margin is not a failure. The row
  also gives the **equivalence bound**, the smallest margin the data establish at ``alpha``:
  per pair |mean| + t(1 - alpha, n - 1) se (TOST passes for any margin above it), the
  largest over the pairs, rounded up to the next 0.001: "constant within ±bound" holds.
- The default margin 0.02 (the schema's ``analysis.claim_margin``) is the N_F error of the
  default protocol: at 50 x 50 ``fast`` differs from the paper's protocol by 0.0015-0.023
  in mean absolute N_F difference per group (``MARGIN_SOURCE``), so N_F differences below
  about 0.02 are within the protocol's error.
- A claim "at every D_size" or "for every pair" holds only if each of its tests does
  (an intersection-union test: level alpha without correction); "does not hold" from any one
  of m tests uses alpha / m (Bonferroni) for each of its one-sided tests. Each row says how
  many tests it makes.
- With one seed no comparative verdict is given: **not testable (1 seed)**.
- Packing order (docs/model.md, "Packing order") is judged between two references the
  pipeline builds: the perfect lattice (exact: local |psi_6| = global |<psi_6>| = 1, g(r) at
  its first minimum 0, no spread) and the amorphous reference (``order_reference``: the same
  grains, box, load and protocol from random positions; several seeds, ``ref_*`` variables).
  Each of the three measures (ORDER_MEASURES) places the cases at a fraction of the way from
  the reference (0) to the lattice (1). "Near-hexagonal" at a D_size: beyond 90 % of the way
  (ORDERED_FRACTION); "disordered": short of half way (DISORDERED_FRACTION), nearer the
  amorphous packing than the lattice. Each is an unpaired one-sided Welch t-test at ``alpha``
  of the cases' seeds against the reference's (``claim_statistics.Between``): holds when the cases lie
  significantly on the claim's side; does not hold when significantly on the other side (at
  alpha / m for a claim of m tests); else not resolved. A claim holds only if every measure
  (and every D_size) does. The reference is the one at the case's D_size where
  ``order_reference`` has it, else the one at its largest D_size. One seed in the sweep or the
  reference: not testable. Without a reference the order claims are not checked.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .axis_select import at_default
from .claim_statistics import paired
from .order_claims import packing_order_claims
from .verdicts import (
    FAILS,
    FALLS,
    HOLDS,
    RISES,
    UNCHECKED,
    Claim,
    Sweep,
    claim_bound,
    combine,
    has_value,
    paired_text,
    seeds_to_resolve_all,
)


def check(ds: xr.Dataset, alpha: float, margin: float) -> list[Claim]:
    """All claims, in the paper's order, under the rules of the module docstring; on a
    dataset with extra axes (``forcechains.config.axes``), at each one's default."""
    ds = at_default(ds)
    sw = Sweep(ds, alpha, margin)
    dis = has_value(ds, "D_cohesion", 0.0)
    sizes = [float(v) for v in ds["D_size"].values] if dis else []
    sizes = [s for s in sizes if np.isfinite(sw.mean("N_F", D_size=s, D_cohesion=0.0))]
    out = [zero_claim(sw, sizes), rise_claim(sw, sizes), plateau_claim(sw, sizes), decrease_claim(sw, sizes)]
    out += cohesion_claims(ds, sw)
    out += packing_order_claims(ds, sw, sizes)
    return out


def _nf(sw: Sweep, s: float) -> np.ndarray:
    """The seeds' N_F of the cohesionless cases at D_size ``s``."""
    return sw.seeds("N_F", D_size=s, D_cohesion=0.0)


def _mean_nf(sw: Sweep, s: float) -> float:
    return sw.mean("N_F", D_size=s, D_cohesion=0.0)


def zero_claim(sw: Sweep, sizes: list[float]) -> Claim:
    """1. N_F = 0 for the perfect lattice: exact, in every converged seed."""
    statement = "N_F = 0 at D_size = 0 (perfect lattice)"
    if 0.0 not in sizes:
        return Claim("zero", statement, UNCHECKED, "no converged case")
    v = _nf(sw, 0.0)
    v = v[np.isfinite(v)]
    return Claim("zero", statement, HOLDS if bool(np.all(v == 0.0)) else FAILS, f"max {v.max():.3f}")


def rise_claim(sw: Sweep, sizes: list[float]) -> Claim:
    """2. Sharp rise at small D_size: N_F(s0) > N_F(0), and at least half the largest mean."""
    small = [s for s in sizes if 0 < s <= 0.01]
    if not (0.0 in sizes and small):
        return Claim("rise", "sharp rise of N_F at small D_size", UNCHECKED, "needs D_size 0 and (0, 0.01]")
    s0 = min(small)
    d = paired(_nf(sw, s0), _nf(sw, 0.0))
    peak = max(_mean_nf(sw, s) for s in sizes)
    v = sw.direction(d, RISES)
    if v == HOLDS and _mean_nf(sw, s0) < 0.5 * peak:
        v = FAILS
    return Claim(
        "rise",
        f"sharp rise of N_F at small D_size (0 -> {s0:g}, to at least half the peak)",
        v,
        f"N_F({s0:g}) - N_F(0) = {paired_text(d)}; largest mean N_F = {peak:.3f}",
        1,
        seeds_to_resolve_all([d], sw.alpha),
    )


def plateau_claim(sw: Sweep, sizes: list[float]) -> Claim:
    """3. Plateau up to D_size ~ 0.1: every pair of plateau points equivalent within the margin."""
    plateau = [s for s in sizes if 0 < s <= 0.1]
    if len(plateau) < 2:
        return Claim(
            "plateau", "N_F constant for 0 < D_size <= 0.1", UNCHECKED, "needs two D_size in (0, 0.1]"
        )
    alpha, margin = sw.alpha, sw.margin
    pairs = [(a, b) for k, a in enumerate(plateau) for b in plateau[k + 1 :]]
    diffs = {(a, b): paired(_nf(sw, b), _nf(sw, a)) for a, b in pairs}
    verdicts = [sw.equivalence(d, len(pairs)) for d in diffs.values()]
    (wa, wb), worst = max(diffs.items(), key=lambda kv: abs(kv[1].mean))
    (oa, ob), outside = min(diffs.items(), key=lambda kv: kv[1].p_outside(margin))
    bound = claim_bound([d.equivalence_bound(alpha) for d in diffs.values()])
    means = ", ".join(f"{x:g}: {_mean_nf(sw, x):.3f}" for x in plateau)
    numbers = f"means {means}; largest pair difference {wb:g} - {wa:g} = {paired_text(worst)}"
    if bound is not None:
        numbers += (
            f"; smallest p of a pair outside ±{margin:g}: {outside.p_outside(margin):.2g} "
            f"({ob:g} - {oa:g}; alpha/{len(pairs)} = {alpha / len(pairs):.2g}); "
            f"equivalence bound ±{bound:.3f} (largest over pairs of |mean| + t({1 - alpha:g}, n-1) se)"
        )
    statement = f"N_F constant for 0 < D_size <= 0.1 (within ±{margin:g})"
    return Claim("plateau", statement, combine(verdicts), numbers, len(pairs), bound=bound)


def decrease_claim(sw: Sweep, sizes: list[float]) -> Claim:
    """4. N_F decreases beyond D_size 0.1 (0.1 -> the largest D_size)."""
    beyond = [s for s in sizes if s > 0.1]
    if not (beyond and 0.1 in sizes):
        return Claim("decrease", "N_F decreases beyond D_size = 0.1", UNCHECKED, "needs D_size 0.1 and > 0.1")
    top = max(beyond)
    d = paired(_nf(sw, top), _nf(sw, 0.1))
    return Claim(
        "decrease",
        f"N_F decreases beyond D_size = 0.1 (0.1 -> {top:g})",
        sw.direction(d, FALLS),
        f"N_F({top:g}) - N_F(0.1) = {paired_text(d)}",
        1,
        seeds_to_resolve_all([d], sw.alpha),
    )


def cohesion_claims(ds: xr.Dataset, sw: Sweep) -> list[Claim]:
    """5 and 6. Cohesion: N_F decreases, tension grows (0 -> largest D_cohesion), every D_size."""
    return [
        _cohesion_claim(ds, sw, "N_F", "cohesion", "N_F decreases with D_cohesion", FALLS),
        _cohesion_claim(
            ds, sw, "fraction_tension", "tension", "more grains in tension (s < 0) as D_cohesion grows", RISES
        ),
    ]


def _cohesion_claim(ds: xr.Dataset, sw: Sweep, var: str, name: str, statement: str, sign: int) -> Claim:
    """``var`` moves with sign ``sign`` from the smallest to the largest D_cohesion run, at
    every D_size with two of them."""
    if var not in ds:
        return Claim(name, statement, UNCHECKED, f"no {var} in the dataset")
    coh = sorted(float(c) for c in ds["D_cohesion"].values)
    spans, tests = [], []
    for dsz in [float(v) for v in ds["D_size"].values]:
        pts = [c for c in coh if np.isfinite(sw.mean(var, D_size=dsz, D_cohesion=c))]
        if len(pts) < 2:
            continue
        tests.append(
            paired(
                sw.seeds(var, D_size=dsz, D_cohesion=pts[-1]), sw.seeds(var, D_size=dsz, D_cohesion=pts[0])
            )
        )
        spans.append((dsz, pts[0], pts[-1]))
    if not tests:
        return Claim(name, statement, UNCHECKED, "needs two D_cohesion values")
    # "does not hold" from any of the m D_size uses alpha / m (module docstring)
    verdicts = [sw.direction(d, sign, len(tests)) for d in tests]
    rows = [
        f"D_size {dsz:g} ({c0:g} -> {c1:g}): {paired_text(d)} {v}"
        for (dsz, c0, c1), d, v in zip(spans, tests, verdicts, strict=True)
    ]
    return Claim(
        name,
        statement + " (every D_size)",
        combine(verdicts),
        "; ".join(rows),
        len(verdicts),
        seeds_to_resolve_all(tests, sw.alpha),
    )
