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
- Packing order (docs/model.md, "Packing order") is judged between two references the
  pipeline builds: the perfect lattice (exact: local |psi_6| = global |<psi_6>| = 1, g(r) at
  its first minimum 0, no spread) and the amorphous reference (``order_reference``: the same
  grains, box, load and protocol from random positions; several seeds, ``ref_*`` variables).
  Each of the three measures (ORDER_MEASURES) places the cases at a fraction of the way from
  the reference (0) to the lattice (1). "Near-hexagonal" at a D_size: beyond 90 % of the way
  (ORDERED_FRACTION); "disordered": short of half way (DISORDERED_FRACTION), nearer the
  amorphous packing than the lattice. Each is an unpaired one-sided Welch t-test at ``alpha``
  of the cases' seeds against the reference's (``stats.Between``): holds when the cases lie
  significantly on the claim's side; does not hold when significantly on the other side (at
  alpha / m for a claim of m tests); else not resolved. A claim holds only if every measure
  (and every D_size) does. The reference is the one at the case's D_size where
  ``order_reference`` has it, else the one at its largest D_size. One seed in the sweep or the
  reference: not testable. Without a reference the order claims are not checked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..config.axes import at_default
from ..infra.stats import Between, Paired, between, paired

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

#: Fractions of the way from the amorphous reference to the lattice: "near-hexagonal" beyond
#: the first, "disordered" short of the second (nearer the reference than the lattice).
ORDERED_FRACTION, DISORDERED_FRACTION = 0.9, 0.5

#: The order measures: dataset variable, label, the perfect lattice's exact value.
ORDER_MEASURES = (
    ("psi6", "local |psi6|", 1.0),
    ("psi6_global", "global |<psi6>|", 1.0),
    ("g_first_min", "g(r) first minimum", 0.0),
)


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
    """All claims, in the paper's order, under the rules of the module docstring; on a
    dataset with extra axes (``forcechains.config.axes``), at each one's default."""
    ds = at_default(ds)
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


class _Reference:
    """The amorphous reference's converged seed values (``ref_*`` variables, dims ref_D_size
    and ref_seed), as a dataset holds them."""

    def __init__(self, ds: xr.Dataset) -> None:
        self.ds = ds
        self.present = "ref_converged" in ds and int(ds.sizes.get("ref_D_size", 0)) > 0
        self.n_seeds = int(ds.sizes.get("ref_seed", 0)) if self.present else 0
        self.sizes = [float(v) for v in ds["ref_D_size"].values] if self.present else []

    def size_for(self, D_size: float) -> float:
        """The reference D_size a case's D_size is judged against: its own where run, else
        the largest."""
        same = [s for s in self.sizes if np.isclose(s, D_size)]
        return same[0] if same else max(self.sizes)

    def seeds(self, var: str, D_size: float) -> np.ndarray:
        sel = dict(ref_D_size=D_size)
        v = self.ds[f"ref_{var}"].sel(**sel).where(self.ds["ref_converged"].sel(**sel) == 1)
        return v.values.astype(float).ravel()


def _spread(values: np.ndarray, count: bool = True) -> str:
    """'mean ± sd (n=k)' over the finite seed values ('mean (n=1)' for one; without the
    count where ``count`` is false)."""
    v = values[np.isfinite(values)]
    n = f" (n={v.size})" if count else ""
    if v.size == 0:
        return "—"
    if v.size == 1:
        return f"{v[0]:.3f}{n}"
    return f"{v.mean():.3f} ± {v.std(ddof=1):.3f}{n}"


def _placed(sw: _Sweep, ref: _Reference, b: Between, phi: float, ordered: bool, m: int) -> str:
    """Verdict of "the cases lie beyond ``phi`` of the way to the lattice" (``ordered``) or
    "short of ``phi``", as one of ``m`` tests (module docstring)."""
    if b.n_cases < 2 or b.n_reference < 2:
        return ONE_SEED if 1 in (sw.n_seeds, ref.n_seeds) else UNRESOLVED
    p_claim, p_opposite = (b.p_beyond(phi), b.p_short(phi)) if ordered else (b.p_short(phi), b.p_beyond(phi))
    if p_claim < sw.alpha:
        return HOLDS
    if p_opposite < sw.alpha / m:
        return FAILS
    return UNRESOLVED


