"""What the benchmark scripts share: a bare LAMMPS run (the compression without checks or
output, ``lammps_input.render(checks=False)``), LAMMPS' own loop time, settings timed in
alternation, and the CSV writer. Not a benchmark itself."""

from __future__ import annotations

import csv
import re
import statistics
from collections.abc import Callable
from pathlib import Path

from forcechains.model.lattice import Packing, build_packing, write_data_file
from forcechains.model.params import Case, Physics, System
from forcechains.model.protocol import SERIAL, Execution, Protocol
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import render

FILES = dict(
    data_file="in.data", atoms_dump="atoms.dump", pairs_dump="pairs.dump", summary_file="summary.json"
)


def loop_seconds(log: Path) -> float:
    """LAMMPS' "Loop time" of the longest run in a log (the main run, not a ``run 0``)."""
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log.read_text())
    return max(float(t) for t, n in times if int(n) > 0)


def run_input(work: Path, text: str, execution: Execution = SERIAL) -> float:
    """Run the LAMMPS input ``text`` in ``work`` (which holds its data file); its loop time."""
    (work / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=work, execution=execution, label="benchmark")
    return loop_seconds(work / "log.lammps")


def bare_seconds(
    work: Path,
    system: System,
    physics: Physics,
    protocol: Protocol,
    case: Case,
    execution: Execution = SERIAL,
    packing: Packing | None = None,
) -> float:
    """Loop time of ``protocol.max_steps`` steps of the case's compression, bare (no stop or
    blow-up check, no thermo, no final state): the same work for every setting."""
    packing = packing or build_packing(system, case.D_size, case.seed)
    write_data_file(packing, work / "in.data")
    text = render(case, packing, physics, protocol, checks=False, **FILES)
    return run_input(work, text, execution)


def alternating(names: list[str], repeats: int, one: Callable[[str], float]) -> dict[str, list[float]]:
    """``one(name)`` for every name in turn, ``repeats`` rounds (so that a slow spell of a
    shared machine hits every setting alike); the seconds of each name."""
    times: dict[str, list[float]] = {n: [] for n in names}
    for _ in range(repeats):
        for n in names:
            times[n].append(one(n))
    return times


def median(values: list[float]) -> float:
    return statistics.median(values)


def write_csv(rows: list[dict], path: str | Path) -> None:
    """Rows (dicts with the same keys) as CSV, header first; the directory is made."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
