"""The ``forcechains`` command. ``forcechains chains``: the force chains of any packing from
its LAMMPS dumps (``analyse.dumps``), under the paper's definition, the authors' prototype or
Peters et al. (2005), with the same code and defaults as the pipeline. ``forcechains same
inputs|analysis|dataset|identity|states``: whether a change of code keeps what a run made
(``equivalence``; exit status 1 where something differs).

Bad input gets one line on stderr and exit status 2; no output file is written unless every
one of them could be made.
"""

from __future__ import annotations

import argparse
import importlib
import io
import json
import sys
from pathlib import Path

from .analyse.chains import EDGE_MEANS
from .analyse.dumps import ATOM_OPTIONS, PAIR_OPTIONS, STRESS_KINDS, packing_from_dumps
from .analyse.readings import DEFINITIONS, MODEL, chains_under
from .infra.atomic import replacing

EXIT_BAD_INPUT = 2
#: The chains' parameters: option -> (its key in the config's ``analysis``, type, help).
PARAMETERS = {
    "min_size": ("min_chain_size", int, "paper: smallest component kept as a chain"),
    "edge_mean": ("edge_mean", str, "paper: the edge criterion"),
    "tie_tol": ("tie_tol", float, "relative margin by which a value must exceed its mean"),
    "tolerance": ("peters_tolerance", float, "peters: largest angle (degrees) of principal axis to branch"),
    "min_length": ("peters_min_length", int, "peters: fewest grains in a chain"),
}


def _defaults() -> dict:
    from .config.build import default_config

    return default_config()["analysis"]


def parser() -> argparse.ArgumentParser:
    """The command line of ``forcechains`` and its ``chains`` subcommand."""
    a = _defaults()
    top = argparse.ArgumentParser(prog="forcechains", description=" ".join(__doc__.split("\n\n")[0].split()))
    sub = top.add_subparsers(dest="command", required=True)
    p = sub.add_parser(
        "chains",
        help="force chains of a packing from its LAMMPS dumps",
        description="Force chains of one packing from a per-atom dump and a local dump of pairs "
        "(compute pair/local). Writes N_F, the chains and every parameter as JSON (to stdout "
        "without --json), the network as GraphML, a picture as PNG.",
    )
    p.add_argument("--atoms", type=Path, required=True, help="per-atom dump (ITEM: ATOMS names the columns)")
    p.add_argument("--pairs", type=Path, required=True, help="local dump of the interacting pairs")
    p.add_argument(
        "--definition", choices=list(DEFINITIONS), default="paper", help="which chains (default: paper)"
    )
    cols = p.add_argument_group("columns", "column names in the dumps (defaults: the pipeline's own)")
    for option, default in {**ATOM_OPTIONS, **PAIR_OPTIONS}.items():
        cols.add_argument(
            "--" + option.replace("_", "-"),
            dest=option,
            default=default,
            metavar="NAME",
            help=f"(default: {default})",
        )
    p.add_argument(
        "--exclude-types",
        type=int,
        nargs="*",
        default=[],
        metavar="TYPE",
        help="atom types that are not grains, e.g. walls or an indenter (the pipeline's: 3)",
    )
    p.add_argument(
        "--stress",
        choices=STRESS_KINDS,
        default="virial",
        help="the stress columns hold the per-atom virial of compute stress/atom (stress x area, "
        "divided by pi R^2; default) or stresses",
    )
    params = p.add_argument_group("parameters", "the chains' parameters (defaults: the config schema's)")
    for option, (key, kind, text) in PARAMETERS.items():
        extra = {"choices": list(EDGE_MEANS)} if option == "edge_mean" else {"type": kind}
        params.add_argument(
            "--" + option.replace("_", "-"),
            dest=option,
            default=None,
            help=f"{text} (default: {a[key]!r})",
            **extra,
        )
    p.add_argument("--json", type=Path, help="write the result here instead of stdout")
    p.add_argument("--graphml", type=Path, help="write the chains' network here")
    p.add_argument("--png", type=Path, help="draw the packing with its chains here")
    add_same(sub)
    return top


#: The checks of ``forcechains same``, each a module of ``equivalence`` with ``add_arguments``
#: and ``main(args) -> exit status``.
SAME = ("inputs", "analysis", "dataset", "identity", "states")


