"""docs/mutations.md from mutmut's results: per module of the package, its mutants, how many the
tests killed, how many timed out, survived or reached no test; then every surviving mutant by
name, and every line the tool is told to leave alone (``# pragma: no mutate``) with its reason.

    .venv/bin/python tests/mutmut_full.py     # `make mutations`: mutmut in .mutmut/, then this
    .venv/bin/python tests/mutmut_report.py --mutants .mutmut/mutants --commit <sha> > docs/mutations.md

The results are read from ``mutants/src/forcechains/**/*.py.meta`` (mutmut 3's record of each
mutant's exit code). A pragma must give its reason on its line, ``# pragma: no mutate: <why>``,
in words or as a tag of REASONS (``# pragma: no mutate: dtype``); a statement too long for a
trailing tag sits between ``# pragma: no mutate start, <why>`` and ``# pragma: no mutate end``
lines. A bare pragma is refused, naming the file and line."""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from fnmatch import fnmatch
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "forcechains"

#: mutmut's exit codes (mutmut/stats.py, 3.8.1) folded into the report's columns.
STATUS = {1: "killed", 3: "killed", 37: "killed", 0: "survived", 5: "no tests", 33: "no tests", 34: "skipped"}
STATUS |= dict.fromkeys((36, -24, 24, 152, 255), "timeout")
COLUMNS = ("mutants", "killed", "timeout", "survived", "no tests", "not run", "other")
PRAGMA = re.compile(r"#\s*pragma:\s*no mutate\b(?P<tail>.*)$")
#: Why a line is left alone, by the tag its pragma names: each an equivalent mutant, one
#: that no input can tell from the code.
REASONS = {
    "dtype": "equivalent: the `dtype` of `np.asarray`/`np.array` of numeric input; what follows is float"
    " (or int) either way",
    "strict": "equivalent: `zip(strict=True)` over arrays of one length by construction",
    "einsum": "equivalent: `np.einsum` reads upper-case subscripts as lower-case ones",
    "clamp": "equivalent: the clamp only absorbs round-off (a unit vector's component above 1)",
    "eigen": "equivalent: column +1 of a 2 x 2 eigenbasis is column -1",
    "reflection": "equivalent: flipping every unwrapped branch reflects a chain's centres through its"
    " root, which keeps its long axis",
    "component": "equivalent: a chain is a connected component, so a search from its root stays in it",
    "empty": "equivalent: the guard of an empty input returns what the general expression returns",
    "continuous": "equivalent: at a breakpoint both branches give the same force (the law is continuous)",
    "default": "equivalent: the argument restates the function's default",
    "nan": "equivalent: `float()` reads 'NAN' as it reads 'nan'",
    "isel": "equivalent: `isel(drop=...)` of the reference's one D_cohesion: assigned into the sweep's"
    " dataset, its variables take the sweep's D_cohesion coordinate either way (identical datasets)",
    "attrs": "equivalent: a DataArray assigned into a Dataset keeps its attributes, so updating them"
    " again with the same ones changes nothing",
    "import": "not judged: the call runs once, at import, before mutmut switches a mutant on",
    "fallback": "equivalent: a fallback value only has to differ from the one it is compared with",
    "injective": "equivalent: any one-to-one integer key of an unordered id pair serves",
    "order": "equivalent: the sort's stability only orders ties, and there are none that matter (unique"
    " ids; pairs read as a set)",
    "window": "equivalent: a wider candidate window is filtered by the exact distance test after it",
    "budget": "a performance knob: the batch size and the batch budget decide how fast, and when an"
    " overfull slab gives up, not the law of the placement",
    "box": "equivalent: any y period above 2 H keeps every disc's image out of reach (slabs above 1 d)",
    "slice": "equivalent: a longer slice still starts with the same rows, the only ones read",
    "cohesionless": "equivalent: without cohesion K_att = 0, so the cohesive range never shows",
    "case": "equivalent: numpy reads a sort kind in any letter case",
    "format": "equivalent: the JSON's indentation, not its content",
    "nonempty": "equivalent: `contact.ramps` always returns a term, so the sum's start value never shows",
    "tie": "equivalent: `<` and `<=` differ only for a spread exactly 1e-12 of the values' size, which a"
    " search of floats from 1 to 2 did not find",
    "unit": "equivalent: `side` is copysign(1, ...): only its sign is read, and it is never 0",
    "falsy": "equivalent: scipy reads `equal_var=None` as False (Welch's test either way)",
    "sign": "equivalent: a claim's sign is +1 or -1, never 0",
    "required": "equivalent: every case's attributes carry K_rep, so the default never applies",
    "freudbox": "equivalent: freud makes a box with Lz = 0 two-dimensional itself, and any y period above"
    " 2 H keeps every image out of reach",
    "wrap": "equivalent: freud wraps points into its periodic box, so shifting them in x, or in y within the"
    " y period's gap, changes no bond",
    "tiebreak": "equivalent: the width's and the height's bounds tie in no packing searched (2-79 sites,"
    " 1-119 rows, six D_size; every fraction_A at D_size 1), so the tie-break never acts",
    "unreachable": "equivalent: the schema's least packing (4 rows) still takes a range of 0.70, so no"
    " bound is 0 or less and this branch never runs",
    "zeros": "equivalent: the largest of one zero or of two is 0",
    "colour": "equivalent: matplotlib reads a colour's name in any letter case; the look's keywords"
    " (widths, drawing order) are the style sheet's",
    "backend": "equivalent: matplotlib reads a backend's name in any letter case",
    "freudnn": "equivalent: freud's Hexatic(k=6) takes the 6 nearest neighbours itself when given none"
    " (the same psi_6 to 1e-7, its single precision)",
    "half": "equivalent: `resplit_sigma_yy` by `half` returns sigma_yy itself, so resplitting a `half`"
    " reading changes nothing",
    "boolschema": "equivalent: a schema that is no dict is a boolean one, whose error names no keyword, so"
    " no branch reads it",
    "validated": "equivalent: a validated integer list holds ints and whole floats only, and int() of an"
    " int is that int",
    "pairs": "equivalent: cKDTree's set of index pairs serves as its array (each pair read once, in any"
    " order)",
}