def _order_claims(ds: xr.Dataset, sw: _Sweep, sizes: list[float]) -> list[Claim]:
    """The claims "near-hexagonal up to D_size 0.1" and "disordered at D_size 1", judged between the
    lattice and the amorphous reference (module docstring), and the D_size where local
    |psi6| leaves the near-hexagonal range (measured)."""
    way = "of the way from the amorphous reference to the lattice"
    near = f"near-hexagonal up to D_size 0.1 (beyond {ORDERED_FRACTION:.0%} {way})"
    dis = f"disordered at D_size 1 (short of {DISORDERED_FRACTION:.0%} {way})"
    transition = "size -> positional disorder: D_size where local |psi6| falls below the near-hexagonal line"
    named = (("order", near), ("disorder", dis), ("transition", transition))
    ref = _Reference(ds)
    measures = [m for m in ORDER_MEASURES if m[0] in ds and f"ref_{m[0]}" in ds]
    if not ref.present or not measures:
        why = "no amorphous reference (order_reference) in the dataset"
        return [Claim(n, t, UNCHECKED, why) for n, t in named]
    if not sizes:
        return [Claim(n, t, UNCHECKED, "no converged case") for n, t in named]

    def cases(var: str, s: float) -> np.ndarray:
        return sw.seeds(var, D_size=s, D_cohesion=0.0)

    def row(var: str, label: str, exact: float, pts: list[float], phi: float, ordered: bool, m: int):
        """One measure's tests over the D_size ``pts``, and its text: the references', the
        cases' values (mean ± sd over seeds), where they lie, the weakest p, the verdict."""
        tests = [between(cases(var, s), ref.seeds(var, ref.size_for(s)), exact) for s in pts]
        verdicts = [_placed(sw, ref, b, phi, ordered, m) for b in tests]
        refs = sorted({ref.size_for(s) for s in pts})
        text = f"{label}: " + ", ".join(
            f"amorphous (D_size {rs:g}) {_spread(ref.seeds(var, rs))}" for rs in refs
        )
        text += f", lattice {exact:g}; D_size " + ", ".join(f"{s:g}: {_spread(cases(var, s))}" for s in pts)
        fracs = sorted(
            {f"{b.fraction:.0%}" for b in tests if math.isfinite(b.fraction)}, key=lambda t: float(t[:-1])
        )
        if fracs:
            text += f"; {fracs[0]}{'–' + fracs[-1] if len(fracs) > 1 else ''} of the way"
        ps = [b.p_beyond(phi) if ordered else b.p_short(phi) for b in tests]
        ps = [p for p in ps if math.isfinite(p)]
        if ps:
            text += f", {'largest ' if len(ps) > 1 else ''}p {max(ps):.2g}"
        verdict = _combine(verdicts)
        others = [f"{s:g} {v}" for s, v in zip(pts, verdicts, strict=True) if v != verdict]
        text += f": {verdict}" + (f" ({', '.join(others)})" if others else "")
        return verdicts, text

    out = []
    ordered_sizes = [s for s in sizes if s <= 0.1]
    for name, statement, pts, phi, is_ordered in (
        ("order", near, ordered_sizes, ORDERED_FRACTION, True),
        ("disorder", dis, [1.0] if 1.0 in sizes else [], DISORDERED_FRACTION, False),
    ):
        if not pts:
            out.append(Claim(name, statement, UNCHECKED, "cases missing"))
            continue
        m = len(pts) * len(measures)
        verdicts, rows = [], []
        for var, label, exact in measures:
            v, text = row(var, label, exact, pts, phi, is_ordered, m)
            verdicts += v
            rows.append(text)
        out.append(Claim(name, statement, _combine(verdicts), " — ".join(rows), m))

    # where local |psi6| crosses the near-hexagonal line of the reference at the largest D_size
    r_size = max(ref.sizes)
    r_psi = ref.seeds("psi6", r_size)
    r_psi = r_psi[np.isfinite(r_psi)]
    if "psi6" not in ds or r_psi.size == 0:
        out.append(Claim("transition", transition, UNCHECKED, "no local |psi6| of the reference"))
        return out
    hi = float(r_psi.mean()) + ORDERED_FRACTION * (1.0 - float(r_psi.mean()))
    psi = {s: sw.mean("psi6", D_size=s, D_cohesion=0.0) for s in sizes}
    pts = [(s, psi[s]) for s in sizes]
    line = (
        f"line {hi:.3f}: {ORDERED_FRACTION:.0%} of the way from the amorphous reference "
        f"(D_size {r_size:g}, {r_psi.mean():.3f}) to the lattice"
    )
    for (a, pa), (b, pb) in zip(pts, pts[1:], strict=False):
        if pa >= hi > pb:
            d = a + (pa - hi) / (pa - pb) * (b - a)
            numbers = f"D_size ≈ {d:.2f} (linear between {a:g}: {pa:.3f} and {b:g}: {pb:.3f}; {line})"
            break
    else:
        numbers = f"no crossing in D_size {pts[0][0]:g}–{pts[-1][0]:g} ({line})"
    out.append(Claim("transition", transition, MEASURED, numbers))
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
        "alpha/m; one seed gives no comparative verdict. Packing order is judged between the perfect "
        "lattice (local |psi6| = global |<psi6>| = 1, g(r) first minimum 0, exact) and the amorphous "
        "reference (the same grains, box, load and protocol started from random non-overlapping "
        f"positions, its own seeds): each measure places the cases a fraction of the way from the "
        f"reference to the lattice; 'near-hexagonal' is beyond {ORDERED_FRACTION:.0%}, 'disordered' short "
        f"of {DISORDERED_FRACTION:.0%}, each an unpaired one-sided Welch t-test at alpha of the cases' "
        "seeds against the reference's (holds if significant on the claim's side, does not hold if "
        "significant on the other at alpha/m, else not resolved), every measure and D_size required; "
        "order values: mean ± sd over seeds. Differences: mean ± standard error over seeds. 'seeds to "
        "resolve': the smallest seed count at which the measured mean difference (in its own "
        "direction), with the measured spread, would pass the one-sided test.",
        "",
        "| claim | verdict | tests | numbers | seeds to resolve |",
        "|---|---|---|---|---|",
    ]


