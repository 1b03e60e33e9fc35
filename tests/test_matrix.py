"""The robustness matrix's readings, counted by hand on a hand-built state."""

import numpy as np
import pytest
import xarray as xr

from forcechains.analyse.readings import boundary_rows, label, nf_under, readings
from forcechains.study.matrix import to_markdown


def test_readings_are_every_combination_the_model_first():
    """3 edge criteria x boundary rows in/out x sigma/virial = 12 readings; the first is the
    model's (magnitude, boundary rows included, sigma)."""
    rs = readings()
    assert len(rs) == 12 and len({label(r) for r in rs}) == 12
    assert rs[0] == {"edge_mean": "magnitude", "boundary_rows": "included", "stress": "sigma"}


def hand_state():
    """17 grains under a plate at y_I = 10 (the fields nf_under reads), counted by hand.

    Grains 1-14 at sigma_yy = -2, grains 15-17 at -0.2; all R = 0.5 except grain 4
    (R = 0.25). Grain 1 touches the wall (y = 0.4 < R), grain 17 the plate (10 - 9.6 < R);
    grains 6 (y = 0.52) and 14 (10 - 9.45 = 0.55) are near them but do not touch.
    Pairs: chain A 1-2-3-4-5 (four F = 10); chain B 6-7-8-9 (6-7, 7-8: F = 10; 8-9: F = -10,
    the strongest pull); chain C 10-11-12-13-14 (F = 10, 8, 10, 10); weak 15-16, 16-17 (F = 1).
    Nodes by sigma: mean sigma = -(14 x 2 + 3 x 0.2) / 17 = -1.682, s = 1.19 for grains 1-14."""
    ids = np.arange(1, 18)
    sigma = -np.array([2.0] * 14 + [0.2] * 3)
    radius = np.full(17, 0.5)
    radius[3] = 0.25
    y = np.array([0.4, 1.4, 2.4, 3.4, 4.4, 0.52, 3.0, 4.0, 5.0, 5.0, 6.0, 7.0, 8.0, 9.45, 7.0, 8.0, 9.6])
    pairs = [(1, 2, 10), (2, 3, 10), (3, 4, 10), (4, 5, 10), (6, 7, 10), (7, 8, 10), (8, 9, -10)]
    pairs += [(10, 11, 10), (11, 12, 8), (12, 13, 10), (13, 14, 10), (15, 16, 1), (16, 17, 1)]
    pi, pj, f = (np.array(c) for c in zip(*pairs, strict=True))
    return xr.Dataset(
        {
            "id": ("particle", ids),
            "sigma_yy": ("particle", sigma),
            "radius": ("particle", radius),
            "y": ("particle", y),
            "pair_i": ("pair", pi),
            "pair_j": ("pair", pj),
            "force": ("pair", f.astype(float)),
        },
        attrs={"y_indenter": 10.0},
    )


@pytest.mark.parametrize(
    "reading, expected",
    [
        # mean |F| = (10 x 10 + 8 + 2) / 13 = 8.46: the ten |F| = 10 pairs are edges (8-9 too),
        # 11-12 (8) is not: A (5) and B (4) stay, C splits into {10, 11} and {12, 13, 14}
        (dict(edge_mean="magnitude", boundary_rows="included", stress="sigma"), 9 / 17),
        # the boundary grains 1 and 17 are no nodes: A is 2-3-4-5 (4, kept), B stays
        (dict(edge_mean="magnitude", boundary_rows="excluded", stress="sigma"), 8 / 17),
        # nodes by sigma_yy pi R^2: grain 4 carries 2 x 1/4 = 0.5 (units pi/4), the mean is
        # (13 x 2 + 0.5 + 3 x 0.2) / 17 = 1.594, so s_4 = 0.31: A breaks into {1, 2, 3}, {5}
        (dict(edge_mean="magnitude", boundary_rows="included", stress="virial"), 4 / 17),
        # mean F = (9 x 10 - 10 + 8 + 2) / 13 = 6.92: 11-12 passes, 8-9 does not: A (5), C (5)
        (dict(edge_mean="signed", boundary_rows="included", stress="sigma"), 10 / 17),
        # mean of F > 0 = (90 + 8 + 2) / 12 = 8.33: neither 8-9 nor 11-12: A only
        (dict(edge_mean="repulsive", boundary_rows="included", stress="sigma"), 5 / 17),
    ],
    ids=["model", "boundary-excluded", "virial", "signed", "repulsive"],
)
def test_each_reading_counted_by_hand(reading, expected):
    """Each reading of the matrix changes exactly the choice it names (docs/model.md): the
    edge criterion, the boundary rows (grains within R of the wall or the plate) out of the
    node set, the node stress sigma_yy or the virial sigma_yy pi R^2. Oracle: N_F counted by
    hand on a hand-built state (hand_state), not the kernel the matrix calls."""
    state = hand_state()
    assert list(boundary_rows(state)) == [1, 17]
    assert nf_under(state, reading, min_size=4, tie_tol=1e-3, min_length=3) == pytest.approx(
        expected, rel=1e-15
    )


