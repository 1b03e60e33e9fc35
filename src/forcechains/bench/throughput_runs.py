"""The timed LAMMPS runs of the throughput benchmark: one input run and its parsed log, the
CSV row of a run, inputs in alternation, medians, and the Markdown tables."""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

from ..simulate import engine
from .lammps_text import SECTIONS, parse_log
from .timing import alternating, median

ROW_KEYS = ("section", "case", "variant", "round", "n_grains", "steps", "loop_seconds", "Mps_per_s")
ROW_KEYS += tuple(f"{s}_pct" for s in SECTIONS) + ("neigh_builds", "status")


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
    """The median of ``key`` over parsed logs (NaN for none)."""
    return median([g[key] for g in logs]) if logs else math.nan


def med_pct(logs: list[dict], section: str) -> float:
    """The median share of the loop time of ``section`` over parsed logs (NaN for none)."""
    return median([g["percent"][section] for g in logs]) if logs else math.nan


def fmt(x: float, digits: int = 3) -> str:
    """A number to ``digits`` significant digits, "–" where it is missing."""
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}g}"


def table(header: list[str], body: list[list]) -> list[str]:
    """A Markdown table."""
    return [
        "| " + " | ".join(header) + " |",
        "|" + "---|" * len(header),
        *("| " + " | ".join(str(c) for c in r) + " |" for r in body),
    ]
