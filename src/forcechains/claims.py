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
- The default margin 0.02 (``DEFAULT_MARGIN``) is the N_F error of the default protocol: at
  50 x 50 ``fast`` differs from the paper's protocol by 0.0015-0.023 in mean absolute N_F
  difference per group (``MARGIN_SOURCE``), so N_F differences below about 0.02 are within
  the protocol's error.
- A claim "at every D_size" or "for every pair" holds only if each of its tests does
  (an intersection-union test: level alpha without correction); "does not hold" from any one
  of m tests uses alpha / m (Bonferroni) for each of its one-sided tests. Each row says how
  many tests it makes.
- With one seed no comparative verdict is given: **not testable (1 seed)**.
- Order thresholds come from references the code computes, not from the run: |psi_6| = 1 of
  the perfect lattice and |psi_6| of uniform random points (a Poisson gas, ~0.37).
  "Near-hexagonal" is above 90 % of the way from random to lattice, "disordered" below half.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import xarray as xr

from .stats import Paired, paired

HOLDS, FAILS, UNRESOLVED, UNCHECKED, MEASURED = (
    "holds",
    "does not hold",
    "not resolved",
    "not checked",
    "measured",
)
ONE_SEED = "not testable (1 seed)"

#: The default equivalence margin in N_F (``analysis.claim_margin``) and where it comes from.
DEFAULT_MARGIN = 0.02
MARGIN_SOURCE = (
    "the default protocol's N_F error: at 50 x 50 `fast` differs from the paper's protocol by "
    "0.0015-0.023 in mean absolute N_F difference per group (D_size 0.05, 0.1, 1 x D_cohesion 0, "
    "0.01, 1; seeds 1-3 and 4-6; `docs/benchmarks/speed_vs_error/speed_vs_error.csv`, column "
    "e_N_F), so N_F differences below about 0.02 are within the protocol's error"
)

#: Fractions of the way from the random reference to the lattice (|psi_6| = 1).
ORDERED_FRACTION, DISORDERED_FRACTION = 0.9, 0.5


@dataclass
class Claim:
    name: str
    statement: str
    verdict: str
    numbers: str
    tests: int = 0
    #: smallest seed count that would resolve the claim's weakest test (None: not estimable)
    seeds_needed: int | None = None
    #: "constant" claims: the smallest margin the data establish at alpha, rounded up
    bound: float | None = None


@cache
def psi6_random(n: int = 3600, seed: int = 0) -> float:
    """Mean |psi_6| of ``n`` uniform random points in a square periodic-in-x slab."""
    from .order import mean_hexatic

    L = math.sqrt(n)
    rng = np.random.default_rng(seed)
    return mean_hexatic(rng.uniform(0, L, n), rng.uniform(0, L, n), L, L)


def order_thresholds() -> tuple[float, float]:
    """(ordered above, disordered below) in |psi_6|, from the references."""
    r = psi6_random()
    return r + ORDERED_FRACTION * (1 - r), r + DISORDERED_FRACTION * (1 - r)


def _has(ds: xr.Dataset, dim: str, value: float) -> bool:
    return dim in ds.coords and bool(np.isclose(ds[dim].values, value).any())


class _Sweep:
    """Seed vectors of a dataset's converged cases."""

    def __init__(self, ds: xr.Dataset, alpha: float, margin: float) -> None:
        self.ds, self.alpha, self.margin = ds, alpha, margin
        self.n_seeds = int(ds.sizes.get("seed", 0))

    def seeds(self, var: str, **sel) -> np.ndarray:
        v = self.ds[var].sel(**sel).where(self.ds["converged"].sel(**sel) == 1)
        return v.values.astype(float).ravel()

    def mean(self, var: str, **sel) -> float:
        v = self.seeds(var, **sel)
        return float(np.nanmean(v)) if np.isfinite(v).any() else math.nan

    def direction(self, d: Paired, sign: int, m: int = 1) -> str:
        """Verdict of "a - b has sign ``sign``" from the paired differences ``d``, as one of
        ``m`` tests: holds when significant at alpha (tested first, so a significant change
        smaller than the margin holds); does not hold when the opposite sign is significant,
        or TOST shows the change within ±margin (smaller than the protocol's error: not the
        paper's rise or fall), each at alpha / m; else not resolved."""
        if d.n < 2:
            return ONE_SEED if self.n_seeds == 1 else UNRESOLVED
        p_claim = d.p_greater() if sign > 0 else d.p_less()
        p_opposite = d.p_less() if sign > 0 else d.p_greater()
        if p_claim < self.alpha:
            return HOLDS
        if p_opposite < self.alpha / m or d.p_equivalent(self.margin) < self.alpha / m:
            return FAILS
        return UNRESOLVED

    def equivalence(self, d: Paired, m: int = 1) -> str:
        """Verdict of "a - b within ±margin": TOST at alpha holds; a one-sided test at
        alpha / m placing the difference below -margin or above +margin does not hold."""
        if d.n < 2:
            return ONE_SEED if self.n_seeds == 1 else UNRESOLVED
        if d.p_equivalent(self.margin) < self.alpha:
            return HOLDS
        if d.p_outside(self.margin) < self.alpha / m:
            return FAILS
        return UNRESOLVED


