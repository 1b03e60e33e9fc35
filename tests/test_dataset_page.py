"""docs/dataset.md, the data contract of ``forcechains.nc``, is what the aggregation assembles:
every coordinate and variable with its dimensions, units and description, and none undescribed."""

from tests import dataset_page


def test_docs_dataset_md_is_generated_from_an_assembled_dataset():
    """docs/dataset.md equals what tests/dataset_page.py makes of the fixture case's dataset."""
    assert (dataset_page.ROOT / "docs" / "dataset.md").read_text() == dataset_page.render()


def test_every_coordinate_and_variable_of_the_dataset_is_described(tmp_path):
    """The contract leaves nothing unexplained: each coordinate and variable carries a
    description; each but the flags, the text and the seed carries its units too."""
    ds = dataset_page.fixture_dataset(tmp_path)
    names = [*ds.coords, *ds.data_vars]
    assert all(ds[n].attrs.get("description") for n in names), [
        n for n in names if not ds[n].attrs.get("description")
    ]
    unitless = {"seed", "ref_seed", "reading", "converged", "ref_converged", "not_converged_reason"}
    assert [n for n in names if n not in unitless and "units" not in ds[n].attrs] == []
