"""Render the LAMMPS compression input for one case from the Jinja2 template."""

from __future__ import annotations

import math
from pathlib import Path

import jinja2

from ..model.contact import distances, ramps
from ..model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, Packing
from ..model.params import Case, Physics
from ..model.protocol import Protocol
from . import pair_plugin

TEMPLATES = Path(__file__).with_name("templates")
#: The file names an input is rendered with where LAMMPS runs in a scratch directory (the
#: runner, the benchmarks, the inputs check): ``render``'s file arguments.
SCRATCH_FILES = dict(
    data_file="in.data", atoms_dump="atoms.dump", pairs_dump="pairs.dump", summary_file="summary.json"
)


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
    )


def pair_coefficients(R_A: float, R_B: float, physics: Physics, D_cohesion: float) -> tuple[int, list[str]]:
    """``pair_coeff`` lines realising the contact law with ``harmonic/cut`` terms.

    Grain pairs get the ramps of ``contact.ramps``; grain-indenter pairs a single
    repulsive ramp with r_rep = R_grain (the indenter particles have radius 0) and no
    cohesion. Returns (number of sub-styles, lines). With one sub-style the lines carry
    no sub-style name (plain ``pair_style harmonic/cut``).
    """
    K_att = D_cohesion * physics.K_rep
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    grain_terms = {
        (i, j): ramps(radius[i], radius[j], physics.K_rep, K_att, physics.cohesive_range(D_cohesion))
        for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B))
    }
    n_terms = max(len(t) for t in grain_terms.values())
    lines: list[str] = []

    def sub(m: int) -> str:
        return f"harmonic/cut {m} " if n_terms > 1 else ""

    for (i, j), terms in grain_terms.items():
        for m, t in enumerate(terms, start=1):
            lines.append(f"{i} {j} {sub(m)}{t.coefficient / 2!r} {t.r0!r}")
    for i in (TYPE_A, TYPE_B):
        lines.append(f"{i} {TYPE_INDENTER} {sub(1)}{physics.K_rep / 2!r} {radius[i]!r}")
    # Indenter-indenter pairs are excluded from the neighbour list; a zero entry is
    # still required so that every type pair has coefficients.
    lines.append(f"{TYPE_INDENTER} {TYPE_INDENTER} {sub(1)}0.0 0.0")
    return n_terms, lines


def law_lines(n_terms: int, pair_coeffs: list[str]) -> list[str]:
    """The contact law as LAMMPS lines (``pair_style`` then its ``pair_coeff`` lines): what
    ``interactions.lmp.j2`` writes."""
    style = "harmonic/cut" if n_terms == 1 else "hybrid/overlay" + " harmonic/cut" * n_terms
    return [f"pair_style      {style}", *(f"pair_coeff      {line}" for line in pair_coeffs)]


def plugin_law_lines(R_A: float, R_B: float, physics: Physics, D_cohesion: float, library: str) -> list[str]:
    """The contact law as the one-pass ``linear/cohesive`` pair style (``pair_plugin``):
    ``plugin load``, ``pair_style``, then ``pair_coeff I J K_rep K_att r_rep r_cut``.

    Grain pairs carry the law of ``contact.force``; grain-indenter pairs repulsion only
    (r_rep = R_grain, K_att = 0); indenter-indenter pairs (excluded from the neighbour list)
    zeros, since every type pair needs coefficients. Without cohesion r_cut = r_rep."""
    K_rep, K_att = physics.K_rep, D_cohesion * physics.K_rep
    delta = physics.cohesive_range(D_cohesion) if K_att else 0.0
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    lines = [f"plugin          load {library}", f"pair_style      {pair_plugin.STYLE}"]
    for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B)):
        r_rep, _, r_cut = distances(radius[i], radius[j], delta)
        lines.append(f"pair_coeff      {i} {j} {K_rep!r} {K_att!r} {r_rep!r} {r_cut!r}")
    for i in (TYPE_A, TYPE_B):
        lines.append(f"pair_coeff      {i} {TYPE_INDENTER} {K_rep!r} 0.0 {radius[i]!r} {radius[i]!r}")
    lines.append(f"pair_coeff      {TYPE_INDENTER} {TYPE_INDENTER} 0.0 0.0 0.0 0.0")
    return lines


def case_library(protocol: Protocol, D_cohesion: float, library: str | None) -> str | None:
    """The plugin a case's input uses: ``library`` where ``pair_plugin.wanted`` (a cohesive
    case under ``protocol.pair_style`` plugin), else None."""
    return library if pair_plugin.wanted(protocol.pair_style, D_cohesion) else None


def pair_style_name(protocol: Protocol, D_cohesion: float, library: str | None) -> str:
    """The pair style a case's input states its law with (the run record's ``lammps_pair_style``)."""
    return pair_plugin.STYLE if case_library(protocol, D_cohesion, library) is not None else "harmonic/cut"


def interaction_law(
    R_A: float, R_B: float, physics: Physics, D_cohesion: float, pair_library: str | None = None
) -> list[str]:
    """The contact law's lines of an input: the plugin's where one is given (``render`` gives
    one to cohesive cases only: ``pair_plugin.wanted``), else the ``harmonic/cut`` terms."""
    if pair_library is not None:
        return plugin_law_lines(R_A, R_B, physics, D_cohesion, str(pair_library))
    return law_lines(*pair_coefficients(R_A, R_B, physics, D_cohesion))


