"""Render the LAMMPS compression input for one case from the Jinja2 template."""

from __future__ import annotations

import math
from pathlib import Path

import jinja2

from ..model.contact import ramps
from ..model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, Packing
from ..model.params import Case, Physics
from ..model.protocol import RELATIVE_DRAG_CUTOFF, Protocol, cohesionless_stage
from .readers import FRONT_TOL

TEMPLATES = Path(__file__).with_name("templates")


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
    ``interactions.lmp.j2`` writes, and what the compaction stage restores."""
    style = "harmonic/cut" if n_terms == 1 else "hybrid/overlay" + " harmonic/cut" * n_terms
    return [f"pair_style      {style}", *(f"pair_coeff      {line}" for line in pair_coeffs)]


def relative_drag_lines(R_A: float, R_B: float, n_terms: int, pair_coeffs: list[str], c: float) -> list[str]:
    """The contact law overlaid with a drag on relative normal velocities: LAMMPS
    ``bpm/spring`` with no spring (k = 0), F_ij = -gamma s(r) (n . v_ij) n with
    s = 1 - (r / r_c)^8 for r < r_c = ``RELATIVE_DRAG_CUTOFF`` (R_i + R_j) per grain pair,
    and gamma such that the drag at contact (r = R_i + R_j) is -c (n . v_ij) n, c in 1/time
    per unit mass (m = 1). No random numbers (``dpd/tstat`` at T = 0 draws one per pair
    and step: docs/benchmarks/compaction_stage.md times both). A pair moving rigidly feels
    none of it: the drag depends on v_ij only."""
    gamma = c / (1.0 - RELATIVE_DRAG_CUTOFF**-8)
    radius = {TYPE_A: R_A, TYPE_B: R_B}
    cut = {
        (i, j): RELATIVE_DRAG_CUTOFF * (radius[i] + radius[j])
        for i, j in ((TYPE_A, TYPE_A), (TYPE_A, TYPE_B), (TYPE_B, TYPE_B))
    }
    law = (
        pair_coeffs
        if n_terms > 1
        else [f"{i} {j} harmonic/cut {rest}" for i, j, rest in (line.split(" ", 2) for line in pair_coeffs)]
    )
    subs = " harmonic/cut" * n_terms
    return [
        f"pair_style      hybrid/overlay{subs} bpm/spring",
        *(f"pair_coeff      {line}" for line in law),
        *(f"pair_coeff      {i} {j} bpm/spring 0.0 {rc!r} {gamma!r}" for (i, j), rc in cut.items()),
    ]


def interaction_context(
    R_A: float,
    R_B: float,
    physics: Physics,
    D_cohesion: float,
    skin: float,
    indenter: str,
    indenter_id: int = 0,
) -> dict:
    """Template variables of ``interactions.lmp.j2`` (pair law, neighbour list, walls).

    ``indenter = "plate"`` adds the plate's walls at the height of atom ``indenter_id``;
    the grain-indenter pair coefficients are then unused (those pairs are excluded)."""
    n_terms, lines = pair_coefficients(R_A, R_B, physics, D_cohesion)
    return dict(
        law=law_lines(n_terms, lines),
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
) -> str:
    """The complete LAMMPS input text for one case; ``restart_file`` resumes from a
    checkpoint, ``checkpoint_pattern`` (``dir/ckpt.*``) writes them every
    ``protocol.checkpoint_every`` steps. ``checks = False`` renders a bare run for
    benchmarks: ``protocol.max_steps`` steps of the same dynamics without the stop and
    blow-up checks, without thermo output and without the final state.
    ``settle_file``: where the unloaded stage (``protocol.settle``) writes its step count
    and whether it settled (JSON). With ``protocol.compaction_damping`` set, the relative-drag
    compaction stage follows the unloaded stage (not in a bare run, nor when resuming: the
    checkpoints are written after it). With ``protocol.approach_damping`` set, the run first
    goes on to the compaction front's arrival, then swaps the damping fix for one of that
    damping time (not in a bare run; a resumed run swaps at its first check if the front had
    arrived), in a cohesionless case (``protocol.cohesionless_stage``). With
    ``protocol.compaction_load`` set, a cohesionless case's load is that factor larger from
    the end of the unloaded stage until the bottom wall carries it (not in a bare run, nor
    when resuming)."""
    dynamics = protocol.max_steps > 0  # 0: the lattice shortcut, one evaluation of its equilibrium
    compaction = None
    if protocol.compaction_damping is not None and dynamics and checks and restart_file is None:
        n_terms, coeffs = pair_coefficients(packing.R_A, packing.R_B, physics, case.D_cohesion)
        compaction = dict(
            drag=relative_drag_lines(packing.R_A, packing.R_B, n_terms, coeffs, protocol.compaction_damping),
            law=law_lines(n_terms, coeffs),
        )
    staged = (
        cohesionless_stage(protocol.compaction_load, case.D_cohesion)
        and dynamics
        and checks
        and restart_file is None
    )
    total_load = physics.pressure * packing.Lx  # P L_x: the indenter's load
    stage_factor = protocol.compaction_load or 1.0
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
            ),
            indenter_mass=packing.indenter_mass,
            case=case,
            data_file=data_file,
            atoms_dump=atoms_dump,
            pairs_dump=pairs_dump,
            summary_file=summary_file,
            load=total_load,
            stage_load=stage_factor * total_load if staged else None,
            n_indenter=packing.n_indenter,
            protocol=protocol,
            column_load=physics.pressure * packing.a,
            # a staged load supplies up to compaction_load times the load's work
            ke_blowup=ke_blowup_bound(packing, physics, case.D_cohesion) * (stage_factor if staged else 1.0),
            restart_file=restart_file,
            checkpoint_pattern=checkpoint_pattern,
            checks=checks,
            settle=protocol.settle and dynamics and restart_file is None,
            settle_file=settle_file,
            use_hold=protocol.hold > 0 and dynamics,
            hold_checks=hold_checks(protocol),
            compaction=compaction,
            approach=cohesionless_stage(protocol.approach_damping, case.D_cohesion) and dynamics and checks,
            staged=staged,
            front_tol=FRONT_TOL,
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
) -> str:
    """Input that evaluates the production interactions on a given configuration:
    ``run 0`` (forces), or ``nve_steps`` of undamped NVE (energy conservation)."""
    return (
        _environment()
        .get_template("probe.lmp.j2")
        .render(
            **interaction_context(R_A, R_B, physics, D_cohesion, skin, indenter, indenter_id),
            data_file=data_file,
            forces_dump=forces_dump,
            timestep=timestep,
            nve_steps=nve_steps,
            velocities=velocities or [],
            thermo_every=thermo_every,
        )
    )
