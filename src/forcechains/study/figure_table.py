"""Which figures a sweep draws, and from which files: the figure rule's table.

One row per figure (``workflow/rules/common.smk`` builds ``FIGURE_TABLE`` from
:func:`figure_table`): what the rule reads (named inputs), the settings it passes (params),
its report category and labels, and the axes it plots (``axes``). A figure is drawn when
the config's cases (the union of its sweeps' grids) take two values or more on the axes it
plots, whatever the sweeps are called:

- N_F against D_size (fig. 4.1) and g(r) per D_size (fig. 4.2): two D_size or more at
  D_cohesion 0; N_F against D_cohesion and the stress and chain-size distributions: the
  D_size values with two D_cohesion or more;
- N_F against an extra axis (``fig_nf_vs_<name>``): two values or more of it;
- each observable declared with ``figure`` (``observables``) against D_size
  (``fig_<name>_vs_disorder``): two D_size or more at D_cohesion 0;
- the per-case pictures (figs. 2.2-2.4, N_F against order): cohesionless cases at every
  extra axis' default, the first seed.

Only the cases at every extra axis' default count for the paper's figures.

The dataset figures read the dataset at each extra axis' default (``axis_select.at_default``).
"""

from __future__ import annotations

from ..analyse.observables import OBSERVABLES
from ..config import axes as fcaxes
from ..config import layout
from ..model.params import case_name


def nearest(values, target):
    """The value of ``values`` closest to ``target``."""
    return sorted(values, key=lambda v: (abs(v - target), v))[0]


def case_file(D_size: float, D_cohesion: float, seed: int, file: str) -> str:
    """A file of a case at every extra axis' default (the plain case), in ``config.layout``."""
    return layout.case_file("", case_name(D_size, D_cohesion, seed), file)


def _dataset_row(label: str, shows: str, axes: tuple, params: dict, **extra) -> dict:
    return dict(
        label=label,
        shows=shows,
        axes=axes,
        inputs={"dataset": layout.dataset()},
        params=params,
        **extra,
    )


def figure_table(config: dict, cases: list) -> dict[str, dict]:
    """The figures of a validated config whose cases are ``cases`` (``config.variants.cases``;
    a case off an extra axis' default has ``axes``)."""
    seeds = sorted(int(s) for s in config["seeds"])
    plain = [c for c in cases if not c.axes]
    cohesionless = sorted({c.D_size for c in plain if c.D_cohesion == 0.0})
    cohesions: dict[float, set] = {}
    for c in plain:
        cohesions.setdefault(c.D_size, set()).add(c.D_cohesion)
    # an axis is varied where the cases (the union of the sweeps) take two values or more of it
    cohesion_sizes = sorted(d for d, v in cohesions.items() if len(v) > 1)
    table = {
        "fig2_1_contact_law": dict(
            label="Fig. 2.1b",
            shows="the contact law",
            axes=(),
            inputs={},
            params={"delta_cohesion": config["physics"]["delta_cohesion"]},
        )
    }
    table |= dataset_figures(config, cohesionless if len(cohesionless) > 1 else [], cohesion_sizes)
    if cohesionless:
        table |= picture_figures(config, cohesionless, seeds[0])
    table |= distribution_figures(plain, cohesion_sizes, seeds)
    return table


def dataset_figures(
    config: dict, disorder_sizes: list[float], cohesion_sizes: list[float]
) -> dict[str, dict]:
    """The figures drawn from the dataset alone: against D_size (where two D_size or more are
    cohesionless: ``disorder_sizes``), against D_cohesion (the D_size with two or more,
    ``cohesion_sizes``), against each extra axis that takes two values or more."""
    rdf_sizes = [d for d in disorder_sizes if d in (0.0, 0.005, 0.01, 0.05, 0.1, 1.0)] or disorder_sizes
    table = {}
    if disorder_sizes:
        table["fig4_1_nf_vs_disorder"] = _dataset_row("Fig. 4.1", "N_F against D_size", ("D_size",), {})
        table["fig_nf_by_definition"] = _dataset_row(
            "beyond the paper",
            "N_F against D_size under each chain definition",
            ("D_size", "D_cohesion"),
            {},
            category="Force chains",
        )
        table["fig_nf_paper_and_prototype"] = _dataset_row(
            "beyond the paper",
            "N_F against D_size under the paper's reading and the authors' prototype reading",
            ("D_size", "D_cohesion"),
            {},
            category="Force chains",
        )
    if rdf_sizes:
        table["fig4_2_rdf"] = _dataset_row(
            "Fig. 4.2", "g(r) per D_size", ("r", "D_size"), {"D_sizes": rdf_sizes}
        )
    if cohesion_sizes:
        table["fig4_3_nf_vs_cohesion"] = _dataset_row(
            "Fig. 4.3", "N_F against D_cohesion", ("D_cohesion", "D_size"), {"D_sizes": cohesion_sizes}
        )
    for o in OBSERVABLES:
        if o.figure and disorder_sizes:
            table[f"fig_{o.name}_vs_disorder"] = _dataset_row(
                "beyond the paper",
                f"{o.name} against D_size",
                ("D_size", "D_cohesion"),
                {"observable": o.name},
                category="Observables",
            )
    return table | axis_figures(config)


