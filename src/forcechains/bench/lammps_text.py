"""LAMMPS text for the benchmarks: the timing breakdown of a log, and an input without one of
its fixes (every reference to it followed and removed)."""

from __future__ import annotations

import math
import re

#: The sections of LAMMPS' "MPI task timing breakdown".
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")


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
