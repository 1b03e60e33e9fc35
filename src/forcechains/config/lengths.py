"""The analysis lengths against the packings a config sweeps, checked before any job runs.

g(r) (``analyse/rdf.py``) takes its reference grains from the band r_max <= y <= H - r_max,
H the indenter's final height, and needs r_max below half the box width L_x. L_x is known
exactly before the run: sites per row times the lattice spacing 2 R_A. H is not, because
the load compresses the packing. So the check uses a height no packing of the case's grains
can go below, and a rule that then guarantees a reference grain (docs/model.md, "Packing
order"):

- **Least height.** The discs lie between the wall (y = 0) and the indenter (y = H). Reflected
  across both lines and repeated in x, they tile the plane, so their area fraction of the slab
  is at most pi / sqrt(12), the densest packing of discs whose radii differ by a ratio above
  0.742 (Blind 1969; here R_B / R_A >= 0.818). The discs overlap a little under the load; the
  bound shrinks every radius by ``MAX_MEAN_OVERLAP`` (1 %), the small-overlap limit that
  ``validate.check_physics`` enforces on the mean overlap. So H >= (shrunk disc area) /
  (pi / sqrt(12) L_x).
- **A grain in the band.** An equilibrium carries the load from the indenter to the wall
  through touching grains, so every horizontal line between them crosses a disc. The line
  y = H / 2 therefore has a grain centre within R_A of it. That centre lies in the band when
  r_max <= H / 2 - R_A.
"""

from __future__ import annotations

import math

from ..model.params import radii
from .errors import ConfigError

#: The densest packing fraction of discs with radius ratio above 0.742 (Blind 1969).
DENSEST = math.pi / math.sqrt(12.0)
#: Fraction by which the least height shrinks every radius: the small-overlap limit on the
#: mean contact overlap (``validate.MAX_MEAN_OVERLAP``, which this must equal; tested).
SHRINK = 0.01


def box_width(system: dict, D_size: float) -> float:
    """The box width L_x of a case: sites per row times the lattice spacing 2 R_A."""
    return system["sites_per_row"] * 2.0 * max(radii(D_size))


def least_height(system: dict, D_size: float) -> float:
    """The lowest indenter height any packing of a case's grains can reach under the load:
    their area, every radius shrunk by ``SHRINK``, over ``DENSEST`` times the box width."""
    R_A, R_B = radii(D_size)
    n = system["sites_per_row"] * system["rows"]
    n_A = int(round(system["fraction_A"] * n))  # exactly as lattice.assign_types draws them
    area = math.pi * (1.0 - SHRINK) ** 2 * (n_A * R_A**2 + (n - n_A) * R_B**2)
    return area / (DENSEST * box_width(system, D_size))


def largest_rdf_r_max(system: dict, D_size: float) -> float:
    """The largest g(r) range a case's packing is sure to fit in height: half its least
    height less the larger radius (module docstring)."""
    return least_height(system, D_size) / 2.0 - max(radii(D_size))


def _floor(value: float, digits: int = 3) -> float:
    """``value`` rounded down to ``digits`` decimals, so the printed bound itself fits."""
    return math.floor(value * 10**digits) / 10**digits


def rdf_limits(system: dict, D_size: float) -> list[tuple[float, bool, str]]:
    """What g(r) allows at one D_size: (bound, strict, why) for the box width (r_max below
    half of it) and for the least height (r_max at most half of it less R_A)."""
    size = f"D_size {D_size:g} ({system['sites_per_row']} x {system['rows']} discs)"
    width = box_width(system, D_size)
    fits = largest_rdf_r_max(system, D_size)
    return [
        (width / 2.0, True, f"g(r) needs r_max below half the box width; at {size} it is {width:g} wide"),
        (
            _floor(fits),
            False,
            f"g(r) needs a grain at least r_max from the wall and the indenter; at {size} the load may "
            f"compress the packing to a height of {least_height(system, D_size):.3f}, and half that "
            f'less the larger radius is {fits:.4f} (docs/model.md, "Packing order")',
        ),
    ]


def check_lengths(config: dict) -> None:
    """Refuse an ``analysis.rdf_r_max`` that some case of the config's sweeps cannot fit,
    naming the key, the value, the case and the largest value that fits every case."""
    r_max = config["analysis"]["rdf_r_max"]
    sizes = sorted({d for sw in config["sweeps"].values() for d in sw["D_size"]})
    limits = [limit for D in sizes for limit in rdf_limits(config["system"], D)]
    if all(r_max < bound if strict else r_max <= bound for bound, strict, _ in limits):
        return
    bound, strict, why = min(limits, key=lambda b: (b[0], not b[1]))  # pragma: no mutate: tiebreak
    if bound <= 0:  # pragma: no mutate: unreachable
        allowed = "no value: the packing is too thin for g(r)"  # pragma: no mutate: unreachable
    else:
        allowed = (
            f"rdf_r_max below {bound:g}, the tightest bound of every case"
            if strict
            else f"rdf_r_max <= {bound:g}, the largest that fits every case"
        )
    raise ConfigError(f"config key analysis.rdf_r_max = {r_max!r}: {why}; allowed is {allowed}")