def shown(c: Claim) -> str:
    """The statement as the table shows it: a "constant" claim with its equivalence bound."""
    if c.bound is None:
        return c.statement
    return f"{c.statement}; constant within ±{c.bound:.3f}: holds (the bound the data establish)"


def order_table(ds: xr.Dataset) -> list[str]:
    """Markdown lines: the packing order of every group of converged cases, of the perfect
    lattice (exact) and of the amorphous reference, mean ± sd over seeds, for each of
    ORDER_MEASURES in the dataset (none without local |psi6|)."""
    measures = [m for m in ORDER_MEASURES if m[0] in ds]
    if "psi6" not in ds:
        return []
    head = "| packing | seeds | " + " | ".join(label.replace("|", "\\|") for _, label, _ in measures) + " |"
    lines = [
        "",
        "## Packing order (mean ± sd over converged seeds)",
        "",
        head,
        "|" + "---|" * (2 + len(measures)),
        "| perfect lattice (exact) | — | " + " | ".join(f"{exact:g}" for _, _, exact in measures) + " |",
    ]
    ok = ds["converged"] == 1
    for dc in ds["D_cohesion"].values:
        for dsz in ds["D_size"].values:
            sel = dict(D_size=dsz, D_cohesion=dc)
            n = int(ok.sel(**sel).sum())
            if n == 0:
                continue
            cells = [
                _spread(ds[v].sel(**sel).where(ok.sel(**sel)).values.astype(float), False)
                for v, _, _ in measures
            ]
            lines.append(f"| D_size {dsz:g}, D_cohesion {dc:g} | {n} | " + " | ".join(cells) + " |")
    ref = _Reference(ds)
    for rs in ref.sizes:
        cells = [_spread(ref.seeds(v, rs), False) if f"ref_{v}" in ds else "—" for v, _, _ in measures]
        n = int((ds["ref_converged"].sel(ref_D_size=rs) == 1).sum())
        lines.append(f"| amorphous reference, D_size {rs:g} | {n} | " + " | ".join(cells) + " |")
    return lines


def to_markdown(
    claims: list[Claim], ds: xr.Dataset, alpha: float = 0.05, margin: float = DEFAULT_MARGIN
) -> str:
    ds = at_default(ds)
    lines = header(ds, alpha, margin)
    if "axes_selected" in ds.attrs:  # below the title, above the rules and the table
        lines[2:2] = [f"Read at the extra axes' defaults: {ds.attrs['axes_selected']}.", ""]

    def cell(text: str) -> str:
        return text.replace("|", "\\|")

    lines += [
        f"| {cell(shown(c))} | **{c.verdict}** | {c.tests or '—'} | {cell(c.numbers)} "
        f"| {c.seeds_needed or '—'} |"
        for c in claims
    ]
    lines += order_table(ds)
    return "\n".join(lines) + "\n"