def _combine(verdicts: list[str]) -> str:
    """All of several tests (intersection-union): holds if each holds."""
    if not verdicts:
        return UNCHECKED
    if ONE_SEED in verdicts:
        return ONE_SEED
    if all(v == HOLDS for v in verdicts):
        return HOLDS
    if FAILS in verdicts:
        return FAILS
    return UNRESOLVED


def _fmt(d: Paired) -> str:
    return f"{d.mean:+.3f} ± {d.se:.3f} (n={d.n})" if d.n > 1 else f"{d.mean:+.3f} (n={d.n})"


def _needed(ds: list[Paired], alpha: float) -> int | None:
    counts = [d.seeds_to_resolve(alpha) for d in ds]
    return None if not counts or None in counts else max(counts)


def _bound(bounds: list[float]) -> float | None:
    """The claim's equivalence bound: the largest of its pairs', rounded up to the next 0.001
    (so TOST passes at it); None if a pair has fewer than two seeds."""
    if not bounds or not all(math.isfinite(b) for b in bounds):
        return None
    return (math.floor(max(bounds) * 1000) + 1) / 1000


def check(ds: xr.Dataset, alpha: float = 0.05, margin: float = DEFAULT_MARGIN) -> list[Claim]:
    """All claims, in the paper's order, under the rules of the module docstring."""
    sw = _Sweep(ds, alpha, margin)
    out: list[Claim] = []
    dis = _has(ds, "D_cohesion", 0.0)
    sizes = [float(v) for v in ds["D_size"].values] if dis else []
    sizes = [s for s in sizes if np.isfinite(sw.mean("N_F", D_size=s, D_cohesion=0.0))]

    def nf(s: float) -> np.ndarray:
        return sw.seeds("N_F", D_size=s, D_cohesion=0.0)

    # 1. N_F = 0 for the perfect lattice: exact, in every converged seed
    if 0.0 in sizes:
        v = nf(0.0)
        v = v[np.isfinite(v)]
        ok = bool(np.all(v == 0.0))
        out.append(
            Claim(
                "zero",
                "N_F = 0 at D_size = 0 (perfect lattice)",
                HOLDS if ok else FAILS,
                f"max {v.max():.3f}",
            )
        )
    else:
        out.append(Claim("zero", "N_F = 0 at D_size = 0 (perfect lattice)", UNCHECKED, "no converged case"))

    small = [s for s in sizes if 0 < s <= 0.01]
    plateau = [s for s in sizes if 0 < s <= 0.1]
    beyond = [s for s in sizes if s > 0.1]

    # 2. sharp rise at small D_size: N_F(s0) > N_F(0), and at least half the largest mean
    if 0.0 in sizes and small:
        s0 = min(small)
        d = paired(nf(s0), nf(0.0))
        peak = max(sw.mean("N_F", D_size=s, D_cohesion=0.0) for s in sizes)
        v = sw.direction(d, +1)
        if v == HOLDS and sw.mean("N_F", D_size=s0, D_cohesion=0.0) < 0.5 * peak:
            v = FAILS
        out.append(
            Claim(
                "rise",
                f"sharp rise of N_F at small D_size (0 -> {s0:g}, to at least half the peak)",
                v,
                f"N_F({s0:g}) - N_F(0) = {_fmt(d)}; largest mean N_F = {peak:.3f}",
                1,
                _needed([d], alpha),
            )
        )
    else:
        out.append(
            Claim("rise", "sharp rise of N_F at small D_size", UNCHECKED, "needs D_size 0 and (0, 0.01]")
        )

    # 3. plateau up to D_size ~ 0.1: every pair of plateau points equivalent within the margin
    if len(plateau) >= 2:
        pairs = [(a, b) for k, a in enumerate(plateau) for b in plateau[k + 1 :]]
        diffs = {(a, b): paired(nf(b), nf(a)) for a, b in pairs}
        verdicts = [sw.equivalence(d, len(pairs)) for d in diffs.values()]
        worst = max(diffs.items(), key=lambda kv: abs(kv[1].mean))
        outside = min(diffs.items(), key=lambda kv: kv[1].p_outside(margin))
        bound = _bound([d.equivalence_bound(alpha) for d in diffs.values()])
        means = ", ".join(f"{x:g}: {sw.mean('N_F', D_size=x, D_cohesion=0.0):.3f}" for x in plateau)
        numbers = (
            f"means {means}; largest pair difference {worst[0][1]:g} - {worst[0][0]:g} = {_fmt(worst[1])}"
        )
        if bound is not None:
            numbers += (
                f"; smallest p of a pair outside ±{margin:g}: {outside[1].p_outside(margin):.2g} "
                f"({outside[0][1]:g} - {outside[0][0]:g}; alpha/{len(pairs)} = {alpha / len(pairs):.2g}); "
                f"equivalence bound ±{bound:.3f} (largest over pairs of |mean| + t({1 - alpha:g}, n-1) se)"
            )
        out.append(
            Claim(
                "plateau",
                f"N_F constant for 0 < D_size <= 0.1 (within ±{margin:g})",
                _combine(verdicts),
                numbers,
                len(pairs),
                bound=bound,
            )
        )
    else:
        out.append(
            Claim("plateau", "N_F constant for 0 < D_size <= 0.1", UNCHECKED, "needs two D_size in (0, 0.1]")
        )

    # 4. decrease beyond 0.1
    if beyond and 0.1 in sizes:
        top = max(beyond)
        d = paired(nf(top), nf(0.1))
        out.append(
            Claim(
                "decrease",
                f"N_F decreases beyond D_size = 0.1 (0.1 -> {top:g})",
                sw.direction(d, -1),
                f"N_F({top:g}) - N_F(0.1) = {_fmt(d)}",
                1,
                _needed([d], alpha),
            )
        )
    else:
        out.append(
            Claim("decrease", "N_F decreases beyond D_size = 0.1", UNCHECKED, "needs D_size 0.1 and > 0.1")
        )

    # 5 and 6. cohesion: N_F decreases, tension grows (0 -> largest D_cohesion), every D_size
    coh = sorted(float(c) for c in ds["D_cohesion"].values)
    for var, name, statement, sign in (
        ("N_F", "cohesion", "N_F decreases with D_cohesion", -1),
        ("fraction_tension", "tension", "more grains in tension (s < 0) as D_cohesion grows", +1),
    ):
        if var not in ds:
            out.append(Claim(name, statement, UNCHECKED, f"no {var} in the dataset"))
            continue
        spans, tests = [], []
        for dsz in [float(v) for v in ds["D_size"].values]:
            pts = [c for c in coh if np.isfinite(sw.mean(var, D_size=dsz, D_cohesion=c))]
            if len(pts) < 2:
                continue
            d = paired(
                sw.seeds(var, D_size=dsz, D_cohesion=pts[-1]), sw.seeds(var, D_size=dsz, D_cohesion=pts[0])
            )
            spans.append((dsz, pts[0], pts[-1]))
            tests.append(d)
        # "does not hold" from any of the m D_size uses alpha / m (module docstring)
        verdicts = [sw.direction(d, sign, len(tests)) for d in tests]
        rows = [
            f"D_size {dsz:g} ({c0:g} -> {c1:g}): {_fmt(d)} {v}"
            for (dsz, c0, c1), d, v in zip(spans, tests, verdicts, strict=True)
        ]
        if verdicts:
            out.append(
                Claim(
                    name,
                    statement + " (every D_size)",
                    _combine(verdicts),
                    "; ".join(rows),
                    len(verdicts),
                    _needed(tests, alpha),
                )
            )
        else:
            out.append(Claim(name, statement, UNCHECKED, "needs two D_cohesion values"))

    out += _order_claims(ds, sw, sizes)
    return out