def axis_figures(config: dict) -> dict[str, dict]:
    """N_F against each extra axis (``fcaxes``) whose points take two values or more of it."""
    points = fcaxes.points(config)
    table = {}
    for key in fcaxes.keys(config):
        if len({at[key] for _, at in points}) > 1:
            name = key.split(".")[-1]
            table[f"fig_nf_vs_{name}"] = _dataset_row(
                "beyond the paper",
                f"N_F against {name}",
                (name, "D_size", "D_cohesion"),
                {"axis": name},
                category="Sweep axes",
            )
    return table


def picture_figures(config: dict, cohesionless: list[float], first: int) -> dict[str, dict]:
    """The per-case pictures (figs. 2.2-2.4, the chains under two definitions) of the first
    seed's cohesionless cases nearest D_size 0.1 and 1, and N_F against packing order."""
    pictures = sorted({nearest(cohesionless, 0.1), max(cohesionless)})  # D_size <= 1: max is nearest 1
    network = [case_file(max(cohesionless), 0.0, first, f) for f in ("state.nc", "chains.graphml")]
    return {
        "fig2_2_initial_packings": dict(
            label="Fig. 2.2",
            shows="initial packings",
            axes=("D_size",),
            inputs={
                "data": [case_file(d, 0.0, first, "initial.data") for d in pictures],
                "meta": [case_file(d, 0.0, first, "packing.json") for d in pictures],
            },
            params={"D_sizes": pictures},
        ),
        "fig2_3_stress_maps": dict(
            label="Fig. 2.3",
            shows="stress maps",
            axes=("D_size",),
            inputs={"states": [case_file(d, 0.0, first, "state.nc") for d in pictures]},
            params={"pressure": config["physics"]["pressure"]},
        ),
        "fig2_4_network": dict(
            label="Fig. 2.4",
            shows="force-chain network",
            axes=(),
            inputs={"states": network[:1], "graph": network[1:]},
            params={},
        ),
        "fig_chains_by_definition": dict(
            label="beyond the paper",
            shows="one packing's chains under the paper's and Peters' definitions",
            axes=(),
            category="Force chains",
            inputs={"states": network[:1], "graph": network[1:]},
            params={k: config["analysis"][k] for k in ("peters_tolerance", "peters_min_length", "tie_tol")},
        ),
        "fig_nf_vs_order": _dataset_row(
            "beyond the paper", "N_F against packing order", ("psi6", "D_size"), {}, category="Packing order"
        ),
    }


def distribution_figures(plain: list, cohesion_sizes: list[float], seeds: list[int]) -> dict[str, dict]:
    """The chain-size and stress distributions of every case at the D_size (of those with two
    D_cohesion or more) nearest 0.1 and 1."""
    if not cohesion_sizes:
        return {}
    cdf_sizes = sorted({nearest(cohesion_sizes, 0.1), max(cohesion_sizes)})  # D_size <= 1
    cdf_cases = [c for c in plain if c.D_size in cdf_sizes]
    return {
        "fig_chain_sizes": dict(
            label="beyond the paper",
            shows="chain-size distributions",
            axes=("D_size", "D_cohesion"),
            category="Force chains",
            inputs={"chains": [case_file(c.D_size, c.D_cohesion, c.seed, "chains.json") for c in cdf_cases]},
            params={"title": f"all chains of {len(seeds)} seed(s) pooled per group"},
        ),
        "fig4_4_stress_cdf": dict(
            label="Fig. 4.4",
            shows="stress distributions",
            axes=("D_size", "D_cohesion"),
            inputs={"states": [case_file(c.D_size, c.D_cohesion, c.seed, "state.nc") for c in cdf_cases]},
            params={"n_seeds": len(seeds)},
        ),
    }
