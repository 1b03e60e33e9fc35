"""The speed-against-error benchmark's distances and round-off test at their edges
(``bench.distance``, ``bench.roundoff``): refusals in full, one-point samples, the first rows a
grid needs, a record that did or did not resume, and a test with too few or tied cases."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from forcechains.bench import roundoff
from forcechains.bench.distance import ks_distance, l2_distance, resumed_run


def test_ks_of_one_point_samples_and_the_refusal_of_an_empty_one():
    """One value against one other: the CDFs differ by 1 between them; the same value: 0. An
    empty sample (either side) is refused with the whole message."""
    assert ks_distance([1.0], [2.0]) == 1.0 and ks_distance([1.0], [1.0]) == 0.0
    assert ks_distance([1, 2], [2, 3]) == pytest.approx(0.5)  # integers read as numbers
    for a, b in (([], [1.0]), ([1.0], [])):
        with pytest.raises(ValueError) as err:
            ks_distance(a, b)
        assert str(err.value) == "ks_distance: both samples must be non-empty"


def test_l2_on_two_bins_and_the_refusal_of_one_or_of_other_lengths():
    """Two bins 0.5 apart: sqrt(sum d^2 dr); one bin, or g1 or g2 of another length than r:
    refused, naming what it needs."""
    assert l2_distance([0.25, 0.75], [1, 2], [1, 0]) == pytest.approx(math.sqrt(4 * 0.5))
    message = "l2_distance: g1, g2 and r must have the same length >= 2"
    for r, g1, g2 in (
        ([0.5], [1.0], [1.0]),
        ([0.5, 1.5], [1.0], [1.0, 2.0]),
        ([0.5, 1.5], [1.0, 2.0], [1.0]),
    ):
        with pytest.raises(ValueError) as err:
            l2_distance(r, g1, g2)
        assert str(err.value) == message


def test_a_run_resumed_from_step_one_counts_and_a_record_without_the_key_did_not(tmp_path):
    """resumed_from_step > 0 (even 1) is a resumed run; 0 or an absent key is not."""
    for value, resumed in ((1, True), (0, False), (None, False)):
        record = {"steps": 10} | ({} if value is None else {"resumed_from_step": value})
        (tmp_path / "run.json").write_text(json.dumps(record))
        assert resumed_run(tmp_path / "run.json") is resumed


def test_the_roundoff_test_needs_two_pairs_and_holds_when_its_bound_reaches_zero():
    """Fewer than two finite pairs: every number undefined, no verdict; the test holds when the
    lower bound of mean (e - f) is 0 or below; without a floor (mean f = 0) no ratio."""
    empty = roundoff.row(np.array([1.0, np.nan]), np.array([1.0, 2.0]))
    assert empty["cases"] == 1 and empty["holds"] is None
    assert all(math.isnan(empty[k]) for k in ("mean_e", "mean_f", "ratio", "lo", "hi", "largest_factor"))
    same = roundoff.row(np.array([1.0, 2.0, 3.0]), np.array([1.0, 2.0, 3.0]))
    assert same["lo"] == 0.0 and same["holds"] is True and same["ratio"] == 1.0
    worse = roundoff.row(np.array([2.0, 2.1, 1.9]), np.array([1.0, 1.0, 1.0]))
    assert worse["lo"] > 0 and worse["holds"] is False
    floorless = roundoff.row(np.array([1.0, 2.0]), np.array([0.0, 0.0]))
    assert (
        floorless["mean_f"] == 0.0
        and math.isnan(floorless["ratio"])
        and math.isnan(floorless["largest_factor"])
    )
