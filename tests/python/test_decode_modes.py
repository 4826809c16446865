"""Every level-of-detail mode of mrmesh.decode, against the checkpoint table of info()."""
import numpy as np
import pytest

import mrmesh
from conftest import cli_error


@pytest.fixture(scope="module")
def table(cat_data):
    return mrmesh.info(cat_data)


def test_complete_is_the_last_checkpoint(cat_data, table):
    v, f, bound = mrmesh.decode(cat_data)
    last = table["checkpoints"][-1]
    assert (len(v), len(f), bound) == (last["vertices"], last["faces"], last["error_bound"])


def test_tolerance_picks_the_first_checkpoint_that_meets_it(cat_data, table):
    checkpoints = table["checkpoints"]
    for k in range(1, len(checkpoints)):
        tolerance = checkpoints[k]["error_bound"]
        _, f, bound = mrmesh.decode(cat_data, tolerance=tolerance)
        first = next(c for c in checkpoints if c["error_bound"] <= tolerance)
        assert bound == first["error_bound"] and len(f) == first["faces"]
    # As a percentage of the diagonal, like the CLI's --tolerance 5%.
    _, _, bound = mrmesh.decode(cat_data, tolerance="5%")
    assert bound <= 0.05 * table["diagonal"]
    assert bound == next(c["error_bound"] for c in checkpoints if c["error_bound"] <= 0.05 * table["diagonal"])


def test_faces_picks_the_last_checkpoint_within_the_budget(cat_data, table):
    checkpoints = table["checkpoints"]
    for budget in (checkpoints[0]["faces"], 100, 500, checkpoints[-1]["faces"] - 1, 10**9):
        _, f, bound = mrmesh.decode(cat_data, faces=budget)
        last = [c for c in checkpoints if c["faces"] <= budget][-1]
        assert len(f) == last["faces"] <= budget and bound == last["error_bound"]


def test_level_gives_the_uniform_mesh_of_that_level(cat_data, table):
    for level in range(table["levels"] + 1):
        v, f, bound = mrmesh.decode(cat_data, level=level)
        assert len(f) == table["base_faces"] * 4**level
        assert np.isfinite(v).all() and f.max() < len(v) and bound > 0


def test_bytes_decodes_the_prefix_as_a_partial_stream(cat_data, table):
    for c in table["checkpoints"]:
        _, f, bound = mrmesh.decode(cat_data, bytes=c["bytes"])
        assert (len(f), bound) == (c["faces"], c["error_bound"])
    assert mrmesh.decode(cat_data, bytes=len(cat_data) * 2)[2] == table["checkpoints"][-1]["error_bound"]


def test_uniform_gives_the_deepest_levels_uniform_mesh(cat_data, table):
    v, f, bound = mrmesh.decode(cat_data, uniform=True)
    assert len(f) == table["base_faces"] * 4**table["levels"]
    assert bound == table["checkpoints"][-1]["error_bound"]
    _, f2, b2 = mrmesh.decode(cat_data, tolerance="5%", uniform=True)
    assert b2 == mrmesh.decode(cat_data, tolerance="5%")[2] and len(f2) % table["base_faces"] == 0


def test_modes_exclude_each_other(cat_data):
    with pytest.raises(ValueError, match="level excludes tolerance"):
        mrmesh.decode(cat_data, level=1, tolerance="1%")
    with pytest.raises(ValueError, match="faces excludes bytes"):
        mrmesh.decode(cat_data, faces=10, bytes=1000)


def test_a_request_the_file_cannot_meet_says_what_the_cli_says(cat_data, tmp_path):
    path = tmp_path / "cat.mrm"
    path.write_bytes(cat_data)
    for args, kwargs in ((["--tolerance", "0"], {"tolerance": 0}), (["--faces", "1"], {"faces": 1}),
                         (["--level", "9"], {"level": 9})):
        expected = cli_error("decode", str(path), str(tmp_path / "out.obj"), *args)
        with pytest.raises(ValueError) as e:
            mrmesh.decode(cat_data, **kwargs)
        assert str(e.value) == expected.replace(str(path), "data")
