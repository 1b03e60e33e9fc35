"""The claims table in Markdown (``forcechains.study.claims``): its header, which states the
rules, one row per claim, and the packing order of every group beside the lattice and the
amorphous reference.
"""

from __future__ import annotations

import xarray as xr

from .axis_select import at_default
from .order_claims import DISORDERED_FRACTION, ORDER_MEASURES, ORDERED_FRACTION, AmorphousReference, spread
from .verdicts import MARGIN_SOURCE, Claim


def _schema_margin() -> float:
    """The schema's default of ``analysis.claim_margin`` (the one source of defaults)."""
    import yaml

    from ..config.build import SCHEMA

    return yaml.safe_load(SCHEMA.read_text())["properties"]["analysis"]["properties"]["claim_margin"][
        "default"
    ]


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
        f"`analysis.claim_margin`, declared before the run; its default {_schema_margin():g} is "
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
                spread(ds[v].sel(**sel).where(ok.sel(**sel)).values.astype(float), False)
                for v, _, _ in measures
            ]
            lines.append(f"| D_size {dsz:g}, D_cohesion {dc:g} | {n} | " + " | ".join(cells) + " |")
    ref = AmorphousReference(ds)
    for rs in ref.sizes:
        cells = [spread(ref.seeds(v, rs), False) if f"ref_{v}" in ds else "—" for v, _, _ in measures]
        n = int((ds["ref_converged"].sel(ref_D_size=rs) == 1).sum())
        lines.append(f"| amorphous reference, D_size {rs:g} | {n} | " + " | ".join(cells) + " |")
    return lines


def to_markdown(claims: list[Claim], ds: xr.Dataset, alpha: float, margin: float) -> str:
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
