"""The cohesive law as one ``pair_style table`` (measured by the throughput benchmark, not
adopted): the knots of the table files, the input that uses them, and the forces LAMMPS
computes on isolated pairs against ``contact.force``."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..model import contact
from ..model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER
from ..model.params import Physics
from ..simulate import engine


def table_grid(delta: float, refine: int, below: float = 0.02) -> tuple[int, int, int, int]:
    """Knot counts of a law table, the same for every type pair (they scale with r_rep^2):
    (N, i_rep, i_mid, i_cut) with N knots uniform in r^2, r_cut the last (i_cut = N - 1),
    r_rep and r_mid at knots i_rep and i_mid, and the first at or below r_rep (1 - below).
    (r_cut^2 - r_mid^2) / (r_mid^2 - r_rep^2) = (4 + 3 delta) / (4 + delta), written as a
    fraction p / q (exact for delta = 0.01: 403 / 401); refine multiplies both."""
    from fractions import Fraction

    ratio = (4 + 3 * delta) / (4 + delta)
    frac = Fraction(ratio).limit_denominator(1000)
    if abs(float(frac) - ratio) > 1e-12 * ratio:
        raise ValueError(f"delta = {delta}: breakpoint ratio {ratio} is no fraction p/q with q <= 1000")
    upper, middle = frac.numerator * refine, frac.denominator * refine
    spacing = ((1 + delta) ** 2 - 1) / (upper + middle)  # in units of r_rep^2
    n_below = math.ceil((1 - (1 - below) ** 2) / spacing - 1e-9)
    n = n_below + middle + upper + 1
    return n, n_below, n_below + middle, n - 1


def law_table(
    R_i: float, R_j: float, K_rep: float, K_att: float, delta: float, n: int, i_rep: int, section: str
) -> str:
    """One section of a ``pair_style table`` file (RSQ spacing, so that with ``linear n``
    LAMMPS uses the values as given): knot k at r^2 = rlo^2 + k (rhi^2 - rlo^2) / (n - 1),
    rhi = r_cut, rlo chosen so that knot ``i_rep`` is r_rep; force ``contact.force`` and energy
    ``contact.energy`` at each knot, with the knot's r computed as LAMMPS computes it."""
    r_rep, _, r_cut = contact.distances(R_i, R_j, delta)
    step = (r_cut**2 - r_rep**2) / (n - 1 - i_rep)
    rlo = float(repr(math.sqrt(r_cut**2 - (n - 1) * step)))
    rhi = float(repr(r_cut))
    r = np.sqrt(rlo * rlo + (rhi * rhi - rlo * rlo) * np.arange(n) / (n - 1))
    f = contact.force(r, R_i, R_j, K_rep, K_att, delta).tolist()
    e = contact.energy(r, R_i, R_j, K_rep, K_att, delta).tolist()
    r = r.tolist()
    rows = "".join(f"{k + 1} {r[k]!r} {e[k]!r} {f[k]!r}\n" for k in range(n))
    return f"{section}\nN {n} RSQ {rlo!r} {rhi!r}\n\n{rows}\n"


def zero_table(n: int, section: str, rlo: float = 1e-3, rhi: float = 2e-3) -> str:
    """A table of zero force and energy (pairs that never interact: indenter-indenter)."""
    r = np.sqrt(rlo * rlo + (rhi * rhi - rlo * rlo) * np.arange(n) / (n - 1)).tolist()
    rows = "".join(f"{k + 1} {r[k]!r} 0.0 0.0\n" for k in range(n))
    return f"{section}\nN {n} RSQ {rlo!r} {rhi!r}\n\n{rows}\n"


def law_tables(R_A: float, R_B: float, physics: Physics, D_cohesion: float, refine: int) -> tuple[int, str]:
    """(N, file text) of the tables of every type pair: grain pairs the law, grain-indenter
    pairs its repulsive ramp with r_rep = R_grain (as ``pair_coefficients``), indenter pairs 0."""
    delta = physics.cohesive_range(D_cohesion)
    n, i_rep, _, _ = table_grid(delta, refine)
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    K_att = D_cohesion * physics.K_rep
    text = "# the contact law of forcechains.model.contact, one section per type pair\n\n"
    for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B)):
        text += law_table(radius[i], radius[j], physics.K_rep, K_att, delta, n, i_rep, f"T{i}{j}")
    for i in (TYPE_A, TYPE_B):
        text += law_table(radius[i], 0.0, physics.K_rep, 0.0, delta, n, i_rep, f"T{i}{TYPE_INDENTER}")
    text += zero_table(n, f"T{TYPE_INDENTER}{TYPE_INDENTER}")
    return n, text


