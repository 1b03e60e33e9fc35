"""The report of the cost-growth benchmark (``cost_growth``): the protocols it runs, the
power-law exponents of steps, cost and seconds against the number of discs, the default's
speed-ups and the log-log figure."""

from __future__ import annotations

import math

import numpy as np

#: name -> protocol; the reference also with viscous drag (the same dynamics without random
#: numbers), so that the default's speed-up in seconds is not only a cheaper thermostat
PROTOCOLS: dict[str, str | dict] = {
    "default (fast)": "fast",
    "reference (paper)": "paper",
    "reference, viscous drag": {"preset": "paper", "thermostat": "viscous"},
}
#: the source of the rows the table's main call ran, one case at a time (their seconds are
#: compared); ``--cores-shared`` rows say so and keep steps only
HERE = "cost_growth.py"
SHARED = "cost_growth.py, cores shared"


def exponent(n: list[float], y: list[float]) -> float:
    """Least-squares slope of log y against log n (the power-law exponent)."""
    return float(np.polyfit(np.log(n), np.log(y), 1)[0])


def timed(rows: list[dict]) -> list[dict]:
    """The rows whose seconds are compared: run by the table's main call, seconds known."""
    return [r for r in rows if r["source"] == HERE and math.isfinite(float(r["wall_seconds"]))]


def figure(rows: list[dict]):
    """Steps, steps x particles and seconds against discs, log-log, one line per protocol
    and D_size, the fitted exponent in the legend; seconds of the main call's rows only."""
    import matplotlib

    matplotlib.use("Agg")  # pragma: no mutate: backend
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    keys = [("steps", "LAMMPS steps"), ("cost", "steps x particles"), ("wall_seconds", "seconds (1 core)")]
    for ax, (key, label) in zip(axes, keys, strict=True):
        for proto in PROTOCOLS:
            for D_size, ls in ((0.1, "--"), (1.0, "-")):
                sel = [r for r in rows if r["protocol"] == proto and r["D_size"] == D_size]
                if key == "wall_seconds":
                    sel = timed(sel)
                if len(sel) < 2:
                    continue
                n, y = [r["discs"] for r in sel], [r[key] for r in sel]
                ax.plot(n, y, ls, marker="o", label=f"{proto}, D_size {D_size:g}: n^{exponent(n, y):.2f}")
        ax.set(xscale="log", yscale="log", xlabel="discs", ylabel=label)
        if ax.lines:  # a panel with no fit (fewer than two sizes) has nothing to key
            ax.legend(fontsize=7)
    fig.suptitle("Cost of one compression to equilibrium against the number of discs (seed 1, D_cohesion 0)")
    fig.tight_layout()
    return fig


def summary(rows: list[dict]) -> list[str]:
    """Markdown: where the rows came from, the fitted exponents per protocol and D_size, and
    the default's speed-ups over the reference (Langevin) and over its viscous counterpart at
    each size both ran."""
    return sources(rows) + [""] + exponents(rows) + [""] + speedups(rows)


def sources(rows: list[dict]) -> list[str]:
    """What the rows are and which of them keep steps only."""
    imported = sorted({r["source"] for r in rows if r["source"].startswith("pipeline ")})
    shared = sorted({(r["protocol"], r["D_size"], r["discs"]) for r in rows if r["source"] == SHARED})
    lines = [
        "`cost_growth.csv`, `cost_growth.png` beside this file; the calls that made the committed",
        "table are in the benchmark's docstring. One compression per protocol, D_size and size",
        "(seed 1, D_cohesion 0); seconds on one core. The committed main call's runs shared the",
        "machine's two cores with other work: its seconds compare protocols within one size (run",
        "one after the other), and their exponents carry that load's drift.",
    ]
    if imported:
        lines += [
            "Rows from pipeline runs (the CSV's `source`; the same case, protocol, physics and lattice,",
            "checked; seconds left out of the fits and speed-ups, and unknown where the run resumed",
            "from a checkpoint): " + "; ".join(f"`{s.removeprefix('pipeline ')}`" for s in imported) + ".",
        ]
    if shared:
        lines += [
            "Rows run while other work shared the cores (source `" + SHARED + "`; their seconds are",
            "left out of the fits and speed-ups): "
            + "; ".join(f"{p} at D_size {d:g} and {n} discs" for p, d, n in shared)
            + ".",
        ]
    return lines


def exponents(rows: list[dict]) -> list[str]:
    """The fitted power-law exponents of steps, cost and seconds, per protocol and D_size."""
    lines = [
        "| protocol | D_size | discs | converged | exponent of steps | of steps x particles | of seconds |",
        "|---|---|---|---|---|---|---|",
    ]
    for name in PROTOCOLS:
        for D_size in sorted({r["D_size"] for r in rows}):
            sel = [r for r in rows if r["protocol"] == name and r["D_size"] == D_size]
            if len(sel) < 2:
                continue
            n = [r["discs"] for r in sel]
            fits = [exponent(n, [r[k] for r in sel]) for k in ("steps", "cost")]
            ok = sum(r["converged"] for r in sel)
            fit = " - "
            if len(t := timed(sel)) > 1:
                n_t = [r["discs"] for r in t]
                fit = f" {exponent(n_t, [r['wall_seconds'] for r in t]):.2f} ({min(n_t)}-{max(n_t)}) "
            lines.append(
                f"| {name} | {D_size:g} | {min(n)}-{max(n)} | {ok}/{len(sel)} | "
                + " | ".join(f"{f:.2f}" for f in fits)
                + f" |{fit}|"
            )
    return lines


def _seconds_ratio(base: dict | None, fast: dict) -> str:
    if base is None or len(timed([base, fast])) < 2:
        return "-"
    return f"{base['wall_seconds'] / fast['wall_seconds']:.1f}"


def speedups(rows: list[dict]) -> list[str]:
    """The default's speed-ups over the references at each (D_size, discs) that ran both."""
    lines = [
        "Speed-up of the default over the reference and over the reference with viscous drag",
        "(same case; seconds only where this benchmark ran both side by side). In steps x particles",
        "the viscous reference stands for the Langevin one where only it ran: the two take the same",
        "steps (byte-identical runs, `archive/thermostat_identity.md`), marked *.",
        "",
        "| D_size | discs | steps x particles vs reference | seconds vs reference | seconds vs viscous |",
        "|---|---|---|---|---|",
    ]
    by = {(r["protocol"], r["D_size"], r["discs"]): r for r in rows}
    names = list(PROTOCOLS)
    for (proto, D_size, discs), fast in by.items():
        ref, visc = by.get((names[1], D_size, discs)), by.get((names[2], D_size, discs))
        if proto != names[0] or (ref is None and visc is None):
            continue
        cost = (
            f"{ref['cost'] / fast['cost']:.1f}" if ref is not None else f"{visc['cost'] / fast['cost']:.1f}*"
        )
        lines.append(
            f"| {D_size:g} | {discs} | {cost} | {_seconds_ratio(ref, fast)} | {_seconds_ratio(visc, fast)} |"
        )
    return lines