def add_same(sub) -> None:
    """The ``same`` subcommand: one check per module of ``equivalence``."""
    p = sub.add_parser(
        "same",
        help="whether a change of code keeps what a run made",
        description="Whether a change of code keeps what a run made: its LAMMPS inputs, its "
        "analysis, its dataset. Exit status 0 when all is the same, 1 when something differs.",
    )
    checks = p.add_subparsers(dest="check", required=True)
    for name in SAME:
        module = importlib.import_module(f".equivalence.{name}", __package__)
        q = checks.add_parser(
            name,
            help=module.__doc__.splitlines()[0],
            description=module.__doc__,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        module.add_arguments(q)


def reading_of(args: argparse.Namespace) -> dict:
    """The reading of ``args.definition`` with the command's parameters (``readings``)."""
    reading = MODEL | DEFINITIONS[args.definition]
    if args.definition == "paper":
        reading = reading | {"edge_mean": args.edge_mean}
    if args.definition == "peters":
        reading = reading | {"tolerance": args.tolerance}
    return reading


def parameters(args: argparse.Namespace, reading: dict) -> dict:
    """Every parameter the chains of ``args.definition`` used, by name."""
    if args.definition == "peters":
        return {"tolerance": reading["tolerance"], "min_length": args.min_length, "tie_tol": args.tie_tol}
    min_size = args.min_size if reading["min_size"] is None else reading["min_size"]
    return {
        "node_threshold": reading["node_threshold"],
        "edge_mean": reading["edge_mean"],
        "min_size": min_size,
        "tie_tol": args.tie_tol,
        "pair_rows": reading["pair_rows"],
    }


def with_defaults(args: argparse.Namespace) -> argparse.Namespace:
    """``args`` with every parameter not given taken from the config schema, all validated by
    it (a bad value raises ValueError naming the option, the value and what is allowed)."""
    from .config.build import default_config
    from .config.errors import ConfigError

    given = {key: getattr(args, option) for option, (key, _, _) in PARAMETERS.items()}
    try:
        analysis = default_config(analysis={k: v for k, v in given.items() if v is not None})["analysis"]
    except ConfigError as err:
        text = str(err)
        for option, (key, _, _) in PARAMETERS.items():
            text = text.replace(f"config key analysis.{key} =", "--" + option.replace("_", "-") + " =")
        raise ValueError(text) from err
    for option, (key, _, _) in PARAMETERS.items():
        setattr(args, option, analysis[key])
    return args


def run(args: argparse.Namespace) -> dict[Path | None, bytes]:
    """The outputs of ``forcechains chains`` by path (None: stdout), made in memory."""
    args = with_defaults(args)
    columns = {k: getattr(args, k) for k in {**ATOM_OPTIONS, **PAIR_OPTIONS}}
    state = packing_from_dumps(
        args.atoms, args.pairs, columns=columns, exclude_types=tuple(args.exclude_types), stress=args.stress
    )
    reading = reading_of(args)
    res = chains_under(
        state, reading, min_size=args.min_size, tie_tol=args.tie_tol, min_length=args.min_length
    )
    summary = {
        "definition": args.definition,
        "parameters": parameters(args, reading),
        "N_F": res.N_F,
        "n_grains": int(state.sizes["particle"]),
        "n_pairs": int(state.sizes["pair"]),
        "n_chains": res.n_chains,
        "chain_sizes": res.chain_sizes,
        "grains_in_chains": int(res.graph.number_of_nodes()),
        "Lx": state.attrs["Lx"] if state.attrs["periodic_x"] else None,
        "timestep": state.attrs["timestep"],
        "atoms": str(args.atoms),
        "pairs": str(args.pairs),
        "columns": columns,
        "exclude_types": list(args.exclude_types),
        "stress": args.stress,
    }
    if args.definition == "peters":
        summary["orientations_deg"] = res.orientations
    outputs: dict[Path | None, bytes] = {args.json: (json.dumps(summary, indent=1) + "\n").encode()}
    if args.graphml:
        outputs[args.graphml] = _graphml(state, res.graph)
    if args.png:
        outputs[args.png] = _png(
            state, res.graph, f"{args.definition}: N_F = {res.N_F:.4f}, {res.n_chains} chains"
        )
    return outputs


def _graphml(state, graph) -> bytes:
    import networkx as nx

    g = graph.copy()
    xy = dict(
        zip(state["id"].values.tolist(), zip(state["x"].values, state["y"].values, strict=True), strict=True)
    )
    for n in g.nodes:
        g.nodes[n]["x"], g.nodes[n]["y"] = (float(v) for v in xy[n])
    return "\n".join(nx.generate_graphml(g)).encode()


def _png(state, graph, title: str) -> bytes:
    from .study.chain_maps import chains_picture

    buf = io.BytesIO()
    fig = chains_picture(state, graph, title)
    fig.savefig(buf, format="png", dpi=150, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)
    return buf.getvalue()


def write(outputs: dict[Path | None, bytes]) -> None:
    """Every output to its path (atomically), stdout for None."""
    for path, data in outputs.items():
        if path is None:
            sys.stdout.write(data.decode())
            continue
        with replacing(path) as tmp:
            tmp.write_bytes(data)


def bad_input(command: str, err: Exception) -> int:
    """One line on stderr naming the command and the error; the exit status of bad input."""
    message = str(err).splitlines()[0] if str(err) else type(err).__name__
    print(f"forcechains {command}: error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.command == "same":
        try:
            return importlib.import_module(f".equivalence.{args.check}", __package__).main(args)
        except (ValueError, KeyError, OSError) as err:
            return bad_input(f"same {args.check}", err)
    try:
        outputs = run(args)
    except (ValueError, KeyError, OSError) as err:  # ReadError is a ValueError
        return bad_input(args.command, err)
    write(outputs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
