"""The fixes' gap closed (issue 26, item 1): atoms in type order, and what one more fix costs.

On one packing per case (default 100 x 100 sites, D_size 1 and 0.1, with and without
cohesion, seed 101, which no sweep uses), all inputs of a section in alternation, ``--repeats``
rounds, LAMMPS' loop time (medians):

1. The production input (``lammps_input.render`` with checks, the held stop out of reach:
   force tolerance 0) as it was before (atoms in id order, LAMMPS' spatial sort every 1000
   steps, ``enforce2d``, the plate's energy term) and as it is now (atoms listed by type in
   the data file, sort off, neither fix line): particle-steps/s, LAMMPS' timing breakdown,
   the fixes (Modify) against the pair forces per step, a cohesive step against a
   cohesionless one.
2. What one more fix costs, measured without changing the dynamics: the bare input
   (``render(checks=False)``) plus four copies of a fix that acts on nothing it changes (a
   wall 50 d below the box, a store/force, an addforce of 0 through the plate's variable),
   per copy and step, with the atoms in either order. Removing a fix instead (throughput.md
   section 2) also changes the motion; adding an idle copy does not.
3. One exact pair style for the cohesive law: ``pair_style lepton`` (the energy of the three
   ramps with ``step()``, differentiated by LAMMPS) against the hybrid/overlay, and the table
   of throughput.md section 4 at ``--refine`` with its error against ``contact.force``, its
   loop time and its wall time (the table is read at every start).

    .venv/bin/python benchmarks/atom_order.py --out docs/benchmarks/atom_order.md
"""

from __future__ import annotations

import argparse
import math
import os
import shlex
import sys
import tempfile
from dataclasses import replace
from datetime import date
from pathlib import Path

import numpy as np
from _bench import FILES, write_csv
from throughput import (
    CASES,
    SECTIONS,
    fmt,
    force_errors,
    git_describe,
    law_tables,
    med,
    med_pct,
    probe_forces,
    table,
    timed,
    with_table,
)
from timed_run import cpu_jiffies, steal_fraction

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import Packing, build_packing, write_data_file
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import render

SORT_OFF = "atom_modify     sort 0 0.0\n"
ENFORCE_2D = "fix             2d all enforce2d\n"
ADDFORCE = "fix             ind_y indenter addforce 0.0 v_plate_force 0.0"

# ---------------------------------------------------------------- pure helpers (tested)


def id_ordered_data(packing: Packing) -> str:
    """The data file of ``packing`` with its atoms in id order (as written before)."""
    with tempfile.TemporaryDirectory() as tmp:
        write_data_file(packing, Path(tmp) / "d.data")
        text = (Path(tmp) / "d.data").read_text()
    marker = "Atoms # atomic\n\n"
    head, body = text.split(marker)
    atoms = sorted((ln for ln in body.splitlines() if ln.strip()), key=lambda ln: int(ln.split()[0]))
    return head + marker + "\n".join(atoms) + "\n"


def before(text: str, data_file: str) -> str:
    """The production input ``text`` as it was before the atoms were put in type order:
    LAMMPS' default spatial sort, ``enforce2d`` after the damping fix, the plate's energy
    term; reading ``data_file`` (the id-ordered data)."""
    for needed in (SORT_OFF, ADDFORCE, "fix             damp", "read_data       in.data"):
        if needed not in text:
            raise ValueError(f"not the production input: no {needed.strip()!r}")
    if ENFORCE_2D in text:
        raise ValueError("the input already has enforce2d")
    out = text.replace(SORT_OFF, "").replace("read_data       in.data", f"read_data       {data_file}")
    out = out.replace(ADDFORCE + "\n", ADDFORCE + " energy v_plate_energy\n")
    out = out.replace(
        "variable        plate_force", "variable        plate_energy atom 1.0*y\nvariable        plate_force"
    )
    lines = out.splitlines(keepends=True)
    k = next(i for i, ln in enumerate(lines) if ln.startswith("fix             damp"))
    return "".join(lines[: k + 1] + [ENFORCE_2D] + lines[k + 1 :])


