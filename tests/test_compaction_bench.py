"""The pure helper of benchmarks/compaction_stage.py (no LAMMPS): the stage's drag rewritten
as dpd/tstat at T = 0 keeps every other line, the reach of each pair, and is c at contact."""

from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import compaction_stage as cs  # noqa: E402

from forcechains.config.build import physics_of, protocol_of, system_of  # noqa: E402
from forcechains.model.lattice import build_packing  # noqa: E402
from forcechains.model.params import Case  # noqa: E402
from forcechains.simulate.lammps_input import render  # noqa: E402


def test_the_drag_as_dpd_tstat_is_c_at_contact_with_the_same_reach():
    case = Case(1.0, 0.0, 3)
    packing = build_packing(system_of(6, 6), case.D_size, case.seed)
    proto = protocol_of({"preset": "fast", "compaction_damping": 10.0})
    text = render(case, packing, physics_of(), proto, **cs.FILES)
    R = {1: packing.R_A, 2: packing.R_B}
    dpd = cs.as_dpd(text, R, 10.0)
    assert "bpm/spring" not in dpd and dpd.count("dpd/tstat") == 4  # the style and 3 type pairs
    kept = [line for line in text.splitlines() if "bpm/spring" not in line]
    assert [line for line in dpd.splitlines() if "dpd/tstat" not in line] == kept
    for i, j, gamma, rc in re.findall(r"pair_coeff\s+(\d) (\d) dpd/tstat (\S+) (\S+)", dpd):
        assert float(rc) == 1.1 * (R[int(i)] + R[int(j)])
        w = 1 - (R[int(i)] + R[int(j)]) / float(rc)  # dpd's weight at contact
        assert abs(float(gamma) * w**2 - 10.0) < 1e-9