def test_markdown_marks_a_claim_that_changes_with_the_reading():
    """A claim whose verdict differs between readings is marked in the last row."""
    import pandas as pd

    rows = []
    for r, v in (("a", "holds"), ("b", "does not hold")):
        rows += [
            {"claim": "x", "statement": "x falls", "reading": r, "verdict": v},
            {"claim": "y", "statement": "|y| rises", "reading": r, "verdict": "holds"},
        ]
    md = to_markdown(pd.DataFrame(rows), 0.05, 0.02, "f.nc")
    assert md.splitlines()[-1] == "| *same verdict under every reading* | **no** | yes |"
    assert "\\|y\\|" in md


def test_a_study_gives_the_claims_of_each_variant():
    """The claims of each variant of a study, from its own data: a variant in which N_F
    rises with cohesion makes that claim fail there and only there."""
    import xarray as xr

    from forcechains.study.matrix import variant_matrix
    from tests.test_claims import PAPER, dataset

    rising = {**PAPER, "nf_coh": {0.1: [0.4, 0.45, 0.5], 1.0: [0.25, 0.3, 0.35]}}
    study = xr.concat([dataset(**PAPER), dataset(**rising)], dim="variant").assign_coords(
        variant=["model", "rising"]
    )
    table = variant_matrix(study, alpha=0.05, margin=0.02).set_index(["reading", "claim"])["verdict"]
    assert table["model", "cohesion"] == "holds" and table["rising", "cohesion"] == "does not hold"
    assert table["model", "decrease"] == table["rising", "decrease"] == "holds"


def test_the_definitions_section_lists_each_definitions_verdicts_on_the_N_F_claims():
    """The markdown ends with one row per chain definition (the paper's stated reading, the
    prototype, Peters at each tolerance), the verdicts of the claims about N_F only, read
    from the matrix rows of those readings."""
    import pandas as pd

    from forcechains.analyse.readings import compared_definitions
    from forcechains.study.matrix import N_F_CLAIMS

    definitions = compared_definitions()
    rows = []
    for k, reading in enumerate([*definitions.values(), {"edge_mean": "signed"} | dict(readings()[4])]):
        for claim in (*N_F_CLAIMS, "order"):
            verdict = "holds" if (k + len(claim)) % 2 else "does not hold"
            rows.append({"claim": claim, "statement": claim, "reading": label(reading), "verdict": verdict})
    md = to_markdown(pd.DataFrame(rows), 0.05, 0.02, "f.nc")
    section = md.split("## Under each force-chain definition")[1].strip().splitlines()
    table = [ln for ln in section if ln.startswith("| ")]
    assert table[0] == "| definition | " + " | ".join(N_F_CLAIMS) + " |"
    assert [ln.split(" | ")[0][2:] for ln in table[1:]] == list(definitions)
    for k, ln in enumerate(table[1:]):
        expected = ["holds" if (k + len(c)) % 2 else "does not hold" for c in N_F_CLAIMS]
        assert ln.split(" | ")[1:] == [*expected[:-1], expected[-1] + " |"]
    only_two = pd.DataFrame([r for r in rows if r["reading"] == label(definitions["paper (stated reading)"])])
    assert "## Under each" not in to_markdown(only_two, 0.05, 0.02, "f.nc")