def status(code: int | None) -> str:
    """The report's column of one mutant's exit code (None: not yet run, e.g. a run stopped)."""
    if code is None:
        return "not run"
    return STATUS.get(code, "other")


def results(mutants: Path) -> dict[str, dict[str, int | None]]:
    """module path below the package -> {mutant name: exit code}, from mutmut's meta files."""
    out = {}
    base = mutants / "src" / "forcechains"
    for meta in sorted(base.rglob("*.py.meta")):
        module = meta.relative_to(base).as_posix().removesuffix(".meta")
        out[module] = json.loads(meta.read_text())["exit_code_by_key"]
    return out


def counts(codes: dict[str, int | None]) -> Counter:
    """The columns of one module: its mutants, and how many of each status."""
    c = Counter(status(v) for v in codes.values())
    c["mutants"] = len(codes)
    return c


def _marked(text: str) -> list[tuple[int, str, str | None]]:
    """(line number, line, the pragma's tail) of every line mutmut leaves alone: each pragma
    line (its tail after ``no mutate``) and each line inside a ``start``/``end`` region (None)."""
    out, inside = [], False
    for n, line in enumerate(text.splitlines(), 1):
        m = PRAGMA.search(line)
        tail = m.group("tail").lstrip(" :,").strip() if m else None
        if m or inside:
            out.append((n, line, tail))
        if tail is not None and tail.startswith("start"):
            inside = True
        elif tail == "end":
            inside = False
    return out