def with_idle_fixes(text: str, kind: str, copies: int, K: float) -> str:
    """``text`` with ``copies`` fixes of ``kind`` that change no atom's motion: ``wallA``
    (a wall/harmonic on class A 50 d below the box), ``wall_grains`` (the same on all grains),
    ``store`` (a store/force on the grains), ``addforce`` (0 on the indenter, through a
    variable of the plate's reactions, as the plate's own fix)."""
    if kind == "addforce":
        pre = "variable        zero_force equal 0.0*(f_wallA[2]+f_wallB[2])\n"
        pre += "".join(
            f"fix             idle{k} indenter addforce 0.0 v_zero_force 0.0\n" for k in range(copies)
        )
        anchor = "fix             damp"
    else:
        group = {"wallA": "A", "wall_grains": "grains", "store": "grains"}[kind]
        style = "store/force" if kind == "store" else f"wall/harmonic ylo -50.0 {K!r} 1.0 0.5 units box"
        pre = "".join(f"fix             idle{k} {group} {style}\n" for k in range(copies))
        anchor = "fix             nve"
    if anchor not in text:
        raise ValueError(f"no {anchor.strip()!r} in the input")
    return text.replace(anchor, pre + anchor, 1)


def lepton_block(text: str) -> str:
    """``text``'s hybrid/overlay of harmonic/cut terms as one ``pair_style lepton``: per type
    pair the energy sum_m k_m (r0_m - r)^2 step(r0_m - r) (harmonic/cut's E = k (r0 - r)^2)."""
    terms: dict[tuple[str, str], list[tuple[float, float]]] = {}
    for ln in text.splitlines():
        w = ln.split()
        if w[:1] == ["pair_coeff"]:
            k, r0 = (w[5], w[6]) if w[3] == "harmonic/cut" else (w[3], w[4])
            terms.setdefault((w[1], w[2]), []).append((float(k), float(r0)))
    cut = max(r0 for ts in terms.values() for _, r0 in ts)
    block = f"pair_style      lepton {cut!r}\n"
    for (i, j), ts in terms.items():
        live = [(k, r0) for k, r0 in ts if k != 0]
        expr = "+".join(f"{k!r}*({r0!r}-r)^2*step({r0!r}-r)" for k, r0 in live) or "0.0*r"
        block += f'pair_coeff      {i} {j} "{expr}" {max(r0 for _, r0 in ts) or 0.01!r}\n'
    out, placed = [], False
    for ln in text.splitlines(keepends=True):
        if ln.split()[:1] in (["pair_style"], ["pair_coeff"]):
            if not placed:
                out.append(block)
                placed = True
            continue
        out.append(ln)
    return "".join(out)


# ---------------------------------------------------------------- the sections


