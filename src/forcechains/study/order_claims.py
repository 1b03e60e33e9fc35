"""The packing-order claims (``forcechains.study.claims``, whose docstring states the rules):
the cases placed a fraction of the way from the amorphous reference to the perfect lattice, by
an unpaired one-sided Welch test of the cases' seeds against the reference's.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from .claim_statistics import Between, between
from .verdicts import FAILS, HOLDS, MEASURED, ONE_SEED, UNCHECKED, UNRESOLVED, Claim, Sweep, combine

#: Fractions of the way from the amorphous reference to the lattice: "near-hexagonal" beyond
#: the first, "disordered" short of the second (nearer the reference than the lattice).
ORDERED_FRACTION, DISORDERED_FRACTION = 0.9, 0.5

#: The order measures: dataset variable, label, the perfect lattice's exact value.
ORDER_MEASURES = (
    ("psi6", "local |psi6|", 1.0),
    ("psi6_global", "global |<psi6>|", 1.0),
    ("g_first_min", "g(r) first minimum", 0.0),
)


class AmorphousReference:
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


def spread(values: np.ndarray, count: bool = True) -> str:
    """'mean ± sd (n=k)' over the finite seed values ('mean (n=1)' for one; without the
    count where ``count`` is false)."""
    v = values[np.isfinite(values)]
    n = f" (n={v.size})" if count else ""
    if v.size == 0:
        return "—"
    if v.size == 1:
        return f"{v[0]:.3f}{n}"
    return f"{v.mean():.3f} ± {v.std(ddof=1):.3f}{n}"


def _placed(sw: Sweep, ref: AmorphousReference, b: Between, phi: float, ordered: bool, m: int) -> str:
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


WAY = "of the way from the amorphous reference to the lattice"
NEAR = f"near-hexagonal up to D_size 0.1 (beyond {ORDERED_FRACTION:.0%} {WAY})"
DISORDERED = f"disordered at D_size 1 (short of {DISORDERED_FRACTION:.0%} {WAY})"
TRANSITION = "size -> positional disorder: D_size where local |psi6| falls below the near-hexagonal line"


def packing_order_claims(ds: xr.Dataset, sw: Sweep, sizes: list[float]) -> list[Claim]:
    """The claims "near-hexagonal up to D_size 0.1" and "disordered at D_size 1", judged between the
    lattice and the amorphous reference (module docstring), and the D_size where local
    |psi6| leaves the near-hexagonal range (measured)."""
    named = (("order", NEAR), ("disorder", DISORDERED), ("transition", TRANSITION))
    ref = AmorphousReference(ds)
    measures = [m for m in ORDER_MEASURES if m[0] in ds and f"ref_{m[0]}" in ds]
    if not ref.present or not measures:
        why = "no amorphous reference (order_reference) in the dataset"
        return [Claim(n, t, UNCHECKED, why) for n, t in named]
    if not sizes:
        return [Claim(n, t, UNCHECKED, "no converged case") for n, t in named]
    ordered_sizes = [s for s in sizes if s <= 0.1]
    return [
        _placement_claim(sw, ref, measures, "order", NEAR, ordered_sizes, ORDERED_FRACTION, True),
        _placement_claim(
            sw,
            ref,
            measures,
            "disorder",
            DISORDERED,
            [1.0] if 1.0 in sizes else [],
            DISORDERED_FRACTION,
            False,
        ),
        _transition_claim(ds, sw, ref, sizes),
    ]


def _placement_claim(
    sw: Sweep,
    ref: AmorphousReference,
    measures: list[tuple[str, str, float]],
    name: str,
    statement: str,
    pts: list[float],
    phi: float,
    ordered: bool,
) -> Claim:
    """Claim ``name``: the cases at every D_size of ``pts`` beyond (``ordered``) or short of
    ``phi`` of the way, by every measure."""
    if not pts:
        return Claim(name, statement, UNCHECKED, "cases missing")
    m = len(pts) * len(measures)
    verdicts, rows = [], []
    for var, label, exact in measures:
        v, text = _measure_row(sw, ref, (var, label, exact), pts, phi, ordered, m)
        verdicts += v
        rows.append(text)
    return Claim(name, statement, combine(verdicts), " — ".join(rows), m)


def _measure_row(
    sw: Sweep,
    ref: AmorphousReference,
    measure: tuple[str, str, float],
    pts: list[float],
    phi: float,
    ordered: bool,
    m: int,
) -> tuple[list[str], str]:
    """One measure's tests over the D_size ``pts``, and its text: the references', the
    cases' values (mean ± sd over seeds), where they lie, the weakest p, the verdict."""
    var, label, exact = measure

    def cases(s: float) -> np.ndarray:
        return sw.seeds(var, D_size=s, D_cohesion=0.0)

    tests = [between(cases(s), ref.seeds(var, ref.size_for(s)), exact) for s in pts]
    verdicts = [_placed(sw, ref, b, phi, ordered, m) for b in tests]
    refs = sorted({ref.size_for(s) for s in pts})
    text = f"{label}: " + ", ".join(f"amorphous (D_size {rs:g}) {spread(ref.seeds(var, rs))}" for rs in refs)
    text += f", lattice {exact:g}; D_size " + ", ".join(f"{s:g}: {spread(cases(s))}" for s in pts)
    fracs = sorted(
        {f"{b.fraction:.0%}" for b in tests if math.isfinite(b.fraction)}, key=lambda t: float(t[:-1])
    )
    if fracs:
        text += f"; {fracs[0]}{'–' + fracs[-1] if len(fracs) > 1 else ''} of the way"
    ps = [b.p_beyond(phi) if ordered else b.p_short(phi) for b in tests]
    ps = [p for p in ps if math.isfinite(p)]
    if ps:
        text += f", {'largest ' if len(ps) > 1 else ''}p {max(ps):.2g}"
    verdict = combine(verdicts)
    others = [f"{s:g} {v}" for s, v in zip(pts, verdicts, strict=True) if v != verdict]
    text += f": {verdict}" + (f" ({', '.join(others)})" if others else "")
    return verdicts, text


def _transition_claim(ds: xr.Dataset, sw: Sweep, ref: AmorphousReference, sizes: list[float]) -> Claim:
    """Where local |psi6| crosses the near-hexagonal line of the reference at the largest D_size."""
    r_size = max(ref.sizes)
    r_psi = ref.seeds("psi6", r_size)
    r_psi = r_psi[np.isfinite(r_psi)]
    if "psi6" not in ds or r_psi.size == 0:
        return Claim("transition", TRANSITION, UNCHECKED, "no local |psi6| of the reference")
    hi = float(r_psi.mean()) + ORDERED_FRACTION * (1.0 - float(r_psi.mean()))
    pts = [(s, sw.mean("psi6", D_size=s, D_cohesion=0.0)) for s in sizes]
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
    return Claim("transition", TRANSITION, MEASURED, numbers)
