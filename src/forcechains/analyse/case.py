"""One case's equilibrium state and analysis settings (``Case``), with the work several
observables share (the chains under each definition, contacts, g(r), order) computed once;
the observables themselves are declared in ``observables``."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import xarray as xr

from .chains import ChainResult, force_chains
from .contacts import contact_number
from .order import order_parameters
from .peters import PetersResult
from .rdf import rdf
from .readings import peters_of


@dataclass(frozen=True)
class Settings:
    """The analysis settings of the chains and rdf steps (config ``analysis``)."""

    min_size: int | None = None
    tie_tol: float | None = None
    edge_mean: str | None = None
    r_max: float | None = None
    dr: float | None = None
    peters_tolerance: float | None = None
    peters_min_length: int | None = None


@dataclass
class Case:
    """One case's equilibrium state and analysis settings, with the work several
    observables share computed once."""

    state: xr.Dataset
    settings: Settings = field(default_factory=Settings)

    @property
    def failed(self) -> bool:
        return bool(self.state.attrs.get("failed", 0))

    def values(self, *names: str) -> list[np.ndarray]:
        return [self.state[n].values for n in names]

    @cached_property
    def chains(self) -> ChainResult:
        s = self.settings
        return force_chains(
            *self.values("id", "sigma_yy", "pair_i", "pair_j", "force"),
            min_size=s.min_size,
            tie_tol=s.tie_tol,
            edge_mean=s.edge_mean,
        )

    @cached_property
    def peters(self) -> PetersResult:
        s = self.settings
        return peters_of(
            self.state, tolerance=s.peters_tolerance, min_length=s.peters_min_length, tie_tol=s.tie_tol
        )

    @cached_property
    def contacts(self) -> tuple[float, float]:
        ids, radius, y, pi, pj, f = self.values("id", "radius", "y", "pair_i", "pair_j", "force")
        return contact_number(ids, radius, y, float(self.state.attrs["y_indenter"]), pi, pj, f)

    @cached_property
    def rdf(self) -> tuple[np.ndarray, np.ndarray]:
        x, y = self.values("x", "y")
        a = self.state.attrs
        return rdf(x, y, a["Lx"], a["y_indenter"], r_max=self.settings.r_max, dr=self.settings.dr)

    @cached_property
    def order(self) -> tuple[float, float]:
        x, y = self.values("x", "y")
        return order_parameters(x, y, self.state.attrs["Lx"], self.state.attrs["y_indenter"])