def with_table(text: str, n: int, table_file: str) -> str:
    """``text`` with its ``pair_style``/``pair_coeff`` lines replaced by ``pair_style table
    linear n`` and one ``pair_coeff i j table_file Tij`` per type pair."""
    pairs = [(i, j) for i in (1, 2, 3) for j in (1, 2, 3) if i <= j]
    block = f"pair_style      table linear {n}\n" + "".join(
        f"pair_coeff      {i} {j} {table_file} T{i}{j}\n" for i, j in pairs
    )
    out, placed = [], False
    for line in text.splitlines(keepends=True):
        if line.split()[:1] in (["pair_style"], ["pair_coeff"]):
            if not placed:
                out.append(block)
                placed = True
            continue
        out.append(line)
    return "".join(out)


def probe_forces(
    work: Path,
    R_A: float,
    R_B: float,
    pair_block: str,
    physics: Physics,
    D_coh: float,
    at: dict[str, list[float]] | None = None,
):
    """Forces LAMMPS computes (``run 0``, per-atom fx of the compute path) on isolated pairs
    of each grain type pair at many separations (across every branch, at each breakpoint and
    1e-6 and 1e-5 r_rep either side of it; ``at``: these separations instead, by type
    pair "11", "12", "22"), against ``contact.force``: rows of
    (type pair, r, F LAMMPS, F law, whether r is a breakpoint)."""
    delta = physics.cohesive_range(D_coh)
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    atoms, meta = [], []
    for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B)):
        r_rep, r_mid, r_cut = contact.distances(radius[i], radius[j], delta)
        rs = list(np.linspace(r_rep * (1 - 0.015), r_cut * (1 + 0.002), 41))
        breaks = {r_rep, r_mid, r_cut}
        for b in (r_rep, r_mid, r_cut):
            rs += [b] + [b * (1 + s * e) for s in (-1, 1) for e in (1e-6, 1e-5)]
        if at is not None:
            rs = list(at.get(f"{i}{j}", []))
        for r in rs:
            y = 3.0 * (len(meta) + 1)
            atoms += [(i, 5.0, y), (j, float(5.0 + r), y)]
            meta.append((i, j, radius[i], radius[j], float(5.0 + r) - 5.0, r in breaks))
    ly = 3.0 * (len(meta) + 2)
    data = (
        f"probe pairs\n\n{len(atoms)} atoms\n3 atom types\n\n0 20 xlo xhi\n0 {ly} ylo yhi\n-0.5 0.5 zlo zhi\n"
    )
    data += "\nMasses\n\n1 1\n2 1\n3 1\n\nAtoms # atomic\n\n"
    data += "".join(f"{k + 1} {t} {x!r} {y!r} 0.0\n" for k, (t, x, y) in enumerate(atoms))
    (work / "probe.data").write_text(data)
    text = (
        "units lj\ndimension 2\nboundary p p p\natom_style atomic\natom_modify map array\n"
        f"read_data probe.data\n{pair_block}neighbor 0.3 bin\nrun 0\n"
        "write_dump all custom probe.dump id fx modify format float %.17g sort id\n"
    )
    (work / "probe.lmp").write_text(text)
    engine.run("probe.lmp", "probe.log", cwd=work, label="probe")
    lines = (work / "probe.dump").read_text().splitlines()
    start = next(k for k, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS")) + 1
    fx = {int(a): float(b) for a, b in (ln.split() for ln in lines[start:])}
    K_att = D_coh * physics.K_rep
    out = []
    for k, (i, j, Ri, Rj, r, at_break) in enumerate(meta):
        law = float(contact.force(r, Ri, Rj, physics.K_rep, K_att, delta))
        out.append((f"{i}{j}", r, fx[2 * k + 2], law, at_break))
    return out


def force_errors(rows: list[tuple]) -> dict:
    """Largest |F LAMMPS - F law| / |F law| off the breakpoints (where the law is 0 or a kink
    and the pair's r is known only to rounding) where the law is not 0, its r and type pair,
    and the largest absolute error |F LAMMPS - F law| over every point, breakpoints included."""
    rel = [abs(f - law) / abs(law) if law != 0 and not b else 0.0 for _, _, f, law, b in rows]
    k = int(np.argmax(rel))
    return dict(rel=rel[k], r=rows[k][1], pair=rows[k][0], abs=max(abs(f - law) for _, _, f, law, _ in rows))


def hybrid_block(text: str) -> str:
    """The ``pair_style``/``pair_coeff`` lines of a rendered input."""
    return "".join(
        ln for ln in text.splitlines(keepends=True) if ln.split()[:1] in (["pair_style"], ["pair_coeff"])
    )
