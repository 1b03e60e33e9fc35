"""Parameters of one case, and the derived geometry (docs/model.md, "Particles and packing").

Units are the paper's reduced units: length d̂ = 1, mass m = 1 per particle, force
in units of the stiffness K_rep times length. Pressure is force per unit length (2D).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Largest D_cohesion the paper accepts; values above 1 are called unrealistic.
D_COHESION_MAX = 1.0


@dataclass(frozen=True)
class Case:
    """One point of a sweep: size disorder, cohesion factor and seed."""

    D_size: float
    D_cohesion: float
    seed: int

    def __post_init__(self) -> None:
        check_range("D_size", self.D_size, 0.0, 1.0)
        check_range("D_cohesion", self.D_cohesion, 0.0, D_COHESION_MAX)
        if int(self.seed) != self.seed or self.seed < 0:
            raise ValueError(f"seed = {self.seed!r}: allowed are integers >= 0")

    @property
    def name(self) -> str:
        """Directory name of the case under ``results/cases/``."""
        return case_name(self.D_size, self.D_cohesion, self.seed)


def fmt(value: float) -> str:
    """Shortest float text that round-trips (used in case names)."""
    return repr(float(value))


def case_name(D_size: float, D_cohesion: float, seed: int) -> str:
    """Name of a case directory, e.g. ``Dsize0.1_Dcoh0.0_seed1``."""
    return f"Dsize{fmt(D_size)}_Dcoh{fmt(D_cohesion)}_seed{int(seed)}"


def check_range(key: str, value: float, lo: float, hi: float) -> None:
    """Raise ``ValueError`` naming key, value and the allowed range."""
    if not (isinstance(value, (int, float)) and math.isfinite(value) and lo <= value <= hi):
        raise ValueError(f"{key} = {value!r}: allowed is a number in [{lo}, {hi}]")


def radii(D_size: float) -> tuple[float, float]:
    """Radii (R_A, R_B) of the two classes, paper eq. (2.2) with d̂ = 1."""
    check_range("D_size", D_size, 0.0, 1.0)
    return 0.5 * (1.0 + 0.1 * D_size), 0.5 * (1.0 - 0.1 * D_size)


@dataclass(frozen=True)
class Physics:
    """Material and loading constants (docs/model.md, "Units and constants"). No defaults
    here: the schema holds them (workflow/schemas/config.schema.yaml), ``build.physics``
    makes this from a validated config.

    K_rep: repulsive stiffness (force per length). pressure: indenter load per unit
    width (force per length), applied downwards. delta_cohesion: cohesive range as a
    fraction of r_rep; ``None`` for a cohesionless case, whose law it does not enter.
    """

    K_rep: float
    pressure: float
    delta_cohesion: float | None

    def cohesive_range(self, D_cohesion: float) -> float:
        """delta_cohesion where the case has cohesion, else 0 (then it enters nothing)."""
        if D_cohesion == 0.0:
            return 0.0
        if self.delta_cohesion is None:
            raise ValueError(f"physics.delta_cohesion is None but D_cohesion = {D_cohesion!r} > 0")
        return self.delta_cohesion


#: Indenter models: the flat frictionless plate (default, docs/model.md) and the row of point
#: particles (kept for comparison).
INDENTERS = ("plate", "points")
#: Initial arrangements: the paper's lattice, or random positions (the amorphous reference).
STARTS = ("lattice", "amorphous")


@dataclass(frozen=True)
class System:
    """Lattice size and composition (100 x 100 in the paper), and the indenter (defaults in
    the schema; ``build.system`` makes this from a validated config).

    indenter: ``plate`` (a flat, frictionless, rigid plate with one degree of freedom, its
    height; mass = sites_per_row, about one per column) or ``points`` (a rigid row of point
    particles at ``indenter_spacing``, unit mass each, pinned in x: a corrugated wall).
    start: ``lattice`` (the paper's hex lattice) or ``amorphous`` (the same grains at random
    non-overlapping positions: the disorder reference of the order claim; ``lattice.py``).
    """

    sites_per_row: int
    rows: int
    fraction_A: float
    indenter_spacing: float
    indenter: str
    start: str

    def __post_init__(self) -> None:
        if self.indenter not in INDENTERS:
            raise ValueError(f"system.indenter = {self.indenter!r}: allowed are {list(INDENTERS)}")
        if self.start not in STARTS:
            raise ValueError(f"system.start = {self.start!r}: allowed are {list(STARTS)}")

    @property
    def n_grains(self) -> int:
        return self.sites_per_row * self.rows
