"""Throughput of the production compression input: particle-steps per second and where the
time goes, on one packing per case (default 100 x 100 sites, D_size 1 and 0.1, with and
without cohesion, seed 101, which no sweep uses), from each case's initial lattice.

1. Production: the input the runner renders (``lammps_input.render`` with checks: unloaded
   stage, held stop, blow-up check, thermo), for exactly ``--steps`` steps: the stop is
   out of reach (force tolerance 0; the unloaded stage ends as in production and its steps
   count, both stages run ``upto`` the budget); every run's step count is checked in its log.
   LAMMPS' loop time and its "MPI task timing breakdown", summed over the stages.
2. Per fix: the bare input (``render(checks=False)``, what ``_bench.bare_seconds`` runs)
   without one fix at a time (its ``unfix``/``fix_modify`` lines gone, its ``f_ID`` values
   in variables replaced by 0, thermo columns and other users of it removed), all variants
   and the production input in alternation.
3. Two side by side: the production inputs of two cases as two LAMMPS processes at once
   against each alone, in alternation.
4. A tabulated cohesive law (``pair_style table linear N``, one table per type pair, knots
   uniform in r^2 with r_rep, r_mid and r_cut on knots) against the hybrid/overlay of
   harmonic/cut terms: forces of both checked against ``contact.force`` in LAMMPS, then the
   cohesive bare input timed with each, in alternation. Measured only, not adopted.

    .venv/bin/python benchmarks/throughput.py --out docs/benchmarks/throughput.md
"""

from __future__ import annotations

import argparse
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from datetime import date
from pathlib import Path

import numpy as np
from _bench import FILES, alternating, median, write_csv
from timed_run import cpu_jiffies, steal_fraction

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model import contact
from forcechains.model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, build_packing, write_data_file
from forcechains.model.params import Case, Physics
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import render

ROOT = Path(__file__).resolve().parents[1]
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
CASES = [Case(1.0, 0.0, 101), Case(1.0, 0.1, 101), Case(0.1, 0.0, 101), Case(0.1, 0.1, 101)]
ROW_KEYS = ("section", "case", "variant", "round", "n_grains", "steps", "loop_seconds", "Mps_per_s")
ROW_KEYS += tuple(f"{s}_pct" for s in SECTIONS) + ("neigh_builds", "status")

# ---------------------------------------------------------------- pure helpers (tested)


