"""Does one job's analysis reproduce a run's per-case files? For every case of a config, the
run's state.nc, chains.json and rdf.nc (under results/) against ``steps.analyse`` run now on
the same case's dumps into a scratch directory, both assembled into a dataset and compared
variable by variable (``study.same_dataset``). Made to check that folding extract, force
chains and g(r) into one job (rule analyse) changed no result of the default run.

    .venv/bin/python benchmarks/same_analysis.py [--configfile config/config.yaml] [--results results]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from forcechains.config import axes
from forcechains.config import variants as fcv
from forcechains.config.build import DEFAULT_CONFIG, case_attrs, load
from forcechains.steps import analyse
from forcechains.study.dataset import assemble, load_case
from forcechains.study.same_dataset import main as compare


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configfile", default=str(DEFAULT_CONFIG))
    ap.add_argument("--results", type=Path, default=Path("results"))
    args = ap.parse_args()
    c = load(args.configfile)
    a = c["analysis"]
    run, now = [], []
    with tempfile.TemporaryDirectory(prefix="same-analysis-") as tmp:
        for case in fcv.cases(c):
            d, o = args.results / "cases" / case.name, Path(tmp) / case.name
            o.mkdir()
            run.append(load_case(d / "state.nc", d / "chains.json", d / "rdf.nc"))
            files = [o / n for n in ("state.nc", "chains.json", "chains.graphml", "rdf.nc")]
            dumps = [d / n for n in ("atoms.dump", "pairs.dump", "run.json", "packing.json")]
            analyse(*dumps, *files, case_attrs(axes.case_config(c, case), case), stress_tol=a["stress_tol"],
                    min_size=a["min_chain_size"], tie_tol=a["tie_tol"], edge_mean=a["edge_mean"],
                    peters_tolerance=a["peters_tolerance"], peters_min_length=a["peters_min_length"],
                    r_max=a["rdf_r_max"], dr=a["rdf_dr"])  # fmt: skip
            now.append(load_case(files[0], files[1], files[3]))
        assemble(run).to_netcdf(Path(tmp) / "run.nc")
        assemble(now).to_netcdf(Path(tmp) / "now.nc")
        raise SystemExit(compare([str(Path(tmp) / "run.nc"), str(Path(tmp) / "now.nc")]))


if __name__ == "__main__":
    main()