class Bench:
    def __init__(self, tmp: Path, cases, system, physics, protocol, steps: int, repeats: int):
        self.cases, self.physics, self.N, self.R, self.rows = cases, physics, steps, repeats, []
        self.work, self.pack, self.after, self.bare = {}, {}, {}, {}
        for c in cases:
            w = self.work[c] = tmp / c.name
            w.mkdir()
            p = self.pack[c] = build_packing(system, c.D_size, c.seed)
            write_data_file(p, w / "in.data")
            (w / "id_order.data").write_text(id_ordered_data(p))
            self.after[c] = render(c, p, physics, protocol, **FILES)
            self.bare[c] = render(c, p, physics, protocol, checks=False, **FILES)

    def production(self) -> list[str]:
        body, per_case = [], {}
        for c in self.cases:
            inputs = {"before": before(self.after[c], "id_order.data"), "after": self.after[c]}
            logs, _ = timed(
                self.work[c], inputs, self.R, "1 production", c, self.pack[c].n_grains, self.N, self.rows
            )
            per_case[c] = logs
            n = self.pack[c].n_grains
            for name in inputs:
                lg = logs[name]
                pair_us = med_pct(lg, "Pair") / 100 * med(lg) / self.N * 1e6
                mod_us = med_pct(lg, "Modify") / 100 * med(lg) / self.N * 1e6
                body.append(
                    [c.name, name, fmt(med(lg)), fmt(n * self.N / med(lg) / 1e6)]
                    + [fmt(med_pct(lg, s)) for s in SECTIONS]
                    + [fmt(mod_us), fmt(pair_us), fmt(mod_us / pair_us)]
                )
            ratio = med(logs["after"]) / med(logs["before"])
            body.append([c.name, "after / before", fmt(ratio)] + [""] * (len(SECTIONS) + 4))
        coh = []
        for name in ("before", "after"):
            for D in sorted({c.D_size for c in self.cases}, reverse=True):
                pair = [c for c in self.cases if c.D_size == D]
                dry = next((c for c in pair if c.D_cohesion == 0), None)
                wet = next((c for c in pair if c.D_cohesion > 0), None)
                if dry and wet:
                    coh.append(
                        [f"D_size {D}", name, fmt(med(per_case[wet][name]) / med(per_case[dry][name]))]
                    )
        head = ["case", "input", "loop s", "M particle-steps/s", *(f"{s} %" for s in SECTIONS)]
        head += ["fixes µs/step", "pair µs/step", "fixes / pair"]
        return [
            "## 1. Production input, before and after",
            "",
            *table(head, body),
            "",
            "A cohesive step against a cohesionless one (loop-time ratio, same D_size):",
            "",
            *table(["packing", "input", "cohesive / cohesionless"], coh),
        ]

    def idle_fixes(self) -> list[str]:
        K = self.physics.K_rep / 2
        kinds = ("wallA", "wall_grains", "store", "addforce")
        md = [
            "## 2. What one more fix costs (four idle copies added, dynamics unchanged)",
            "",
        ]
        body = []
        for c in (c for c in self.cases if c.D_cohesion == 0):
            n = self.pack[c].n_grains
            for order, base in (
                ("id order, sort on", before(self.bare[c], "id_order.data")),
                ("type order, sort off", self.bare[c]),
            ):
                inputs = {"bare": base} | {k: with_idle_fixes(base, k, 4, K) for k in kinds}
                logs, _ = timed(self.work[c], inputs, self.R, f"2 idle ({order})", c, n, self.N, self.rows)
                b = med(logs["bare"])
                for k in kinds:
                    extra = (med(logs[k]) - b) / 4 / self.N
                    body.append(
                        [c.name, order, k, fmt(med(logs[k])), fmt(b), fmt(1e6 * extra), fmt(1e9 * extra / n)]
                    )
        head = [
            "case",
            "atoms",
            "fix added (x4)",
            "loop s",
            "bare loop s",
            "µs/step per fix",
            "ns/particle-step per fix",
        ]
        return md + table(head, body)

    def pair_styles(self, refine: int) -> list[str]:
        body, verify = [], []
        for c in (c for c in self.cases if c.D_cohesion > 0):
            p, w, n = self.pack[c], self.work[c], self.pack[c].n_grains
            nt, text = law_tables(p.R_A, p.R_B, self.physics, c.D_cohesion, refine)
            (w / "law.table").write_text(text)
            lep = lepton_block(self.bare[c])
            e_lep = force_errors(probe_forces(w, p.R_A, p.R_B, _pair_block(lep), self.physics, c.D_cohesion))
            e_tab = force_errors(
                probe_forces(
                    w, p.R_A, p.R_B, with_table("pair_style\n", nt, "law.table"), self.physics, c.D_cohesion
                )
            )
            verify += [[c.name, "lepton", f"{e_lep['rel']:.2e}", f"{e_lep['abs']:.2e}"]]
            verify += [
                [c.name, f"table linear {nt} (refine {refine})", f"{e_tab['rel']:.2e}", f"{e_tab['abs']:.2e}"]
            ]
            inputs = {
                "hybrid/overlay": self.bare[c],
                "lepton": lep,
                "table": with_table(self.bare[c], nt, "law.table"),
            }
            walls: dict[str, list[float]] = {k: [] for k in inputs}
            logs, _ = timed(w, inputs, self.R, "3 pair style", c, n, self.N, self.rows, walls)
            h = med(logs["hybrid/overlay"])
            for k in inputs:
                body.append(
                    [
                        c.name,
                        k,
                        fmt(med(logs[k])),
                        fmt(med(logs[k]) / h),
                        fmt(np.median(walls[k])),
                        fmt(med_pct(logs[k], "Pair")),
                    ]
                )
        return [
            "## 3. One pair style for the cohesive law",
            "",
            "Forces against `contact.force` (the probe of throughput.md section 4: 56 isolated pairs per",
            "type pair, every branch, each breakpoint and 1e-6, 1e-5 r_rep either side of it):",
            "",
            *table(["case", "pair law", "largest relative error", "largest abs error"], verify),
            "",
            "The bare cohesive input with each law, in alternation (wall s: the whole LAMMPS process,",
            "reading the table included):",
            "",
            *table(["case", "pair law", "loop s", "/ hybrid", "wall s", "Pair %"], body),
        ]