def pragmas(package: Path = PACKAGE) -> list[tuple[str, int, str]]:
    """(module, line, reason) of every ``# pragma: no mutate`` in the package (a region's
    ``start`` line with its reason; its ``end`` line is not listed); a pragma without a reason
    raises ValueError naming the file and line."""
    found, bare = [], []
    for path in sorted(package.rglob("*.py")):
        for n, _, tail in _marked(path.read_text()):
            if tail is None or tail == "end":
                continue
            reason = tail.removeprefix("start").lstrip(" :,").strip() if tail.startswith("start") else tail
            where = path.relative_to(package).as_posix()
            if not reason:
                bare.append(f"{where}:{n}")
            found.append((where, n, reason))
    if bare:
        raise ValueError("a `# pragma: no mutate` needs its reason (`: <why>`): " + ", ".join(bare))
    return found


def _functions(text: str) -> list[tuple[int, int, str]]:
    """(first line, last line, mutmut's name) of every top-level function and method."""
    import ast

    spans = []
    for node in ast.parse(text).body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            spans.append((node.lineno, node.end_lineno, f"x_{node.name}"))
        elif isinstance(node, ast.ClassDef):
            for sub in node.body:
                if isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    spans.append((sub.lineno, sub.end_lineno, f"x\u01c1{node.name}\u01c1{sub.name}"))
    return spans


def pragma_lines(package: Path = PACKAGE) -> dict[str, dict[str, list[str]]]:
    """Module -> function (mutmut's name; "" outside any) -> the stripped lines mutmut leaves
    alone there: every pragma line and every line of a ``start``/``end`` region, in order."""
    out: dict[str, dict[str, list[str]]] = {}
    for path in sorted(package.rglob("*.py")):
        text = path.read_text()
        spans, found = _functions(text), {}
        for n, line, _ in _marked(text):
            where = next((name for a, b, name in spans if a <= n <= b), "")
            found.setdefault(where, []).append(line.strip())
        out[path.relative_to(package).as_posix()] = found
    return out


def forget_changed_pragmas(work: Path, package: Path = PACKAGE) -> list[str]:
    """Forget mutmut's results of every function whose pragmas changed since ``work``'s last
    run (of the whole module when a pragma outside a function changed).

    mutmut 3.8.1 keeps a function's results while its syntax tree (``ast.dump``) is unchanged,
    and comments are not in it: a pragma added or removed renumbers the function's mutants
    under the results of the old numbers. Returns what was forgotten, ``module`` or
    ``module::function``."""
    record = work / "pragma_lines.json"
    now = pragma_lines(package)
    before = json.loads(record.read_text()) if record.exists() else {}
    forgotten = []
    for module, functions in now.items():
        old = before.get(module)
        if old == functions or (isinstance(old, list) and old == sum(functions.values(), [])):
            continue  # unchanged (a record of the old per-module form compared as one list)
        meta = work / "mutants" / "src" / "forcechains" / f"{module}.meta"
        old = old if isinstance(old, dict) else {"": ["(unknown)"]}
        changed = sorted(f for f in set(functions) | set(old) if old.get(f) != functions.get(f))
        if "" in changed or not meta.exists():
            meta.unlink(missing_ok=True)
            forgotten.append(module)
            continue
        data = json.loads(meta.read_text())
        prefix = "forcechains." + module.removesuffix(".py").replace("/", ".") + "."
        gone = tuple(f"{prefix}{f}__mutmut_" for f in changed)
        codes = data["exit_code_by_key"]
        data["exit_code_by_key"] = {k: v for k, v in codes.items() if not k.startswith(gone)}
        meta.write_text(json.dumps(data, indent=4))
        forgotten += [f"{module}::{f}" for f in changed]
    work.mkdir(parents=True, exist_ok=True)
    record.write_text(json.dumps(now, indent=1))
    return forgotten


def row(name: str, c: Counter) -> str:
    return "| " + " | ".join([name, *(str(c[k]) for k in COLUMNS)]) + " |"


def summary(c: Counter) -> str:
    """``c``'s mutants in words, with the share not killed (survived or reached by no test) of
    those mutmut judged (a stopped run's "not run" are counted apart), and those not judged yet."""
    unkilled = c["survived"] + c["no tests"]
    judged = c["mutants"] - c["not run"]
    share = 100 * unkilled / judged if judged else 0.0
    return (
        f"{c['mutants']} mutants: {c['killed']} killed, {c['timeout']} timed out, {c['survived']} survived,"
        f" {c['no tests']} reached by no test ({share:.1f} % of the {judged} judged not killed),"
        f" {c['not run']} not run yet"
    )