def _order_claims(ds: xr.Dataset, sw: _Sweep, sizes: list[float]) -> list[Claim]:
    hi, lo = order_thresholds()
    ref = f"thresholds from the references: random {psi6_random():.3f}, lattice 1"
    if "psi6" not in ds or not sizes:
        return [Claim("order", "near-hexagonal up to D_size 0.1, disordered at 1", UNCHECKED, "no psi6")]
    psi = {s: sw.mean("psi6", D_size=s, D_cohesion=0.0) for s in sizes}
    out = []
    ordered = [s for s in sizes if s <= 0.1]
    if ordered and 1.0 in sizes:
        ok = all(psi[s] > hi for s in ordered) and psi[1.0] < lo
        out.append(
            Claim(
                "order",
                f"near-hexagonal up to D_size 0.1 (|psi6| > {hi:.3f}), disordered at 1 (< {lo:.3f})",
                HOLDS if ok else FAILS,
                "; ".join(f"{s:g}: {psi[s]:.3f}" for s in ordered) + f"; 1: {psi[1.0]:.3f} ({ref})",
                len(ordered) + 1,
            )
        )
    else:
        out.append(
            Claim("order", "near-hexagonal up to D_size 0.1, disordered at 1", UNCHECKED, "cases missing")
        )
    statement = f"size -> positional disorder: D_size where mean |psi6| falls below {hi:.3f}"
    pts = [(s, psi[s]) for s in sizes]
    for (a, pa), (b, pb) in zip(pts, pts[1:], strict=False):
        if pa >= hi > pb:
            d = a + (pa - hi) / (pa - pb) * (b - a)
            numbers = f"D_size ≈ {d:.2f} (linear between {a:g}: {pa:.3f} and {b:g}: {pb:.3f})"
            break
    else:
        numbers = f"no crossing in D_size {pts[0][0]:g}–{pts[-1][0]:g}"
    out.append(Claim("transition", statement, MEASURED, numbers))
    return out


