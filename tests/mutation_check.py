"""Mutation check: deliberate bugs, one at a time, in a copy of the repository; the test
suite (without the Snakemake pipeline tests) must fail on each. Writes docs/mutations.md:
which tests catch which bug.

    .venv/bin/python tests/mutation_check.py            # every mutation (~2 min each)
    .venv/bin/python tests/mutation_check.py --list     # what they are
    .venv/bin/python tests/mutation_check.py --fast     # kernel mutants only (< 2 min, CI)

A mutation that no test can catch because it does not change what the code computes (an
equivalent mutant) is reported as such, with the reason, not counted as caught.

Kernel mutants (``kernel=True``) are bugs in the Python analysis (chains, stress, state, the
matrix, rdf, order, shortcut, the contact law, the run record) that tests without LAMMPS
catch; each names those test files (``kernel_tests``). ``--fast`` applies each kernel mutant
in turn to one copy of the code and runs only its kernel test files (``-m "not lammps"``), after
checking that they pass unmutated; it writes nothing and exits non-zero if a non-equivalent
kernel mutant survives.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "mutations.md"


@dataclass(frozen=True)
class Mutation:
    name: str
    file: str  # relative to the repository
    old: str
    new: str
    #: why no test can catch it, if it changes nothing the code computes
    equivalent: str = ""
    #: how many times ``old`` occurs (each one is mutated)
    count: int = 1
    #: a bug in the Python analysis that tests without LAMMPS catch (the ``--fast`` subset)
    kernel: bool = False
    #: those tests: files (or pytest node ids) under tests/, run by ``--fast``
    kernel_tests: tuple[str, ...] = ()
    #: tests the full check runs first (a kernel mutant's are its kernel tests): if one fails
    #: the mutant is caught and the rest of the suite is not run for it
    first: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.kernel != bool(self.kernel_tests):
            raise ValueError(f"{self.name}: a kernel mutant names its kernel tests, and only it does")


CHAINS = "src/forcechains/analyse/chains.py"
STRESS = "src/forcechains/analyse/stress.py"
STATE = "src/forcechains/analyse/state.py"
EQUILIBRIUM = "src/forcechains/analyse/equilibrium.py"
MATRIX = "src/forcechains/study/matrix.py"
READINGS = "src/forcechains/analyse/readings.py"
#: The schema: the one source of the defaults (tests/test_defaults.py)
SCHEMA = "workflow/schemas/config.schema.yaml"
COMPRESS = "src/forcechains/simulate/templates/compress.lmp.j2"
T_CHAINS, T_CLAUSES, T_MATRIX = "tests/test_chains.py", "tests/test_clauses.py", "tests/test_matrix.py"
T_STATE, T_READERS = "tests/test_state.py", "tests/test_readers.py"
#: test_rdf.py's node ids (its random-gas test alone takes 8 s)
T_HEX = "tests/test_rdf.py::test_hex_peaks_and_large_r_limit"
T_BAND = "tests/test_rdf.py::test_the_density_is_that_of_the_reference_band"
T_PSI6 = "tests/test_rdf.py::test_hexatic_order_limits"
T_PSI6_ONE = "tests/test_rdf.py::test_psi6_of_one_grain_by_hand"


def kernel(name: str, file: str, old: str, new: str, *tests: str, **kw) -> Mutation:
    """A kernel mutant: caught by ``tests`` without LAMMPS."""
    return Mutation(name, file, old, new, kernel=True, kernel_tests=tests, **kw)


MUTATIONS = [
    kernel(
        "the law's middle breakpoint at 0.5 r_cut (instead of (r_rep + r_cut) / 2)",
        "src/forcechains/model/contact.py",
        "return r_rep, 0.5 * (r_rep + r_cut), r_cut",
        "return r_rep, 0.5 * r_cut, r_cut",
        "tests/test_contact.py",
    ),
    Mutation(
        "the bottom wall's stiffness halved",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "wall/harmonic ylo 0.0 {{ K_rep / 2 }}",
        "wall/harmonic ylo 0.0 {{ K_rep / 4 }}",
        count=4,  # the walls of both grain classes, under either indenter
        first=("tests/test_engine.py",),
    ),
    # ---- force chains: every clause (tests/test_clauses.py)
    kernel(
        "chains of 3 grains kept (minimum size 3 instead of 4)",
        CHAINS,
        "if len(comp) < min_size:",
        "if len(comp) < min_size - 1:",
        T_CHAINS,
        T_CLAUSES,
    ),
    kernel(
        "chains of 4 grains removed (minimum size 5: <= instead of <)",
        CHAINS,
        "if len(comp) < min_size:",
        "if len(comp) <= min_size:",
        T_CLAUSES,
    ),
    kernel(
        "the default minimum chain size 5",
        SCHEMA,
        "min_chain_size: {type: integer, minimum: 1, default: 4,",
        "min_chain_size: {type: integer, minimum: 1, default: 5,",
        T_CLAUSES,
    ),
    kernel(
        "the normalized stress without its mean (s = sigma_yy)",
        CHAINS,
        "    return sigma_yy / mean\n",
        "    return sigma_yy\n",
        T_CHAINS,
    ),
    kernel(
        "the normalized stress by minus the mean's magnitude (right only if compression is negative)",
        CHAINS,
        "    mean = sigma_yy.mean()\n",
        "    mean = -abs(sigma_yy.mean())\n",
        T_CHAINS,
    ),
    kernel(
        "the node threshold loosened to s > 0.9",
        CHAINS,
        "return exceeds(s, 1.0, tie_tol)",
        "return exceeds(s, 0.9, tie_tol)",
        T_CLAUSES,
    ),
    kernel(
        "'exceeds' not strict (>= instead of >): nodes and edges at their mean pass",
        CHAINS,
        "return np.asarray(values) > threshold + tie_tol * abs(threshold)",
        "return np.asarray(values) >= threshold + tie_tol * abs(threshold)",
        T_CLAUSES,
    ),
    kernel(
        "the tie margin dropped from 'exceeds' (nodes and edges)",
        CHAINS,
        "return np.asarray(values) > threshold + tie_tol * abs(threshold)",
        "return np.asarray(values) > threshold",
        T_CLAUSES,
        T_CHAINS,
    ),
    kernel(
        "the tie margin dropped from the node threshold",
        CHAINS,
        "return exceeds(s, 1.0, tie_tol)",
        "return exceeds(s, 1.0, 0.0)",
        T_CLAUSES,
    ),
    kernel(
        "the tie margin dropped from the edge threshold",
        CHAINS,
        "strong = exceeds(weight, mean, tie_tol)",
        "strong = exceeds(weight, mean, 0.0)",
        T_CLAUSES,
    ),
    kernel(
        "the default tie margin 0",
        SCHEMA,
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-3,",
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 0.0,",
        T_CLAUSES,
        T_CHAINS,
    ),
    kernel(
        "the default tie margin loosened to 1e-2",
        SCHEMA,
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-3,",
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-2,",
        T_CLAUSES,
    ),
    kernel(
        "zero-force pairs in the population of the edge mean (the filter dropped)",
        CHAINS,
        "    keep = nonzero_pairs(force)\n",
        "    keep = np.ones(np.shape(force), bool)\n",
        T_CHAINS,
        T_CLAUSES,
    ),
    kernel(
        "round-off forces (1e-13) counted as nonzero (ZERO_FORCE = 0)",
        CHAINS,
        "ZERO_FORCE = 1e-9\n",
        "ZERO_FORCE = 0.0\n",
        T_CLAUSES,
    ),
    kernel(
        "the edge mean over node-node pairs only",
        CHAINS,
        "    weight, mean = edge_threshold(force, edge_mean)\n",
        "    weight = edge_threshold(force, edge_mean)[0]\n"
        "    among = np.isin(pair_i, list(g0)) & np.isin(pair_j, list(g0))\n"
        "    mean = edge_threshold(force[among], edge_mean)[1]\n",
        T_CLAUSES,
    ),
    kernel(
        "edges with one node end (or instead of and)",
        CHAINS,
        "if int(i) in g0 and int(j) in g0:",
        "if int(i) in g0 or int(j) in g0:",
        T_CLAUSES,
        T_MATRIX,
    ),
    kernel(
        "every pair of two nodes an edge (no force threshold: nodes by s only)",
        CHAINS,
        "strong = exceeds(weight, mean, tie_tol)",
        "strong = np.ones(weight.shape, bool)",
        T_CLAUSES,
    ),
    kernel(
        "the magnitude reading on the signed force (weight F, not |F|)",
        CHAINS,
        '    weight = np.abs(force) if edge_mean == "magnitude" else force\n',
        "    weight = force\n",
        T_CLAUSES,
        T_CHAINS,
    ),
    # ---- the per-grain stress (tests/test_clauses.py on a hand-built column, tests/test_state.py
    # on the fixture's equilibrium)
    kernel(
        "the bottom wall's contact dropped from sigma",
        STRESS,
        '    S["yy"] -= F_wall * y\n',
        "",
        T_CLAUSES,
        T_STATE,
    ),
    kernel(
        "the bottom wall's contact counted half in sigma",
        STRESS,
        'S["yy"] -= F_wall * y',
        'S["yy"] -= 0.5 * F_wall * y',
        T_CLAUSES,
        T_STATE,
    ),
    kernel(
        "the plate's contact dropped from sigma",
        STRESS,
        '        S["yy"] -= F_plate * gap\n',
        "",
        T_CLAUSES,
        T_STATE,
    ),
    kernel(
        "the plate's contact counted half in sigma (as LAMMPS gives a pair)",
        STRESS,
        'S["yy"] -= F_plate * gap',
        'S["yy"] -= 0.5 * F_plate * gap',
        T_CLAUSES,
        T_STATE,
    ),
    kernel(
        "the wall pulls as well as pushes in sigma (K_rep (R - y) unclipped)",
        STRESS,
        "F_wall = np.where(grain, K_rep * np.clip(R - y, 0.0, None), 0.0)",
        "F_wall = np.where(grain, K_rep * (R - y), 0.0)",
        T_CLAUSES,
    ),
    kernel(
        "a pair's virial to its first grain only (not half each)",
        STRESS,
        "        np.add.at(S[k], j, -w)\n",
        "",
        T_CLAUSES,
        T_STATE,
    ),
    kernel(
        "the pair's branch vector without the minimum image in x",
        STRESS,
        "    dx = minimum_image(x[i] - x[j], Lx)\n    dy = y[i] - y[j]\n    r = np.hypot(dx, dy)\n",
        "    dx = x[i] - x[j]\n    dy = y[i] - y[j]\n    r = np.hypot(dx, dy)\n",
        T_CLAUSES,
    ),
    kernel(
        "the stress balance without the plate's height (sum S_yy / L_x against P)",
        STRESS,
        "return abs(S_yy_total / (Lx * height) + pressure) / pressure",
        "return abs(S_yy_total / Lx + pressure) / pressure",
        T_CLAUSES,
        T_STATE,
    ),
    # ---- the state (tests/test_state.py on the fixture)
    kernel(
        "the state's stress recomputed without the plate (a plate state read as a point row)",
        EQUILIBRIUM,
        '    plate_y = y_ind if run.indenter == "plate" else None\n',
        "    plate_y = None\n",
        T_STATE,
    ),
    kernel(
        "sigma = S / (pi R), not S / (pi R^2)",
        STATE,
        'area = np.pi * grains["radius"].to_numpy() ** 2',
        'area = np.pi * grains["radius"].to_numpy()',
        T_STATE,
    ),
    kernel(
        "sigma_yy taken from S_xx",
        STATE,
        '"sigma_yy": ("particle", grains["S_yy"].to_numpy() / area),',
        '"sigma_yy": ("particle", grains["S_xx"].to_numpy() / area),',
        T_STATE,
    ),
    kernel(
        "a state whose stress does not balance the load accepted as converged",
        EQUILIBRIUM,
        '        and checks["stress_balance_residual"] < stress_tol\n',
        "",
        T_STATE,
    ),
    kernel(
        "a state whose stress differs from the recomputed one accepted as converged",
        EQUILIBRIUM,
        '        and checks["stress_recompute_residual"] < RECOMPUTE_TOL\n',
        "",
        T_STATE,
    ),
    kernel(
        "the state's recompute residual averaged over atoms (not the worst grain)",
        EQUILIBRIUM,
        "    recompute = max(float(np.abs(S[k] - atoms[c]).max()) for k, c in components) / scale\n",
        "    recompute = max(float(np.abs(S[k] - atoms[c]).mean()) for k, c in components) / scale\n",
        T_STATE,
    ),
    kernel(
        "sigma_xx taken from S_yy",
        STATE,
        '"sigma_xx": ("particle", grains["S_xx"].to_numpy() / area),',
        '"sigma_xx": ("particle", grains["S_yy"].to_numpy() / area),',
        T_STATE,
    ),
    kernel(
        "the overlap relative to the larger disc (not the smaller)",
        EQUILIBRIUM,
        "/ np.minimum(Ri, Rj) if len(gg)",
        "/ np.maximum(Ri, Rj) if len(gg)",
        T_STATE,
    ),
    kernel(
        "the state's pair list with the indenter's pairs (not grain-grain only)",
        STATE,
        'gg = pairs[(pairs["type_i"] != TYPE_INDENTER) & (pairs["type_j"] != TYPE_INDENTER)]',
        "gg = pairs",
        T_STATE,
    ),
    # ---- the robustness matrix (tests/test_matrix.py, counted by hand)
    kernel(
        "the matrix's boundary rows without the wall's",
        READINGS,
        'touching = (y < R) | (float(state.attrs["y_indenter"]) - y < R)',
        'touching = float(state.attrs["y_indenter"]) - y < R',
        T_MATRIX,
    ),
    kernel(
        "the matrix's boundary rows within a diameter of the wall (not a radius)",
        READINGS,
        'touching = (y < R) | (float(state.attrs["y_indenter"]) - y < R)',
        'touching = (y < 2 * R) | (float(state.attrs["y_indenter"]) - y < R)',
        T_MATRIX,
    ),
    kernel(
        "the matrix's virial reading judged by sigma (S = sigma pi R^2 dropped)",
        READINGS,
        '        stress = stress * np.pi * state["radius"].values ** 2\n',
        "        stress = stress * np.pi\n",
        T_MATRIX,
    ),
    kernel(
        "the matrix's edge reading ignored (always magnitude)",
        READINGS,
        '        edge_mean=reading["edge_mean"],\n',
        '        edge_mean="magnitude",\n',
        T_MATRIX,
    ),
    kernel(
        "the matrix's boundary rows never excluded",
        READINGS,
        'exclude = boundary_rows(state) if reading["boundary_rows"] == "excluded" else None',
        "exclude = None",
        T_MATRIX,
    ),
    # ---- g(r) and packing order (tests/test_rdf.py)
    kernel(
        "g(r) references in the boundary layers too (the walls not handled)",
        "src/forcechains/analyse/rdf.py",
        "    ref = (y >= r_max) & (y <= H - r_max)\n",
        "    ref = np.ones(y.size, bool)\n",
        T_HEX,
        T_BAND,
    ),
    kernel(
        "g(r) without the minimum image in x",
        "src/forcechains/analyse/rdf.py",
        "d = np.hypot(minimum_image(x - x[k], Lx), y - y[k])",
        "d = np.hypot(x - x[k], y - y[k])",
        T_HEX,
        T_BAND,
    ),
    kernel(
        "g(r) normalised by the density of the whole slab (not the reference band)",
        "src/forcechains/analyse/rdf.py",
        "density = np.count_nonzero(ref) / band_area",
        "density = x.size / (Lx * H)",
        T_BAND,
    ),
    kernel(
        "psi_4 instead of psi_6",
        "src/forcechains/analyse/order.py",
        "freud.order.Hexatic(k=NEIGHBOURS)",
        "freud.order.Hexatic(k=4)",
        T_PSI6,
    ),
    kernel(
        "|psi_6| over the 5 nearest neighbours (not 6)",
        "src/forcechains/analyse/order.py",
        '{"num_neighbors": NEIGHBOURS, ',
        '{"num_neighbors": NEIGHBOURS - 1, ',
        T_PSI6_ONE,
    ),
    kernel(
        "|psi_6| over the boundary rows too",
        "src/forcechains/analyse/order.py",
        "inner = (y > wall_gap) & (y < H - wall_gap)",
        "inner = np.ones(y.size, bool)",
        T_PSI6,
    ),
    kernel(
        "|psi_6| without the periodic boundary in x (a box three times as wide)",
        "src/forcechains/analyse/order.py",
        "box = freud.box.Box(Lx, 2 * (hi - lo) + Lx, is2D=True)",
        "box = freud.box.Box(3 * Lx, 2 * (hi - lo) + Lx, is2D=True)",
        T_PSI6,
    ),
    kernel(
        "|psi_6| with y periodic (the box not padded in y: bonds reach across it)",
        "src/forcechains/analyse/order.py",
        "box = freud.box.Box(Lx, 2 * (hi - lo) + Lx, is2D=True)",
        "box = freud.box.Box(Lx, (hi - lo) + 0.5, is2D=True)",
        "tests/test_order.py::test_a_triangular_lattice_has_psi6_one_and_its_bottom_row_one_third",
    ),
    # ---- the readings beside the model's (tests/test_stress_split.py, test_chain_readings.py)
    kernel(
        "the branch split's shares swapped (R_j / (R_i + R_j) to grain i)",
        STRESS,
        "    return R_i / (R_i + R_j)\n",
        "    return R_j / (R_i + R_j)\n",
        "tests/test_stress_split.py",
    ),
    kernel(
        "the prototype's node percentile at 50 instead of 60",
        "src/forcechains/analyse/chains.py",
        "NODE_PERCENTILE = 60.0\n",
        "NODE_PERCENTILE = 50.0\n",
        "tests/test_chain_readings.py",
    ),
    kernel(
        "the prototype's every pair row read as the nonzero ones",
        "src/forcechains/analyse/chains.py",
        "        keep = np.ones_like(keep)\n",
        "        keep = keep\n",
        "tests/test_chain_readings.py",
    ),
    # ---- the unloaded stage and the stop that holds (tests/test_stages.py, real LAMMPS)
    Mutation(
        "the stop on a snapshot (a hold window of one check)",
        COMPRESS,
        "v_done ave window {{ hold_checks }}",
        "v_done ave window 1",
        first=("tests/test_stages.py",),
    ),
    Mutation(
        "the unloaded stage ends at its first check (no hold window)",
        COMPRESS,
        "variable        settle_held equal (f_settle_window>=1)&&(step>=v_settle_from)",
        "variable        settle_held equal v_settled",
        first=("tests/test_stages.py",),
    ),
    Mutation(
        "the indenter pushes with the load during the unloaded stage",
        COMPRESS,
        "fix             settle_hold indenter setforce 0.0 0.0 0.0\n",
        "fix             settle_hold indenter setforce 0.0 NULL 0.0\n",
        first=("tests/test_stages.py",),
    ),
    # ---- the perfect-lattice short-circuit (tests/test_shortcut.py, statics by hand)
    kernel(
        "the short-circuit's bottom row not pressed into the wall (y_0 = R)",
        "src/forcechains/simulate/shortcut.py",
        "    y0 = R - F / K\n",
        "    y0 = R\n",
        "tests/test_shortcut.py",
    ),
    kernel(
        "the short-circuit's column load P L_x instead of P a",
        "src/forcechains/simulate/shortcut.py",
        "    F = physics.pressure * a\n",
        "    F = physics.pressure * packing.Lx\n",
        "tests/test_shortcut.py",
    ),
    kernel(
        "the short-circuit's plate not pressed into the top row (at R above it)",
        "src/forcechains/simulate/shortcut.py",
        "y_top + R - F / K",
        "y_top + R",
        "tests/test_shortcut.py",
        count=2,  # the plate atom's height and the packing's y_indenter
    ),
    kernel(
        "the short-circuit's row spacing without the bond angle (2 f = F)",
        "src/forcechains/simulate/shortcut.py",
        "return 2.0 * K_rep * (a - d) * h / d - F",
        "return 2.0 * K_rep * (a - d) - F",
        "tests/test_shortcut.py",
    ),
    # ---- the run record (tests/test_readers.py)
    kernel(
        "a failed run's record read as a success (failed forced to 0)",
        "src/forcechains/simulate/record.py",
        '        data.setdefault("failed", 0)\n',
        '        data["failed"] = 0\n',
        T_READERS,
    ),
    # ---- LAMMPS: the load, the stop, the plate (the full suite)
    Mutation(
        "the load P a (one column's) instead of P L_x",
        "src/forcechains/simulate/lammps_input.py",
        "    total_load = physics.pressure * packing.Lx  # P L_x",
        "    total_load = physics.pressure * packing.a  # P L_x",
    ),
    Mutation(
        "the balance clause dropped from the stop",
        COMPRESS,
        "&&v_balanced",
        "",
        count=3,  # the ke, force and velocity stops
        first=("tests/test_engine.py",),
    ),
    Mutation(
        "the balance clause dropped from the KE stop only",
        COMPRESS,
        "variable        done equal (v_ke_pp<{{ protocol.ke_threshold }})&&v_balanced",
        "variable        done equal (v_ke_pp<{{ protocol.ke_threshold }})",
        first=("tests/test_physics.py",),
    ),
    Mutation(
        "the force stop on LAMMPS' fmax after the drag (m a) instead of the contact forces",
        COMPRESS,
        "variable        done equal (v_fmax_rel<",
        "variable        done equal (v_fnet_rel<",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the recorded grain speed squared (sqrt dropped)",
        COMPRESS,
        "variable        speed atom sqrt(vx^2+vy^2)",
        "variable        speed atom vx^2+vy^2",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the plate's and the bottom wall's contacts left out of LAMMPS' stress/atom",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "fix_modify      wallA virial yes\nfix_modify      wallB virial yes\n{% else -%}",
        "{% else -%}",
    ),
    Mutation(
        "the plate's face of the walls lost (the plate pushes on nothing)",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "{{ R_A }} yhi v_y_plate {{ K_rep / 2 }} 1.0 {{ R_A }} units box",
        "{{ R_A }} units box",
    ),
    Mutation(
        "the force stop on the contact force without the drag (LAMMPS' net force)",
        COMPRESS,
        "variable        fc_x atom fx+(vx-{{ 0.5 * protocol.timestep }}*fx)*{{ 1.0 / protocol.damping }}\n"
        "variable        fc_y atom fy+(vy-{{ 0.5 * protocol.timestep }}*fy)*{{ 1.0 / protocol.damping }}\n",
        "variable        fc_x atom fx\nvariable        fc_y atom fy\n",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the point-row indenter free in x (its setforce dropped)",
        COMPRESS,
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n"
        "fix             ind_x indenter setforce 0.0 NULL 0.0\n",
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n",
        first=("tests/test_engine.py::test_the_point_row_stays_pinned_in_x",),
    ),
]

COPY = (
    "src",
    "tests",
    "workflow",
    "config",
    "docs",
    "Snakefile",
    "Makefile",
    "pyproject.toml",
    "README.md",
)
#: What the kernel tests need (no docs, no Snakefile).
FAST_COPY = ("src", "tests", "workflow", "config", "pyproject.toml")
#: The kernel tests: no LAMMPS, no Snakemake, no SLURM.
FAST_MARKERS = "not lammps and not pipeline and not slurm"
#: Compiled files are not copied (a stale .pyc of the same size and second would hide a mutant).
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
#: The suite stops after this many failures: enough to say which tests catch a bug, and a
#: caught mutation costs less than a whole suite.
MAXFAIL = 3


def check_targets(mutations: list[Mutation]) -> None:
    """Every mutation's ``old`` occurs exactly ``count`` times in its file; else exit naming each."""
    wrong = []
    for m in mutations:
        n = (ROOT / m.file).read_text().count(m.old)
        if n != m.count:
            wrong.append(f"{m.name} ({m.file}): the text to mutate occurs {n} times, not {m.count}")
    if wrong:
        raise SystemExit("\n".join(wrong))


