"""Round trips through mrmesh.encode / decode / info / load, checked against the CLI and
against the error bound."""
import json
import os

import numpy as np

import mrmesh
from conftest import CAT, EPS, distance_to_mesh, run_cli


def test_load_cleans_as_the_encoder_and_encode_writes_the_clis_bytes(cat, cat_data, tmp_path):
    vertices, faces = cat
    assert vertices.dtype == np.float64 and vertices.ndim == 2 and vertices.shape[1] == 3
    assert faces.dtype == np.uint32 and faces.ndim == 2 and faces.shape[1] == 3
    assert len(faces) > 200 and faces.max() == len(vertices) - 1  # unreferenced vertices dropped
    out = tmp_path / "cat.mrm"
    run_cli("encode", CAT, str(out), "--eps1", EPS["eps1"], "--eps2", EPS["eps2"])
    assert out.read_bytes() == cat_data


def test_stats_are_the_clis_stats(cat, tmp_path):
    vertices, faces = cat
    data, stats = mrmesh.encode(vertices, faces, **EPS, name="cat_head.obj", return_stats=True)
    path = tmp_path / "stats.json"
    run_cli("encode", CAT, str(tmp_path / "cat.mrm"), "--eps1", EPS["eps1"], "--eps2", EPS["eps2"],
            "--stats", str(path))
    cli = json.loads(path.read_text())
    assert set(cli) - set(stats) == {"input", "peak_memory_bytes"}
    assert set(stats) <= set(cli)
    for key, value in stats.items():
        if key != "seconds":
            assert value == cli[key], key
    assert set(stats["seconds"]) == set(cli["seconds"])
    assert stats["bytes"] == len(data)


def test_complete_decode_lies_within_its_bound_of_the_input(cat, cat_data):
    vertices, faces = cat
    v, f, bound = mrmesh.decode(cat_data)
    assert v.dtype == np.float64 and f.dtype == np.uint32 and v.shape[1] == 3 and f.shape[1] == 3
    assert f.max() < len(v)
    assert bound == mrmesh.info(cat_data)["checkpoints"][-1]["error_bound"]
    distances = distance_to_mesh(v, vertices, faces)
    assert distances.max() <= bound
    assert distances.max() > 0  # a real remesh, not the input handed back


def test_info_is_the_clis_info_json(cat_data, tmp_path):
    path = tmp_path / "cat.mrm"
    path.write_bytes(cat_data)
    _, out, _ = run_cli("info", "--json", str(path))
    assert mrmesh.info(cat_data) == json.loads(out)
    assert mrmesh.info(bytearray(cat_data)) == mrmesh.info(memoryview(cat_data))


def test_absolute_and_percentage_tolerances_agree(cat):
    vertices, faces = cat
    data, stats = mrmesh.encode(vertices, faces, "1%", 0.005 * 1, return_stats=True)
    diagonal = stats["diagonal"]
    assert mrmesh.encode(vertices, faces, 0.01 * diagonal, 0.005) == data
    assert mrmesh.encode(vertices, faces, "%r" % (0.01 * diagonal), "0.005") == data  # strings without % too


def test_float32_and_integer_arrays_are_taken_exactly(cat):
    vertices, faces = cat
    single = vertices.astype(np.float32)
    data32 = mrmesh.encode(single, faces.astype(np.int64), **EPS)
    assert data32 == mrmesh.encode(single.astype(np.float64), faces, **EPS)
    assert data32 == mrmesh.encode(single.tolist(), faces.tolist(), **EPS)  # nested lists
    # Fortran order and strided views are copied into place.
    assert data32 == mrmesh.encode(np.asfortranarray(single), faces[:, :], **EPS)


def test_options_reach_the_encoder(cat):
    vertices, faces = cat
    lazy = mrmesh.info(mrmesh.encode(vertices, faces, **EPS, wavelet="lazy", sampling="param", max_level=6))
    assert lazy["wavelet"] == "lazy" and lazy["levels"] <= 6
    named = mrmesh.info(mrmesh.encode(vertices, faces, **EPS, name="kitty"))
    assert named["name"] == "kitty"
    interpolated, stats = mrmesh.encode(vertices, faces, **EPS, knots="interpolate", return_stats=True)
    assert stats["knot_fitting_rounds"] == 0
    stages = []
    mrmesh.encode(vertices, faces, **EPS, progress=stages.append)
    assert stages[0] == "cleaning" and "wavelet analysis" in stages and len(stages) >= 5


def test_load_reads_every_format_convert_writes(cat, tmp_path):
    vertices, faces = cat
    for ext in ("ply", "off", "drc", "glb"):
        path = tmp_path / f"cat.{ext}"
        run_cli("convert", CAT, str(path))
        v, f = mrmesh.load(path)
        assert len(f) == len(faces), ext
        assert np.abs(np.sort(v, axis=0) - np.sort(vertices, axis=0)).max() < 1e-6, ext
    assert mrmesh.__version__ == run_cli("--version")[1].split()[1]
