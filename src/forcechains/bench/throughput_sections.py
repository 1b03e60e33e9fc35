"""The three sections of the throughput benchmark (``throughput``) on the cases' packings: the
production input, the cost of each fix, and two compressions side by side."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..model.lattice import build_packing, write_data_file
from ..model.params import Case, Physics
from ..simulate.lammps_input import SCRATCH_FILES, render
from .lammps_text import SECTIONS, fix_ids, without_fix
from .throughput_runs import fmt, med, med_pct, row, run_text, table, timed
from .timing import alternating

#: The file names the inputs are rendered with.
FILES = SCRATCH_FILES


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
