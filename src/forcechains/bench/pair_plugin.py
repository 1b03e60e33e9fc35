"""The ``linear/cohesive`` pair style plugin against the hybrid/overlay of harmonic/cut terms.

1. Forces and energies on isolated pairs (``probe.pair_law``: every branch, each breakpoint
   and 1e-6, 1e-5 of it either side), both laws against ``contact.force`` and
   ``contact.energy`` at LAMMPS' own distances.
2. Trajectories: the bare compression input (no checks) of a 100 x 100 lattice, cohesive and
   not, for ``--traj-steps`` steps under each law; the largest position difference.
3. Speed: the bare inputs for ``--steps`` steps, every law in alternation, ``--repeats``
   rounds; loop time and LAMMPS' Pair share. Cohesive cases: hybrid against plugin;
   cohesionless: one harmonic/cut against plugin.

    .venv/bin/python -m forcechains.bench pair_plugin

``--speed-only --groups 1.0:0.0 --steps 150000 --repeats 2`` times one group's compression far
into its dense phase (docs/benchmarks/pair_plugin_dense.md): the default runs stay in the first
5,000 steps, before the packing is dense.
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from dataclasses import replace
from datetime import date
from pathlib import Path

import numpy as np

from ..config.build import physics_of, protocol_of, system_of
from ..model import contact
from ..model.lattice import TYPE_A, TYPE_B, build_packing, write_data_file
from ..model.params import Case
from ..simulate import engine, pair_plugin
from ..simulate.lammps_input import interaction_law, plugin_law_lines, render
from ..simulate.probe import pair_law
from ..simulate.readers import read_atoms_dump
from .suite import Report
from .throughput_runs import ROW_KEYS, fmt, table, timed
from .throughput_sections import FILES
from .timing import cpu_jiffies, median, steal_fraction

#: seed 101: no sweep uses it
CASES = [Case(1.0, 0.1, 101), Case(0.1, 0.1, 101), Case(1.0, 0.0, 101), Case(0.1, 0.0, 101)]


def separations(r_rep: float, r_mid: float, r_cut: float) -> list[float]:
    """Every branch (41 points from 0.985 r_rep to 1.002 r_cut) and each breakpoint with
    1e-6 and 1e-5 of it (relative) either side."""
    rs = list(np.linspace(r_rep * (1 - 0.015), r_cut * (1 + 0.002), 41))
    for b in (r_rep, r_mid, r_cut):
        rs += [b] + [b * (1 + s * e) for s in (-1, 1) for e in (1e-6, 1e-5)]
    return [float(r) for r in rs]


def law_errors(R_A, R_B, physics, D_coh, library) -> dict:
    """Largest force and energy errors of one law against the package's law (relative where
    the law is nonzero, and absolute)."""
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    delta = physics.cohesive_range(D_coh)
    pairs = [
        (i, j, r)
        for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B))
        for r in separations(*contact.distances(radius[i], radius[j], delta))
    ]
    t = pair_law(pairs, R_A=R_A, R_B=R_B, physics=physics, D_cohesion=D_coh, pair_library=library)
    Ri, Rj = t["i"].map(radius).to_numpy(), t["j"].map(radius).to_numpy()
    K, Ka = physics.K_rep, D_coh * physics.K_rep
    F = np.array([contact.force(r, a, b, K, Ka, delta) for r, a, b in zip(t.distance, Ri, Rj, strict=True)])
    U = np.array([contact.energy(r, a, b, K, Ka, delta) for r, a, b in zip(t.distance, Ri, Rj, strict=True)])
    dF, dU = np.abs(t["force"].to_numpy() - F), np.abs(t["energy"].to_numpy() - U)
    scale = K * 2 * min(R_A, R_B) * 1e-6  # the force 1e-6 r_rep into the repulsive ramp
    return dict(
        pairs=len(t),
        rel_force=float(np.max(dF / np.maximum(np.abs(F), scale))),
        abs_force=float(dF.max()),
        rel_energy=float(np.max(dU[U != 0] / np.abs(U[U != 0]))) if (U != 0).any() else 0.0,
        abs_energy=float(dU.max()),
    )


def forces_section(system, physics, library) -> list[str]:
    """Section 1: both laws against the package's, on every branch of each type pair."""
    body = []
    for D_size in (1.0, 0.1):
        pk = build_packing(replace(system, sites_per_row=4, rows=4), D_size, 101)
        for D_coh in (0.0, 0.1, 1.0):
            laws = [("harmonic/cut terms", None)] + ([("plugin", library)] if D_coh > 0 else [])
            for name, lib in laws:
                e = law_errors(pk.R_A, pk.R_B, physics, D_coh, lib)
                body.append(
                    [D_size, D_coh, name, e["pairs"]]
                    + [f"{e[k]:.2e}" for k in ("rel_force", "abs_force", "rel_energy", "abs_energy")]
                )
    head = ["D_size", "D_cohesion", "law", "pairs", "ΔF / max(|F|, F₀)", "max |ΔF|", "ΔU / |U|", "max |ΔU|"]
    return [
        "## 1. Forces and energies against the law",
        "",
        "Isolated pairs of each type pair, every branch and each breakpoint ±1e-6, ±1e-5 (relative):",
        "`compute pair/local` against `contact.force` and `contact.energy` at LAMMPS' own distance.",
        "F₀ = K_rep · 1e-6 · 2 R_min is the force 1e-6 into the repulsive ramp: the relative error's",
        "floor where the law crosses 0. Without cohesion the inputs keep one `harmonic/cut` term.",
        "",
        *table(head, body),
    ]