def parse_log(text: str) -> dict:
    """The runs of a LAMMPS log with steps > 0, summed: ``steps``, ``loop`` (seconds),
    ``runs`` (steps of each), ``seconds`` and ``percent`` by section of the "MPI task timing
    breakdown" (percent of the summed loop time), ``neigh_builds``."""
    chunks = re.split(r"(?=^Loop time of )", text, flags=re.M)[1:]
    out = dict(steps=0, loop=0.0, runs=[], seconds=dict.fromkeys(SECTIONS, 0.0), neigh_builds=0)
    for chunk in chunks:
        m = re.match(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", chunk)
        if not m or int(m[2]) == 0:
            continue
        out["steps"] += int(m[2])
        out["loop"] += float(m[1])
        out["runs"].append(int(m[2]))
        for name in SECTIONS:
            row = re.search(rf"^{name}\s*\|(.*)$", chunk, re.M)
            if row:  # columns: min | avg | max | %varavg | %total; Other has only avg
                cells = [c.strip() for c in row[1].split("|")]
                out["seconds"][name] += float(cells[1])
        builds = re.search(r"^Neighbor list builds = (\d+)", chunk, re.M)
        out["neigh_builds"] += int(builds[1]) if builds else 0
    out["percent"] = {
        k: 100 * v / out["loop"] if out["loop"] else math.nan for k, v in out["seconds"].items()
    }
    return out


def fix_ids(text: str) -> list[str]:
    """IDs of the ``fix`` commands of an input, in order (comments skipped)."""
    return [ln.split()[1] for ln in text.splitlines() if ln.split()[:1] == ["fix"]]


def _ref(kind: str, name: str) -> str:
    return rf"\b{kind}_{re.escape(name)}\b(\[\d+\])?"


def without_fix(text: str, fix_id: str) -> str:
    """``text`` without ``fix fix_id`` and every reference to it: its ``unfix`` and
    ``fix_modify`` lines are dropped; in a ``variable`` its value ``f_ID`` / ``f_ID[i]`` becomes
    0 (the variable and its users stay); a ``thermo_style`` loses the columns that name it;
    any other line that uses it goes, and so, in turn, do the users of what that line
    defined (a fix or compute). Comments are kept as they are."""
    gone = {("f", fix_id)}
    lines = text.splitlines(keepends=True)
    while True:
        out, grew = [], False
        for line in lines:
            words = line.split()
            if not words or words[0].startswith("#"):
                out.append(line)
                continue
            if words[0] in ("fix", "unfix", "fix_modify") and ("f", words[1]) in gone:
                continue
            if words[0] == "compute" and ("c", words[1]) in gone:
                continue
            pattern = "|".join(_ref(k, n) for k, n in sorted(gone))
            if not re.search(pattern, line):
                out.append(line)
            elif words[0] == "variable":
                out.append(re.sub(pattern, "0", line))
            elif words[0] == "thermo_style":
                kept = [w for w in words if not re.fullmatch(pattern, w)]
                out.append(f"{kept[0]:<16}{' '.join(kept[1:])}\n")
            elif words[0] in ("fix", "compute"):
                gone.add((words[0][0], words[1]))
                grew = True
            # any other user (print, dump, run every ...) is dropped with nothing to follow
        lines = out
        if not grew:
            return "".join(lines)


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


# ---------------------------------------------------------------- LAMMPS runs


def run_text(work: Path, text: str, tag: str) -> dict:
    """Run ``text`` in ``work`` as ``tag.lmp`` (log ``tag.log``); its parsed log."""
    (work / f"{tag}.lmp").write_text(text)
    engine.run(f"{tag}.lmp", f"{tag}.log", cwd=work, label=tag)
    return parse_log((work / f"{tag}.log").read_text())


def row(section, case, variant, rnd, n_grains, steps_wanted, log=None, status="ok") -> dict:
    """One timing row of the CSV (``log``: a ``parse_log`` result, or None for a failure)."""
    r = dict.fromkeys(ROW_KEYS, "")
    r.update(section=section, case=case, variant=variant, round=rnd, n_grains=n_grains, status=status)
    if log is not None:
        r.update(steps=log["steps"], loop_seconds=log["loop"], neigh_builds=log["neigh_builds"])
        r["Mps_per_s"] = n_grains * log["steps"] / log["loop"] / 1e6
        r.update({f"{s}_pct": log["percent"][s] for s in SECTIONS})
        if log["steps"] != steps_wanted:
            r["status"] = f"ran {log['steps']} steps, not {steps_wanted}"
    return r


def timed(
    work: Path, inputs: dict[str, str], repeats: int, section: str, case, n_grains, steps, rows, walls=None
):
    """All ``inputs`` in alternation, ``repeats`` rounds; a variant that fails is not run
    again. Appends rows; returns {name: [parsed logs]} and {name: error of a failure}.
    ``walls`` ({name: []}): also each run's wall seconds (the whole process, start-up and
    reading included)."""
    logs: dict[str, list[dict]] = {k: [] for k in inputs}
    failed: dict[str, str] = {}
    rnd = {"n": 0}

    def one(name: str) -> float:
        if name == next(iter(inputs)):
            rnd["n"] += 1
        if name in failed:
            return math.nan
        t0 = time.perf_counter()
        try:
            log = run_text(work, inputs[name], re.sub(r"\W", "_", name))
        except engine.SimulationError as err:
            failed[name] = str(err).split(": ", 1)[-1]
            rows.append(row(section, case.name, name, rnd["n"], n_grains, steps, status=failed[name]))
            return math.nan
        if walls is not None:
            walls[name].append(time.perf_counter() - t0)
        logs[name].append(log)
        rows.append(row(section, case.name, name, rnd["n"], n_grains, steps, log))
        return log["loop"]

    alternating(list(inputs), repeats, one)
    return logs, failed


def med(logs: list[dict], key: str = "loop") -> float:
    return median([g[key] for g in logs]) if logs else math.nan


def med_pct(logs: list[dict], section: str) -> float:
    return median([g["percent"][section] for g in logs]) if logs else math.nan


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


# ---------------------------------------------------------------- the benchmark


def git_describe() -> str:
    out = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True)
    return out.stdout.strip() or "unknown"


