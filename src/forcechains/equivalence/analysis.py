"""Whether one job's analysis reproduces a run's per-case files, case by case.

For every case of a config, the run's state.nc, chains.json and rdf.nc (under its results)
against ``steps.analyse`` run now on the same case's dumps into a scratch directory, both
assembled into a dataset and compared variable by variable (``equivalence.dataset``). Made to
check that folding extract, force chains and g(r) into one job (rule analyse) changed no result
of the default run; after a change of the analysis it shows what moved.

    .venv/bin/forcechains same analysis [--configfile config/config.yaml] [--results results]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from ..config import axes
from ..config import variants as fcv
from ..config.build import DEFAULT_CONFIG, case_attrs, load
from ..steps import analyse
from ..study.dataset import assemble, load_case
from . import dataset


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--configfile", type=Path, default=DEFAULT_CONFIG, help="the config the run ran")
    p.add_argument("--results", type=Path, default=Path("results"), help="the run's results directory")


def analyse_again(c: dict, case, d: Path, o: Path) -> dict:
    """``steps.analyse`` of the case whose run files are in ``d``, into ``o``; its record."""
    a = c["analysis"]
    files = [o / n for n in ("state.nc", "chains.json", "chains.graphml", "rdf.nc")]
    dumps = [d / n for n in ("atoms.dump", "pairs.dump", "run.json", "packing.json")]
    analyse(*dumps, *files, case_attrs(axes.case_config(c, case), case), stress_tol=a["stress_tol"],
            min_size=a["min_chain_size"], tie_tol=a["tie_tol"], edge_mean=a["edge_mean"],
            peters_tolerance=a["peters_tolerance"], peters_min_length=a["peters_min_length"],
            r_max=a["rdf_r_max"], dr=a["rdf_dr"])  # fmt: skip
    return load_case(files[0], files[1], files[3])


def main(args: argparse.Namespace) -> int:
    """Compare the run's analysis with this code's; 1 if a result differs."""
    c = load(args.configfile)
    run, now = [], []
    with tempfile.TemporaryDirectory(prefix="same-analysis-") as tmp:
        for case in fcv.cases(c):
            d, o = args.results / "cases" / case.name, Path(tmp) / case.name
            o.mkdir()
            run.append(load_case(d / "state.nc", d / "chains.json", d / "rdf.nc"))
            now.append(analyse_again(c, case, d, o))
        assemble(run).to_netcdf(Path(tmp) / "run.nc")
        assemble(now).to_netcdf(Path(tmp) / "now.nc")
        return dataset.main(argparse.Namespace(before=Path(tmp) / "run.nc", after=Path(tmp) / "now.nc"))