def inputs_of(case, pk, physics, protocol, library) -> dict[str, str]:
    """The bare inputs of one case under each law. Without cohesion the plugin's input is the
    production input with its law lines replaced (the production keeps harmonic/cut)."""
    ref = render(case, pk, physics, protocol, checks=False, **FILES)
    if case.D_cohesion > 0:
        return {
            "hybrid": ref,
            "plugin": render(case, pk, physics, protocol, checks=False, pair_library=library, **FILES),
        }
    old = "\n".join(interaction_law(pk.R_A, pk.R_B, physics, 0.0, None))
    new = "\n".join(plugin_law_lines(pk.R_A, pk.R_B, physics, 0.0, library))
    assert old in ref
    return {"harmonic/cut": ref, "plugin": ref.replace(old, new)}


def positions(work: Path, text: str, tag: str):
    """Run ``text`` and dump the final positions (id-sorted)."""
    text += f"write_dump all custom {tag}.dump id type x y modify format float %.17g sort id\n"
    (work / f"{tag}.lmp").write_text(text)
    engine.run(f"{tag}.lmp", f"{tag}.log", cwd=work, label=tag)
    _, atoms = read_atoms_dump(work / f"{tag}.dump")
    return atoms


def largest_moves(pa, pb, Lx: float) -> tuple[float, float]:
    """The largest |Δx| (across the period) and |Δy| between two position tables."""
    dx = pb["x"].to_numpy() - pa["x"].to_numpy()
    dx -= Lx * np.round(dx / Lx)
    return float(np.abs(dx).max()), float(np.abs(pb["y"].to_numpy() - pa["y"].to_numpy()).max())


def trajectory_section(tmp, cases, packings, physics, protocol, library, steps) -> list[str]:
    """Section 2: the largest position difference after ``steps`` steps under each law, and
    (cohesive cases) the reference's round-off twin (neighbour skin 0.6) against it."""
    body = []
    proto = replace(protocol, max_steps=steps)
    for c in cases:
        work = tmp / f"traj-{c.name}"
        work.mkdir()
        pk = packings[c]
        write_data_file(pk, work / "in.data")
        inputs = inputs_of(c, pk, physics, proto, library)
        if c.D_cohesion > 0:
            inputs["twin (skin 0.6)"] = render(
                c, pk, physics, replace(proto, skin=0.6), checks=False, **FILES
            )
        (ref_name, ref_text), *others = inputs.items()
        ref = positions(work, ref_text, "ref")
        moved = np.abs(ref["y"].to_numpy() - pk.y).max()
        for k, (name, text) in enumerate(others):
            dx, dy = largest_moves(ref, positions(work, text, f"other{k}"), pk.Lx)
            body.append(
                [
                    c.name,
                    pk.n_grains,
                    steps,
                    f"{name} vs {ref_name}",
                    f"{dx:.2e}",
                    f"{dy:.2e}",
                    f"{moved:.3g}",
                ]
            )
    return [
        "## 2. Trajectories",
        "",
        "The bare input (no checks) from the lattice under each law; the largest |Δx|, |Δy| of a grain",
        "at the end (diameters; x across the period), and the largest y move of a grain. The twin",
        "changes only the neighbour skin, i.e. the summation order: its difference is the round-off floor.",
        "",
        *table(["case", "grains", "steps", "laws", "max |Δx|", "max |Δy|", "largest y move"], body),
    ]