#: What a whole-package run mutates and tests (`make mutations`).
WHOLE = (
    "`make mutations`",
    "`src/forcechains`, against the tests without the LAMMPS, Snakemake, SLURM and source-text markers"
    " (`pyproject.toml`, `[tool.mutmut]`)",
)


def report(
    res: dict[str, dict[str, int | None]],
    marks: list[tuple[str, int, str]],
    commit: str,
    made: tuple[str, str] = WHOLE,
    scopes: dict[str, tuple[str, ...]] | None = None,
    named: tuple[str, ...] | None = None,
) -> str:
    """The Markdown page; ``made``: (the command, what it mutated against which tests);
    ``scopes``: a subtotal line for each named group of modules (``fnmatch`` patterns);
    ``named``: the scopes whose survivors are listed by name (all if None)."""
    scopes = scopes or {}
    named = tuple(scopes) if named is None else named
    within = {name: {m for m in res if any(fnmatch(m, p) for p in ps)} for name, ps in scopes.items()}
    total, lines, part = Counter(), [], {name: Counter() for name in scopes}
    for module, codes in res.items():
        c = counts(codes)
        total.update(c)
        lines.append(row(f"`{module}`", c))
        for name, modules in within.items():
            if module in modules:
                part[name].update(c)
    out = [
        "# Mutation testing: what the tests catch",
        "",
        f"Made by {made[0]} at commit {commit}: mutmut 3.8.1 over {made[1]}.",
        "Generated by `tests/mutmut_report.py` from mutmut's results; do not edit by hand.",
        "",
        f"{summary(total)}.",
        *(f"Of these, {name}: {summary(c)}." for name, c in part.items()),
        "The hand-written mutants of the LAMMPS templates and the schema's defaults are in"
        " [`template_mutations.md`](template_mutations.md).",
        "The figures' look (sizes, widths, fonts) sits in module constants (`study/look.py`, the speed"
        " figure's module), which mutmut does not mutate; the tests check what each figure shows.",
        "The run's record is committed ([`mutations/`](mutations/)), so that a fresh clone resumes it.",
        "",
        "| module | " + " | ".join(COLUMNS) + " |",
        "|---" * (len(COLUMNS) + 1) + "|",
        *lines,
        row("**all**", total),
        "",
        "## Lines left alone, and why",
        "",
        "Each line marked `# pragma: no mutate` with its reason (mutmut makes no mutant of it).",
        "",
    ]
    if marks:
        out += ["| line | reason |", "|---|---|"]
        out += [f"| `{m}:{n}` | {REASONS.get(reason, reason)} |" for m, n, reason in marks]
    else:
        out.append("None.")
    out += ["", "## Survivors", ""]
    if scopes:
        out += [
            f"Those of {', '.join(named)}, by name; the others are counted in the table above"
            " (`mutmut results` in the run's directory names them).",
            "",
        ]
    survivors = [
        f"- `{name}` ({status(code)})"
        for module, codes in res.items()
        if not scopes or any(module in within[n] for n in named)
        for name, code in codes.items()
        if status(code) in ("survived", "no tests")
    ]
    out += survivors or ["None."]
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mutants", type=Path, default=ROOT / "mutants", help="mutmut's directory")
    ap.add_argument("--commit", required=True, help="the commit mutmut ran at")
    args = ap.parse_args(argv)
    res = results(args.mutants)
    if not res:
        print(f"no mutmut results under {args.mutants}: run `.venv/bin/mutmut run` first", file=sys.stderr)
        return 2
    try:
        marks = pragmas()
    except ValueError as err:
        print(err, file=sys.stderr)
        return 2
    sys.stdout.write(report(res, marks, args.commit))
    return 0


if __name__ == "__main__":
    sys.exit(main())