def fmt(x: float, digits: int = 3) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}g}"


def table(header: list[str], body: list[list]) -> list[str]:
    return [
        "| " + " | ".join(header) + " |",
        "|" + "---|" * len(header),
        *("| " + " | ".join(str(c) for c in r) + " |" for r in body),
    ]


class Bench:
    """The cases' packings, inputs and work directories, and the timing rows so far."""

    def __init__(
        self, tmp: Path, cases: list[Case], system, physics: Physics, protocol, steps: int, repeats: int
    ):
        self.cases, self.physics, self.N, self.R = cases, physics, steps, repeats
        self.rows: list[dict] = []
        self.work, self.prod, self.bare, self.grains, self.pack = {}, {}, {}, {}, {}
        for c in cases:
            self.work[c] = tmp / c.name
            self.work[c].mkdir()
            self.pack[c] = build_packing(system, c.D_size, c.seed)
            write_data_file(self.pack[c], self.work[c] / "in.data")
            self.prod[c] = render(c, self.pack[c], physics, protocol, **FILES)
            self.bare[c] = render(c, self.pack[c], physics, protocol, checks=False, **FILES)
            self.grains[c] = self.pack[c].n_grains

    def production(self) -> list[str]:
        """Section 1: the production input of every case, the cases in alternation."""
        names = {c.name: c for c in self.cases}
        logs = {c: [] for c in self.cases}
        rnd = {"n": 0}

        def one(name: str) -> float:
            c = names[name]
            rnd["n"] += name == self.cases[0].name
            log = run_text(self.work[c], self.prod[c], "production")
            logs[c].append(log)
            self.rows.append(row("1 production", name, "production", rnd["n"], self.grains[c], self.N, log))
            return log["loop"]

        alternating(list(names), self.R, one)
        body = []
        for c in self.cases:
            lg, n = logs[c], self.grains[c]
            stages = " + ".join(str(s) for s in lg[-1]["runs"])
            body.append(
                [c.name, n, stages, fmt(med(lg)), fmt(n * self.N / med(lg) / 1e6)]
                + [fmt(med_pct(lg, s)) for s in SECTIONS]
            )
        head = ["case", "grains", "steps (unloaded + loaded)", "loop s", "M particle-steps/s"]
        return [
            "## 1. Production input",
            "",
            *table(head + [f"{s} %" for s in SECTIONS], body),
            "",
            "Steps of the last round's stages; every run's steps are in the CSV (`steps`; `status`",
            "says when a run did not do all of them).",
        ]

    def fixes(self) -> list[str]:
        """Section 2: the bare input without one fix at a time, and the production input."""
        md = [
            "## 2. Cost of each fix (bare input without it) and of the checks",
            "",
            "Variant = the bare input (`render(checks=False)`) without one fix (its `unfix`/`fix_modify`",
            "lines removed, its values in variables replaced by 0, thermo columns naming it dropped), all",
            "in alternation with the bare and the production input. Saving = bare - variant (production:",
            "its extra cost); per step = saving / steps; per particle-step = saving / (steps x grains).",
            "Removing a fix changes the dynamics too (e.g. neighbour-list builds): that is in the saving.",
            "",
        ]
        head = ["input", "fix style", "loop s", "saving s", "saving % of bare", "µs/step", "ns/particle-step"]
        for c in self.cases:
            inputs = {"bare": self.bare[c], "production": self.prod[c]}
            inputs |= {f"without {f}": without_fix(self.bare[c], f) for f in fix_ids(self.bare[c])}
            logs, failed = timed(
                self.work[c], inputs, self.R, "2 fixes", c, self.grains[c], self.N, self.rows
            )
            full, body = med(logs["bare"]), []
            for name in inputs:
                fix = name.removeprefix("without ")
                style = next(
                    (ln.split()[3] for ln in self.bare[c].splitlines() if ln.split()[:2] == ["fix", fix]), ""
                )
                if name in failed:
                    body.append([name, style, "not removable: " + failed[name][:90], "", "", "", ""])
                    continue
                t = med(logs[name])
                saving = t - full if name == "production" else full - t
                per_step = [fmt(1e6 * saving / self.N), fmt(1e9 * saving / (self.N * self.grains[c]))]
                body.append([name, style, fmt(t), fmt(saving), fmt(100 * saving / full), *per_step])
            body.append(
                ["neighbour-list builds (bare)", "", fmt(med(logs["bare"], "neigh_builds")), "", "", "", ""]
            )
            md += [f"**{c.name}** ({self.grains[c]} grains)", "", *table(head, body), ""]
        return md

    def side_by_side(self) -> list[str]:
        """Section 3: two production inputs at once against each alone."""
        body = []
        cases = self.cases
        for a, b in ((cases[0], cases[1]), (cases[2], cases[3])):
            alone, both = {a: [], b: []}, {a: [], b: []}
            for rnd in range(1, self.R + 1):
                for c in (a, b):
                    alone[c].append(run_text(self.work[c], self.prod[c], "alone"))
                    self.rows.append(
                        row("3 side by side", c.name, "alone", rnd, self.grains[c], self.N, alone[c][-1])
                    )
                with ThreadPoolExecutor(2) as pool:
                    futures = {
                        c: pool.submit(run_text, self.work[c], self.prod[c], "together") for c in (a, b)
                    }
                    for c, fut in futures.items():
                        both[c].append(fut.result())
                        other = (b if c is a else a).name
                        log = both[c][-1]
                        self.rows.append(
                            row("3 side by side", c.name, f"with {other}", rnd, self.grains[c], self.N, log)
                        )
            for c in (a, b):
                ratio = med(both[c]) / med(alone[c])
                body.append(
                    [c.name, (b if c is a else a).name, fmt(med(alone[c])), fmt(med(both[c])), fmt(ratio)]
                )
            work = (self.grains[a] + self.grains[b]) * self.N / 1e6
            seq = work / (med(alone[a]) + med(alone[b]))
            par = work / max(med(both[a]), med(both[b]))
            body.append(
                ["both, M particle-steps/s", "", f"{fmt(seq)} one after the other", f"{fmt(par)} at once", ""]
            )
        return [
            "## 3. Two compressions side by side",
            "",
            "The production inputs of two cases as two LAMMPS processes started together (one per",
            "core), against each alone; each round runs A alone, B alone, then both. Slowdown =",
            "together / alone. Both: the two cases' particle-steps over the sum of the alone times",
            "and over the longer of the together times.",
            "",
            *table(["case", "beside", "alone loop s", "together loop s", "slowdown"], body),
        ]

    def law_table(self, refine: int, verify_refine: list[int]) -> list[str]:
        """Section 4: the tabulated law, checked against contact.force, timed against the
        hybrid/overlay on the cohesive bare inputs."""
        verify, timing, first = [], [], True
        for c in (c for c in self.cases if c.D_cohesion > 0):
            p, work = self.pack[c], self.work[c]
            hyb = force_errors(
                probe_forces(work, p.R_A, p.R_B, hybrid_block(self.bare[c]), self.physics, c.D_cohesion)
            )
            checks = {"hybrid/overlay (production)": hyb}
            for k in sorted(set(verify_refine if first else []) | {refine}):
                n, text = law_tables(p.R_A, p.R_B, self.physics, c.D_cohesion, k)
                (work / "law.table").write_text(text)
                block = with_table("pair_style\n", n, "law.table")
                checks[f"table linear {n} (refine {k})"] = force_errors(
                    probe_forces(work, p.R_A, p.R_B, block, self.physics, c.D_cohesion)
                )
            first = False
            for style, e in checks.items():
                verify.append(
                    [c.name, style, f"{e['rel']:.2e}", f"{e['r']!r} ({e['pair']})", f"{e['abs']:.2e}"]
                )
                status = f"max rel {e['rel']:.3e} at r={e['r']!r}; max abs {e['abs']:.3e}"
                self.rows.append(row("4 law check", c.name, style, 0, 0, 0, status=status))
            n, text = law_tables(p.R_A, p.R_B, self.physics, c.D_cohesion, refine)
            (work / "law.table").write_text(text)
            inputs = {
                "hybrid/overlay": self.bare[c],
                f"table linear {n}": with_table(self.bare[c], n, "law.table"),
            }
            logs, failed = timed(work, inputs, self.R, "4 table", c, self.grains[c], self.N, self.rows)
            h, t = (med(logs[k]) for k in inputs)
            tab = list(inputs)[1]
            t_text = "failed: " + failed[tab][:90] if tab in failed else fmt(t)
            pct = [fmt(med_pct(logs[k], "Pair")) for k in inputs]
            timing.append([c.name, fmt(h), t_text, fmt(t / h), *pct])
        return [
            "## 4. Cohesive law as one table (measured, not adopted)",
            "",
            "`pair_style table linear N`, one table per type pair, knots uniform in r² (RSQ spacing,",
            "N entries, rhi = the cutoff: LAMMPS uses the file's values as given), r_rep, r_mid and",
            "r_cut on knots, the first knot at 0.98 r_rep (a pair closer than that stops LAMMPS:",
            '"Pair distance < table inner cutoff"); refine k: N = (1584 + 804) k + 1 at δ = 0.01.',
            "LAMMPS interpolates F/r linearly in r², not F in r: the law, linear in r, is exact at the",
            "knots only. Forces from LAMMPS (`run 0`, the force on one atom of each of 56 isolated pairs",
            "per type pair: every branch, each breakpoint and 1e-6, 1e-5 r_rep either side of it)",
            "against `contact.force`; relative error |ΔF| / |F| off the breakpoints, |ΔF| over every point:",
            "",
            *table(
                ["case", "pair law", "largest relative error", "at r (type pair)", "largest abs error"],
                verify,
            ),
            "",
            f"The bare cohesive input with each law (the table at refine {refine}), in alternation:",
            "",
            *table(
                [
                    "case",
                    "hybrid/overlay loop s",
                    "table loop s",
                    "table / hybrid",
                    "Pair % hybrid",
                    "Pair % table",
                ],
                timing,
            ),
        ]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", type=int, default=100, help="sites per row")
    ap.add_argument("--rows", type=int, default=100)
    ap.add_argument("--steps", type=int, default=20_000, help="steps of every run")
    ap.add_argument("--repeats", type=int, default=3, help="rounds of every alternation")
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--refine", type=int, default=10, help="table knots of the timed table (section 4)")
    ap.add_argument(
        "--verify-refine", type=int, nargs="*", default=[1, 10, 100], help="also checked (first case)"
    )
    ap.add_argument("--out", default="docs/benchmarks/throughput.md")
    args = ap.parse_args(argv)
    command = "python benchmarks/throughput.py " + " ".join(shlex.quote(a) for a in (argv or sys.argv[1:]))
    system, physics = system_of(args.sites, args.rows), physics_of()
    # the default protocol; the held stop out of reach (force tolerance 0), so that every run
    # does all its steps; the unloaded stage ends as in production (its steps count)
    protocol = replace(protocol_of("fast"), max_steps=args.steps, force_tol=0.0)
    cases = [replace(c, seed=args.seed) for c in CASES]
    j0, started, load0 = cpu_jiffies(), date.today().isoformat(), os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="throughput-") as tmp:
        b = Bench(Path(tmp), cases, system, physics, protocol, args.steps, args.repeats)
        md = [
            "# Throughput of the production input",
            "",
            f"Made by `{command}` on {started}: {os.cpu_count()} CPUs, `git describe` {git_describe()},",
            f"LAMMPS {engine.lammps_version()}, one MPI rank per run; {args.sites} x {args.rows} sites",
            f"({b.grains[cases[0]]} grains), {args.steps} steps per run, {args.repeats} round(s) of every",
            f"alternation, seed {args.seed}. Seconds are LAMMPS' loop time (summed over the runs of an",
            "input); particle-steps/s = grains x steps / loop seconds; medians over the rounds. Sections",
            "(Pair, Neigh, ...) are LAMMPS' timing breakdown, % of the loop time.",
            "",
        ]
        md += b.production() + [""] + b.fixes() + b.side_by_side() + [""]
        md += b.law_table(args.refine, args.verify_refine)
    steal = steal_fraction(j0, cpu_jiffies()) if j0 else math.nan
    csv_name = Path(args.out).with_suffix(".csv").name
    md += [
        "",
        f"CPU steal during the benchmark (/proc/stat): {fmt(100 * steal, 2)} %; 1-minute load average",
        f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end. Every timing row: `{csv_name}`.",
    ]
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(md) + "\n")
    write_csv(b.rows, out.with_suffix(".csv"))
    print(out.read_text())


if __name__ == "__main__":
    main()
