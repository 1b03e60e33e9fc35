"""A sweep's dataset as a short markdown table along one of its extra axes
(``forcechains.config.axes``): per (D_size, D_cohesion, axis value) the converged seeds, N_F's mean
and seed standard deviation, the chains, the LAMMPS steps and the final indenter height.

    python -m forcechains.study.axis_summary runs/pressure/results/forcechains.nc pressure \\
        --command "snakemake --cores 2 --configfile config/studies/pressure.yaml --directory runs/pressure"
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import xarray as xr

from .axis_select import at_default, extra_dims


def _show(value) -> str:
    """A value of an axis: a number short, a named value as it is."""
    return f"{value:g}" if isinstance(value, (int, float, np.number)) else str(value)


def _stat(values: np.ndarray, fmt: str) -> str:
    v = values[np.isfinite(values)]
    if not v.size:
        return "—"
    return f"{v.mean():{fmt}} ± {v.std(ddof=1):{fmt}}" if v.size > 1 else f"{v.mean():{fmt}}"


def summary(ds: xr.Dataset, axis: str, command: str = "", source: str = "") -> str:
    """The markdown table of ``ds`` along the extra axis ``axis`` (others at their defaults)."""
    if axis not in extra_dims(ds):
        raise ValueError(f"{axis!r} is not an extra axis of the dataset: {extra_dims(ds)}")
    sub = at_default(ds, keep=(axis,))
    coord = ds[axis]
    lines = [
        f"# N_F against {axis} ({coord.attrs['config_key']}, units {coord.attrs['units'] or 'none'})",
        "",
        f"{ds.sizes['seed']} seeds; mean ± standard deviation over the converged seeds; the config's "
        f"own value (the default, plain case directories) is {_show(coord.attrs['default'])}."
        + (f" Other extra axes: {sub.attrs['axes_selected']}." if "axes_selected" in sub.attrs else ""),
    ]
    if command:
        lines += ["", f"Made by `{command}`" + (f" (dataset `{source}`)." if source else ".")]
    lines += [
        "",
        f"| D_size | D_cohesion | {axis} | converged | N_F | n_chains | steps | y_indenter |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for d in sub["D_size"].values:
        for c in sub["D_cohesion"].values:
            for a in sub[axis].values:
                at = sub.sel({"D_size": d, "D_cohesion": c, axis: a})
                ok = (at["converged"] == 1).values
                if not (at["converged"] >= 0).any():
                    continue

                def col(var: str, fmt: str, at=at, ok=ok) -> str:
                    return _stat(np.where(ok, at[var].values.astype(float), np.nan), fmt)

                lines.append(
                    f"| {d:g} | {c:g} | {_show(a)} | {int(ok.sum())}/{int((at['converged'] >= 0).sum())} "
                    f"| {col('N_F', '.3f')} | {col('n_chains', '.1f')} | {col('steps', '.0f')} "
                    f"| {col('y_indenter', '.4f')} |"
                )
    return "\n".join(lines) + "\n"


def parser() -> argparse.ArgumentParser:
    """The command line of ``python -m forcechains.study.axis_summary`` (docs/cli.md lists it)."""
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.axis_summary",
        description=" ".join(__doc__.split("\n\n")[0].split()),
    )
    ap.add_argument("dataset", type=Path, help="a run's dataset (forcechains.nc)")
    ap.add_argument("axis", help="the extra axis' name, as the sweep's key ends")
    ap.add_argument("--command", default="", help="the command that made the dataset (written in the table)")
    return ap


def main(argv: list[str] | None = None) -> None:
    a = parser().parse_args(argv)
    with xr.open_dataset(a.dataset) as ds:
        print(summary(ds.load(), a.axis, a.command, str(a.dataset)), end="")


if __name__ == "__main__":
    main()