def interaction_context(
    R_A: float,
    R_B: float,
    physics: Physics,
    D_cohesion: float,
    skin: float,
    indenter: str,
    indenter_id: int = 0,
    pair_library: str | None = None,
) -> dict:
    """Template variables of ``interactions.lmp.j2`` (pair law, neighbour list, walls).

    ``indenter = "plate"`` adds the plate's walls at the height of atom ``indenter_id``;
    the grain-indenter pair coefficients are then unused (those pairs are excluded).
    ``pair_library``: the built ``linear/cohesive`` plugin (``pair_plugin.library``), used
    or None, which states the law as ``harmonic/cut`` terms."""
    return dict(
        law=interaction_law(R_A, R_B, physics, D_cohesion, pair_library),
        skin=skin,
        K_rep=physics.K_rep,
        R_A=R_A,
        R_B=R_B,
        indenter=indenter,
        indenter_id=indenter_id,
    )


def ke_blowup_bound(packing: Packing, physics: Physics, D_cohesion: float) -> float:
    """Kinetic energy per particle that no stable run can reach.

    Energy balance: KE <= work of the indenter (load x its initial height) + the
    largest cohesive energy released (at most 3 bonds per grain, each at most
    K_att (r_cut - r_rep)^2 / 4). A factor 10 above that bound means a numerical
    blow-up, not physics.
    """
    load = physics.pressure * packing.Lx
    work = load * packing.y_indenter
    r_rep = 2.0 * max(packing.R_A, packing.R_B)
    delta = physics.cohesive_range(D_cohesion)
    cohesive = 3 * packing.n_grains * D_cohesion * physics.K_rep * (delta * r_rep) ** 2 / 4
    return 10.0 * (work + cohesive) / packing.x.size


def render(
    case: Case,
    packing: Packing,
    physics: Physics,
    protocol: Protocol,
    *,
    data_file: str,
    atoms_dump: str,
    pairs_dump: str,
    summary_file: str,
    restart_file: str | None = None,
    checkpoint_pattern: str | None = None,
    checks: bool = True,
    settle_file: str = "settle.json",
    pair_library: str | None = None,
) -> str:
    """The complete LAMMPS input text for one case; ``restart_file`` resumes from a
    checkpoint, ``checkpoint_pattern`` (``dir/ckpt.*``) writes them every
    ``protocol.checkpoint_every`` steps. ``checks = False`` renders a bare run for
    benchmarks: ``protocol.max_steps`` steps of the same dynamics without the stop and
    blow-up checks, without thermo output and without the final state.
    ``settle_file``: where the unloaded stage (``protocol.settle``) writes its step count
    and whether it settled (JSON). ``pair_library``: the ``linear/cohesive`` plugin
    (``interaction_context``)."""
    dynamics = protocol.max_steps > 0  # 0: the lattice shortcut, one evaluation of its equilibrium
    total_load = physics.pressure * packing.Lx  # P L_x: the indenter's load
    return (
        _environment()
        .get_template("compress.lmp.j2")
        .render(
            **interaction_context(
                packing.R_A,
                packing.R_B,
                physics,
                case.D_cohesion,
                protocol.skin,
                indenter=packing.indenter,
                indenter_id=packing.n_grains + 1,
                pair_library=case_library(protocol, case.D_cohesion, pair_library),
            ),
            indenter_mass=packing.indenter_mass,
            case=case,
            data_file=data_file,
            atoms_dump=atoms_dump,
            pairs_dump=pairs_dump,
            summary_file=summary_file,
            load=total_load,
            n_indenter=packing.n_indenter,
            protocol=protocol,
            column_load=physics.pressure * packing.a,
            ke_blowup=ke_blowup_bound(packing, physics, case.D_cohesion),
            restart_file=restart_file,
            checkpoint_pattern=checkpoint_pattern,
            checks=checks,
            settle=protocol.settle and dynamics and restart_file is None,
            settle_file=settle_file,
            use_hold=protocol.hold > 0 and dynamics,
            hold_checks=hold_checks(protocol),
        )
    )


def hold_checks(protocol: Protocol) -> int:
    """Consecutive checks at which a stop criterion must hold: enough that the first and the
    last are ``protocol.hold`` damping times apart (1 for hold 0: the first check decides)."""
    span = protocol.hold * protocol.damping / (protocol.check_every * protocol.timestep)
    return math.ceil(span - 1e-9) + 1 if protocol.hold > 0 else 1


def render_probe(
    R_A: float,
    R_B: float,
    physics: Physics,
    D_cohesion: float,
    *,
    data_file: str,
    forces_dump: str,
    timestep: float,
    nve_steps: int = 0,
    velocities: list[str] | None = None,
    thermo_every: int,
    skin: float,
    indenter: str,
    indenter_id: int = 0,
    pair_library: str | None = None,
) -> str:
    """Input that evaluates the production interactions on a given configuration:
    ``run 0`` (forces), or ``nve_steps`` of undamped NVE (energy conservation)."""
    return (
        _environment()
        .get_template("probe.lmp.j2")
        .render(
            **interaction_context(R_A, R_B, physics, D_cohesion, skin, indenter, indenter_id, pair_library),
            data_file=data_file,
            forces_dump=forces_dump,
            timestep=timestep,
            nve_steps=nve_steps,
            velocities=velocities or [],
            thermo_every=thermo_every,
        )
    )