def speed_section(tmp, cases, packings, physics, protocol, library, steps, repeats, rows) -> list[str]:
    """Section 3: the bare inputs under each law, in alternation."""
    body, loops = [], {}
    proto = replace(protocol, max_steps=steps)
    for c in cases:
        work = tmp / f"speed-{c.name}"
        work.mkdir()
        write_data_file(packings[c], work / "in.data")
        inputs = inputs_of(c, packings[c], physics, proto, library)
        logs, failed = timed(work, inputs, repeats, "3 speed", c, packings[c].n_grains, steps, rows)
        if failed:
            raise SystemExit(f"{c.name}: {failed}")
        ref, plug = list(inputs)
        t_ref = median([g["loop"] for g in logs[ref]])
        t_plug = median([g["loop"] for g in logs[plug]])
        pair = {k: median([g["percent"]["Pair"] for g in logs[k]]) for k in inputs}
        loops[c] = {ref: t_ref, plug: t_plug}
        body.append(
            [c.name, ref, fmt(t_ref), fmt(t_plug), fmt(t_plug / t_ref), fmt(pair[ref]), fmt(pair[plug])]
        )
    md = [
        "## 3. Speed",
        "",
        f"The bare inputs of {steps} steps from the lattice, the laws in alternation, {repeats} rounds;",
        "medians of LAMMPS' loop time. Every run: the CSV.",
        "",
        *table(
            ["case", "against", "its loop s", "plugin loop s", "plugin / it", "Pair % it", "Pair % plugin"],
            body,
        ),
        "",
    ]
    for D_size in sorted({c.D_size for c in cases}, reverse=True):
        coh = next((c for c in cases if c.D_size == D_size and c.D_cohesion > 0), None)
        dry = next((c for c in cases if c.D_size == D_size and c.D_cohesion == 0), None)
        if coh and dry:
            r_before = loops[coh]["hybrid"] / loops[dry]["harmonic/cut"]
            r_after = loops[coh]["plugin"] / loops[dry]["harmonic/cut"]
            md.append(
                f"- D_size {D_size}: a cohesive step costs {fmt(r_before)}× a cohesionless one with the"
                f" hybrid,"
                f" {fmt(r_after)}× with the plugin."
            )
    return md


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--size", type=int, default=100, help="the lattice: N x N sites")
    p.add_argument("--steps", type=int, default=5_000, help="steps of every timed run")
    p.add_argument("--traj-steps", type=int, default=10_000, help="steps of the trajectory check")
    p.add_argument("--repeats", type=int, default=3, help="rounds of every alternation")
    p.add_argument("--speed-only", action="store_true", help="section 3 only")
    p.add_argument(
        "--groups", nargs="+", default=None, metavar="D_SIZE:D_COHESION", help="these of CASES only (all)"
    )


def chosen(groups: list[str] | None) -> list[Case]:
    """The CASES of ``groups`` ("D_size:D_cohesion"), all if None; an unknown one is refused."""
    if groups is None:
        return CASES
    known = {f"{c.D_size}:{c.D_cohesion}": c for c in CASES}
    wrong = [g for g in groups if g not in known]
    if wrong:
        raise SystemExit(f"pair_plugin --groups: {wrong} not among {sorted(known)}")
    return [known[g] for g in groups]


def run(args: argparse.Namespace) -> Report:
    system, physics = system_of(args.size, args.size), physics_of()
    # the default protocol; the held stop out of reach, so that every run does all its steps
    protocol = replace(protocol_of("fast"), force_tol=0.0)
    j0, started, load0 = cpu_jiffies(), date.today().isoformat(), os.getloadavg()[0]
    rows: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="pair-plugin-") as tmp:
        tmp = Path(tmp)
        made = pair_plugin.build(tmp / "plugin")
        if made.library is None:
            raise SystemExit(f"no plugin: {made.reason}")
        library = pair_plugin.library(tmp / "plugin")
        cases = chosen(args.groups)
        packings = {c: build_packing(system, c.D_size, c.seed) for c in cases}
        md = [
            f"Run on {started}: {os.cpu_count()} CPUs, LAMMPS {engine.lammps_version()}, one MPI rank",
            f"per run; {args.size} x {args.size} sites, seed 101 (no sweep uses it); plugin built by",
            f"`{' '.join(made.command[:6])} ...`.",
            "",
        ]
        if not args.speed_only:
            md += forces_section(system, physics, library) + [""]
            md += trajectory_section(tmp, cases, packings, physics, protocol, library, args.traj_steps) + [""]
        md += speed_section(tmp, cases, packings, physics, protocol, library, args.steps, args.repeats, rows)
    steal = steal_fraction(j0, cpu_jiffies()) if j0 else math.nan
    md += [
        "",
        f"CPU steal during the benchmark (/proc/stat): {fmt(100 * steal, 2)} %; 1-minute load average",
        f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end. Timing rows: `pair_plugin.csv`.",
    ]
    return Report("The pair style plugin against the hybrid/overlay", md, records=rows, columns=ROW_KEYS)
