"""Check the paper's qualitative claims against a sweep's dataset.

Every claim becomes a numeric test on converged cases, with the seed spread: a
difference "holds" only when it exceeds its combined standard error twice (about a
95 % test for the mean of the seeds). A claim whose cases are missing is "not checked".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

HOLDS, FAILS, UNCHECKED, MEASURED = "holds", "does not hold", "not checked", "measured"

#: |psi_6| below which a packing counts as positionally disordered (the transition marker).
PSI6_TRANSITION = 0.95


@dataclass
class Claim:
    name: str
    statement: str
    verdict: str
    numbers: str


def _stats(da: xr.DataArray, conv: xr.DataArray) -> tuple[float, float, int]:
    v = da.where(conv == 1).values.ravel()
    v = v[np.isfinite(v)]
    if v.size == 0:
        return np.nan, np.nan, 0
    se = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else 0.0
    return float(v.mean()), se, int(v.size)


def _fmt(m: float, se: float, n: int) -> str:
    return f"{m:.3f} ± {se:.3f} (n={n})"


def _greater(a: tuple, b: tuple) -> bool:
    """a > b by more than twice the combined standard error."""
    return a[0] - b[0] > 2 * np.hypot(a[1], b[1])


def _has(ds: xr.Dataset, dim: str, value: float) -> bool:
    return dim in ds.coords and bool(np.isclose(ds[dim].values, value).any())


def check(ds: xr.Dataset) -> list[Claim]:
    """All claims, in the paper's order."""
    out: list[Claim] = []
    conv = ds["converged"]
    nf = ds["N_F"]

    def at(var, **sel):
        return _stats(ds[var].sel(**sel), conv.sel(**sel))

    dis = ds.sel(D_cohesion=0.0) if _has(ds, "D_cohesion", 0.0) else None
    sizes = [float(v) for v in (dis["D_size"].values if dis is not None else [])]
    converged_sizes = [s for s in sizes if np.isfinite(at("N_F", D_size=s, D_cohesion=0.0)[0])]

    # 1. N_F = 0 for the perfect lattice
    if 0.0 in converged_sizes:
        m = at("N_F", D_size=0.0, D_cohesion=0.0)
        v = nf.sel(D_size=0.0, D_cohesion=0.0).where(conv.sel(D_size=0.0, D_cohesion=0.0) == 1).values
        ok = bool(np.all(v[np.isfinite(v)] == 0.0))
        out.append(Claim("zero", "N_F = 0 at D_size = 0 (perfect lattice)", HOLDS if ok else FAILS, _fmt(*m)))
    else:
        out.append(Claim("zero", "N_F = 0 at D_size = 0 (perfect lattice)", UNCHECKED, "no converged case"))

    small = [s for s in converged_sizes if 0 < s <= 0.01]
    plateau = [s for s in converged_sizes if 0 < s <= 0.1]
    beyond = [s for s in converged_sizes if s > 0.1]

    # 2. sharp rise at small D_size
    if 0.0 in converged_sizes and small:
        s0 = min(small)
        a, b = at("N_F", D_size=s0, D_cohesion=0.0), at("N_F", D_size=0.0, D_cohesion=0.0)
        peak = max(at("N_F", D_size=s, D_cohesion=0.0)[0] for s in converged_sizes)
        ok = _greater(a, b) and a[0] >= 0.5 * peak
        out.append(
            Claim(
                "rise",
                f"sharp rise of N_F at small D_size (0 -> {s0:g})",
                HOLDS if ok else FAILS,
                f"N_F({s0:g}) = {_fmt(*a)}; largest mean N_F = {peak:.3f}",
            )
        )
    else:
        out.append(
            Claim(
                "rise",
                "sharp rise of N_F at small D_size",
                UNCHECKED,
                "needs D_size = 0 and 0 < D_size <= 0.01",
            )
        )

    # 3. plateau up to D_size ~ 0.1: no pair of plateau points differs significantly
    if len(plateau) >= 2:
        st = {s: at("N_F", D_size=s, D_cohesion=0.0) for s in plateau}
        diffs = [(a, b) for a in plateau for b in plateau if a != b and _greater(st[a], st[b])]
        spread = max(v[0] for v in st.values()) - min(v[0] for v in st.values())
        out.append(
            Claim(
                "plateau",
                "N_F constant for 0 < D_size <= 0.1",
                FAILS if diffs else HOLDS,
                f"means {', '.join(f'{s:g}: {st[s][0]:.3f}' for s in plateau)}; range {spread:.3f}"
                + (f"; significant: {', '.join(f'{a:g} > {b:g}' for a, b in diffs)}" if diffs else ""),
            )
        )
    else:
        out.append(
            Claim("plateau", "N_F constant for 0 < D_size <= 0.1", UNCHECKED, "needs two D_size in (0, 0.1]")
        )

    # 4. decrease beyond 0.1
    if beyond and 0.1 in converged_sizes:
        top = max(beyond)
        a, b = at("N_F", D_size=0.1, D_cohesion=0.0), at("N_F", D_size=top, D_cohesion=0.0)
        out.append(
            Claim(
                "decrease",
                f"N_F decreases beyond D_size = 0.1 (0.1 -> {top:g})",
                HOLDS if _greater(a, b) else FAILS,
                f"N_F(0.1) = {_fmt(*a)}; N_F({top:g}) = {_fmt(*b)}",
            )
        )
    else:
        out.append(
            Claim("decrease", "N_F decreases beyond D_size = 0.1", UNCHECKED, "needs D_size 0.1 and > 0.1")
        )

    # 5 and 6. cohesion: N_F decreases, tension grows, for every D_size of the cohesion sweep
    coh = [float(c) for c in ds["D_cohesion"].values]
    for var, name, statement, sign in (
        ("N_F", "cohesion", "N_F decreases with D_cohesion", -1),
        ("fraction_tension", "tension", "more grains in tension (s < 0) as D_cohesion grows", +1),
    ):
        rows, verdicts = [], []
        for dsz in [float(v) for v in ds["D_size"].values]:
            pts = [(c, at(var, D_size=dsz, D_cohesion=c)) for c in coh]
            pts = [(c, s) for c, s in pts if np.isfinite(s[0])]
            if len(pts) < 2:
                continue
            lo, hi = pts[0], pts[-1]
            ok = _greater(hi[1], lo[1]) if sign > 0 else _greater(lo[1], hi[1])
            verdicts.append(ok)
            rows.append(
                f"D_size {dsz:g}: {lo[0]:g} -> {hi[0]:g}: {lo[1][0]:.3f} -> {hi[1][0]:.3f}"
                f" ({'yes' if ok else 'no'})"
            )
        if verdicts:
            out.append(
                Claim(name, statement + " (every D_size)", HOLDS if all(verdicts) else FAILS, "; ".join(rows))
            )
        else:
            out.append(Claim(name, statement, UNCHECKED, "needs two D_cohesion values"))

    # 7. packing order from g(r), quantified by |psi_6|
    if "psi6" in ds and plateau and 1.0 in converged_sizes:
        ordered = {s: at("psi6", D_size=s, D_cohesion=0.0) for s in [s for s in converged_sizes if s <= 0.1]}
        dis1 = at("psi6", D_size=1.0, D_cohesion=0.0)
        ok = all(v[0] > 0.9 for v in ordered.values()) and dis1[0] < 0.7
        out.append(
            Claim(
                "order",
                "near-hexagonal packing up to D_size 0.1 (|psi6| > 0.9), disordered at 1 (< 0.7)",
                HOLDS if ok else FAILS,
                "; ".join(f"{s:g}: {v[0]:.3f}" for s, v in ordered.items()) + f"; 1: {_fmt(*dis1)}",
            )
        )
    else:
        out.append(
            Claim(
                "order", "near-hexagonal g(r) up to D_size 0.1, disordered at 1", UNCHECKED, "cases missing"
            )
        )
    out.append(
        transition(converged_sizes, lambda s: at("psi6", D_size=s, D_cohesion=0.0)[0])
        if "psi6" in ds
        else Claim("transition", TRANSITION, UNCHECKED, "no psi6")
    )
    return out