def header(ds: xr.Dataset, alpha: float, margin: float) -> list[str]:
    n_seeds = ds.sizes.get("seed", 0)
    n_bad = int((ds["converged"] == 0).sum())
    return [
        "# The paper's claims, checked by this run",
        "",
        f"{n_seeds} seed(s) per point. "
        + (f"{n_bad} case(s) did not converge and are left out. " if n_bad else "All cases converged. ")
        + f"Rules: differences are paired by seed; 'decreases'/'rises' is a one-sided paired t-test at "
        f"alpha = {alpha:g} (holds if significant; does not hold if the opposite is significant or the two "
        f"are equivalent within the margin, i.e. any change is smaller than it; else not resolved); "
        f"'constant' is an equivalence test against the declared margin ±{margin:g} in N_F: it holds if "
        "every pair passes TOST (two one-sided tests at alpha), does not hold only if a pair lies "
        "significantly outside the margin (one-sided test of mean < -margin or > +margin), else not "
        "resolved (a significant difference inside the margin is no failure); its row also gives the "
        "equivalence bound, the smallest margin the data establish at alpha (per pair |mean| + "
        f"t({1 - alpha:g}, n-1) se, the largest over pairs, rounded up). The margin is "
        f"`analysis.claim_margin`, declared before the run; its default {DEFAULT_MARGIN:g} is "
        f"{MARGIN_SOURCE}. A claim over several D_size or pairs holds only if every test does "
        "(intersection-union, no correction needed), its 'does not hold' from any of m tests uses "
        "alpha/m; one seed gives no comparative verdict. Order thresholds come from |psi_6| of a "
        "random point set and of the lattice, not from the run. Differences: mean ± standard error "
        "over seeds. 'seeds to resolve': the smallest seed count at which the measured mean difference "
        "(in its own direction), with the measured spread, would pass the one-sided test.",
        "",
        "| claim | verdict | tests | numbers | seeds to resolve |",
        "|---|---|---|---|---|",
    ]


def shown(c: Claim) -> str:
    """The statement as the table shows it: a "constant" claim with its equivalence bound."""
    if c.bound is None:
        return c.statement
    return f"{c.statement}; constant within ±{c.bound:.3f}: holds (the bound the data establish)"


def to_markdown(
    claims: list[Claim], ds: xr.Dataset, alpha: float = 0.05, margin: float = DEFAULT_MARGIN
) -> str:
    lines = header(ds, alpha, margin)

    def cell(text: str) -> str:
        return text.replace("|", "\\|")

    lines += [
        f"| {cell(shown(c))} | **{c.verdict}** | {c.tests or '—'} | {cell(c.numbers)} "
        f"| {c.seeds_needed or '—'} |"
        for c in claims
    ]
    return "\n".join(lines) + "\n"