def _pytest(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rf", "-p", "no:cacheprovider", *args],
        cwd=cwd,
        env={**_env(), "PYTHONPATH": str(cwd / "src"), "PYTHONDONTWRITEBYTECODE": "1"},
        capture_output=True,
        text=True,
    )


def _failed(proc: subprocess.CompletedProcess) -> list[str]:
    failed = sorted(set(re.findall(r"^FAILED (\S+)", proc.stdout, re.M)))
    if proc.returncode not in (0, 1):
        failed.append(f"(pytest exit {proc.returncode}: {proc.stdout[-300:]})")
    return failed


#: Mutants checked side by side (each in its own copy): CI and this machine have 2 cores.
WORKERS = 2


def _copy(items: tuple[str, ...]) -> Path:
    tmp = Path(tempfile.mkdtemp(prefix="mutation-"))
    for item in items:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, tmp / item, ignore=IGNORE)
        else:
            shutil.copy(src, tmp / item)
    return tmp


def _mutated(m: Mutation, items: tuple[str, ...], runs: list[list[str]]) -> tuple[list[str], float]:
    """Failed test ids of the first of ``runs`` (pytest argument lists) that fails on a copy
    with ``m`` applied; seconds."""
    tmp = _copy(items)
    try:
        target = tmp / m.file
        target.write_text(target.read_text().replace(m.old, m.new))
        t0 = time.perf_counter()
        failed: list[str] = []
        for args in runs:
            failed = _failed(_pytest([f"--maxfail={MAXFAIL}", *args], tmp))
            if failed:
                break
        return failed, time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _side_by_side(task, mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    with ThreadPoolExecutor(max_workers=WORKERS) as pool:
        return [(m, *r) for m, r in zip(mutations, pool.map(task, mutations), strict=True)]


def run_fast(mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    """Each kernel mutant in its own copy of the code, its kernel tests run without LAMMPS
    (WORKERS at a time). The kernel tests must pass unmutated."""
    files = sorted({t for m in mutations for t in m.kernel_tests})
    tmp = _copy(FAST_COPY)
    try:
        base = _pytest(["-m", FAST_MARKERS, *files], tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if base.returncode != 0:
        raise SystemExit(f"the kernel tests fail without a mutation:\n{base.stdout[-2000:]}")
    return _side_by_side(lambda m: _mutated(m, FAST_COPY, [["-m", FAST_MARKERS, *m.kernel_tests]]), mutations)


def run_suite(mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    """Each mutant in its own copy of the repository against the suite without the pipeline
    and SLURM tests (LAMMPS included), WORKERS at a time: its ``first`` tests (or kernel
    tests) before the whole suite, which runs only if they all pass."""
    suite = ["-m", "not pipeline and not slurm"]

    def task(m: Mutation) -> tuple[list[str], float]:
        first = m.first or m.kernel_tests
        return _mutated(m, COPY, ([[*suite, *first]] if first else []) + [suite])

    return _side_by_side(task, mutations)


def _env() -> dict:
    import os

    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def report(results: list[tuple[Mutation, list[str], float]]) -> str:
    caught = sum(1 for m, f, _ in results if f and not m.equivalent)
    real = sum(1 for m, _, _ in results if not m.equivalent)
    lines = [
        "# Mutation check",
        "",
        f"Generated by `.venv/bin/python tests/mutation_check.py` (`make mutations`) on {date.today()}:",
        "each deliberate bug applied alone to a copy of the repository (two side by side), then",
        "first the tests it names (a kernel mutant's kernel tests, or a LAMMPS mutant's first",
        "tests) and, only if those all pass, the whole suite without the Snakemake pipeline tests",
        f"(`pytest -m 'not pipeline and not slurm' --maxfail={MAXFAIL}`, real LAMMPS included): a",
        f"caught bug lists the first {MAXFAIL} tests that fail on it. Kernel mutants (bugs in the",
        "Python analysis) are also the `--fast` subset CI runs (`make mutations-fast`).",
        "",
        f"**{caught} of {real} mutations caught**"
        + (
            f"; {len(results) - real} equivalent (cannot be caught, reason given)."
            if real < len(results)
            else "."
        ),
        "",
        "| mutation | caught by | kernel tests (`--fast`) | seconds |",
        "|---|---|---|---|",
    ]
    for m, failed, seconds in results:
        if m.equivalent:
            who = f"equivalent mutant: {m.equivalent}" + (f" (failed: {', '.join(failed)})" if failed else "")
        else:
            who = "<br>".join(f"`{f}`" for f in failed) if failed else "**NOT CAUGHT**"
        fast = "<br>".join(f"`{f}`" for f in m.kernel_tests) or "(needs LAMMPS)"
        lines.append(f"| {m.name} (`{m.file}`) | {who} | {fast} | {seconds:.0f} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--list", action="store_true", help="print the mutations and stop")
    parser.add_argument("--only", type=int, nargs="*", help="indices of the mutations to run")
    parser.add_argument(
        "--fast",
        action="store_true",
        help="the kernel mutants only, each against its kernel tests (no LAMMPS); writes nothing",
    )
    args = parser.parse_args()
    if args.list:
        for k, m in enumerate(MUTATIONS):
            tag = f" [kernel: {', '.join(m.kernel_tests)}]" if m.kernel else ""
            print(k, m.name, f"({m.file}){tag}")
        return
    chosen = [MUTATIONS[k] for k in args.only] if args.only else MUTATIONS
    check_targets(chosen)
    if args.fast:
        t0 = time.perf_counter()
        results = run_fast([m for m in chosen if m.kernel])
        for m, failed, seconds in results:
            verdict = "equivalent" if m.equivalent else (f"{len(failed)} failing" if failed else "SURVIVED")
            print(f"{seconds:5.1f} s  {verdict:12s} {m.name}", flush=True)
        missed = [m.name for m, f, _ in results if not f and not m.equivalent]
        caught = sum(1 for m, f, _ in results if f and not m.equivalent)
        real = sum(1 for m, _, _ in results if not m.equivalent)
        print(f"{caught} of {real} kernel mutants caught in {time.perf_counter() - t0:.0f} s")
        if missed:
            raise SystemExit(f"not caught: {missed}")
        return
    t0 = time.perf_counter()
    results = run_suite(chosen)
    for m, failed, seconds in results:
        print(f"{m.name}: {len(failed)} failing tests in {seconds:.0f} s", flush=True)
    print(f"{len(results)} mutations in {time.perf_counter() - t0:.0f} s")
    text = report(results)
    if not args.only:
        OUT.write_text(text)
    print(text)
    missed = [m.name for m, f, _ in results if not f and not m.equivalent]
    if missed:
        raise SystemExit(f"not caught: {missed}")


if __name__ == "__main__":
    main()