TRANSITION = f"size -> positional disorder: D_size where mean |psi6| = {PSI6_TRANSITION}"


def transition(sizes: list[float], psi6) -> Claim:
    """Where size disorder turns positional: mean |psi6| falls through PSI6_TRANSITION
    (linear interpolation between the neighbouring D_size of the sweep)."""
    pts = [(s, psi6(s)) for s in sizes]
    for (a, pa), (b, pb) in zip(pts, pts[1:], strict=False):
        if pa >= PSI6_TRANSITION > pb:
            d = a + (pa - PSI6_TRANSITION) / (pa - pb) * (b - a)
            return Claim(
                "transition",
                TRANSITION,
                MEASURED,
                f"D_size ≈ {d:.2f} (linear between {a:g}: {pa:.3f} and {b:g}: {pb:.3f})",
            )
    span = f"{pts[0][0]:g}–{pts[-1][0]:g}" if pts else "no cases"
    return Claim("transition", TRANSITION, MEASURED, f"no crossing in D_size {span}")


def to_markdown(claims: list[Claim], ds: xr.Dataset) -> str:
    n_seeds = ds.sizes.get("seed", 0)
    n_bad = int((ds["converged"] == 0).sum())
    lines = [
        "# The paper's claims, checked by this run",
        "",
        f"{n_seeds} seed(s) per point; mean ± standard error over converged seeds. A difference counts "
        "when it exceeds twice its combined standard error. "
        + (f"{n_bad} case(s) did not converge and are left out." if n_bad else "All cases converged."),
        "",
        "| claim | verdict | numbers |",
        "|---|---|---|",
    ]
    lines += [f"| {c.statement} | **{c.verdict}** | {c.numbers} |" for c in claims]
    return "\n".join(lines) + "\n"