def _pair_block(text: str) -> str:
    return "".join(
        ln for ln in text.splitlines(keepends=True) if ln.split()[:1] in (["pair_style"], ["pair_coeff"])
    )


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", type=int, default=100, help="sites per row")
    ap.add_argument("--rows", type=int, default=100)
    ap.add_argument("--steps", type=int, default=10_000, help="steps of every run")
    ap.add_argument("--repeats", type=int, default=3, help="rounds of every alternation")
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--refine", type=int, default=200, help="table knots of section 3")
    ap.add_argument("--out", default="docs/benchmarks/atom_order.md")
    args = ap.parse_args(argv)
    command = "python benchmarks/atom_order.py " + " ".join(shlex.quote(a) for a in (argv or sys.argv[1:]))
    system, physics = system_of(args.sites, args.rows), physics_of()
    protocol = replace(protocol_of("fast"), max_steps=args.steps, force_tol=0.0)
    cases = [replace(c, seed=args.seed) for c in CASES]
    j0, started, load0 = cpu_jiffies(), date.today().isoformat(), os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="atom-order-") as tmp:
        b = Bench(Path(tmp), cases, system, physics, protocol, args.steps, args.repeats)
        md = [
            "# The fixes' gap: atoms in type order",
            "",
            f"Made by `{command}` on {started}: {os.cpu_count()} CPUs, `git describe` {git_describe()},",
            f"LAMMPS {engine.lammps_version()}, one MPI rank per run; {args.sites} x {args.rows} sites",
            f"({b.pack[cases[0]].n_grains} grains), {args.steps} steps per run, {args.repeats} round(s) of",
            f"every alternation, seed {args.seed}. Seconds are LAMMPS' loop time; medians over the rounds;",
            "sections (Pair, Modify, ...) are LAMMPS' timing breakdown, % of the loop time; the fixes'",
            "µs/step = Modify % x loop time / steps, the pair's likewise.",
            "",
        ]
        md += b.production() + [""] + b.idle_fixes() + [""] + b.pair_styles(args.refine)
    steal = steal_fraction(j0, cpu_jiffies()) if j0 else math.nan
    out = Path(args.out)
    md += [
        "",
        f"CPU steal during the benchmark (/proc/stat): {fmt(100 * steal, 2)} %; 1-minute load average",
        f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end.",
        f"Every timing row: `{out.with_suffix('.csv').name}`.",
    ]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(md) + "\n")
    write_csv(b.rows, out.with_suffix(".csv"))
    print(out.read_text())


if __name__ == "__main__":
    main()
