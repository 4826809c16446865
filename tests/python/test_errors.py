"""Bad input raises ValueError or RuntimeError with the CLI's message, never a crash."""
import numpy as np
import pytest

import mrmesh
from conftest import CAT, EPS, cli_error, run_cli, write_obj

TETRA_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def moebius_with_fins(n=12):
    """A Möbius strip (non-orientable) with two fins on one boundary edge, which thus has
    three faces (non-manifold). Pairing the faces there cannot cut the strip open, so cleaning
    refuses it (a fin on an inner edge would let the repair cut the twist and orient it)."""
    vertices, faces = [], []
    for i in range(n):
        t = 2 * np.pi * i / n
        for s in (-0.3, 0.3):
            r = 1 + s * np.cos(t / 2)
            vertices.append([r * np.cos(t), r * np.sin(t), s * np.sin(t / 2)])
    for i in range(n):
        a, b = 2 * i, 2 * i + 1
        c, d = (2 * i + 2, 2 * i + 3) if i + 1 < n else (1, 0)  # the half twist
        faces += [[a, b, d], [a, d, c]]
    # Vertices 2 and 4 bound the strip (s = -0.3, i = 1 and 2).
    for apex in ([0.5, 0.6, 1.0], [0.5, 0.6, -1.0]):
        vertices.append(apex)
        faces.append([2, 4, len(vertices) - 1])
    return np.array(vertices), np.array(faces)


@pytest.mark.parametrize("vertices, faces, what", [
    (np.zeros((4, 2)), TETRA_F, "vertices must be an \\(n, 3\\) array"),
    (np.zeros(12), TETRA_F, "vertices must be an \\(n, 3\\) array"),
    (TETRA_V, TETRA_F[:, :2], "faces must be an \\(m, 3\\) array"),
    (TETRA_V, TETRA_F.ravel(), "faces must be an \\(m, 3\\) array"),
    (TETRA_V, TETRA_F.astype(float), "array of integers"),
    (np.array([["a", "b", "c"]] * 4), TETRA_F, "array of numbers"),
    (TETRA_V, TETRA_F - 1, "vertex index -1 is negative"),
    (TETRA_V, np.zeros((0, 3), dtype=int), "no faces"),
])
def test_wrong_shapes_and_types(vertices, faces, what):
    with pytest.raises(ValueError, match=what):
        mrmesh.encode(vertices, faces)


def test_nan_and_out_of_range_indices_say_what_the_cleaner_says():
    for bad in (np.nan, np.inf):
        v = TETRA_V.copy()
        v[2, 1] = bad
        with pytest.raises(ValueError, match="vertex 2"):
            mrmesh.encode(v, TETRA_F)
    with pytest.raises(ValueError, match="face 4 references vertex 4 but the mesh has 4 vertices"):
        mrmesh.encode(TETRA_V, np.vstack([TETRA_F, [[1, 2, 4]]]))


def refused_as_the_cli_refuses(tmp_path, v, f, words):
    """encode(v, f) raises ValueError with the message `mrmesh encode` gives for the same mesh
    as an OBJ file (which names the file where Python says "input"); returns the file."""
    path = tmp_path / "mesh.obj"
    write_obj(path, v, f)
    expected = cli_error("encode", str(path), str(tmp_path / "out.mrm"))
    assert words in expected
    with pytest.raises(ValueError) as e:
        mrmesh.encode(v, f)
    assert str(e.value) == expected.replace(str(path), "input")
    return path, expected


def test_non_manifold_non_orientable_input_is_refused_as_the_cli_refuses_it(tmp_path):
    path, expected = refused_as_the_cli_refuses(tmp_path, *moebius_with_fins(), "non-orientable")
    with pytest.raises(ValueError) as e:
        mrmesh.load(path)
    assert str(e.value) == expected


def test_a_repairable_non_manifold_vertex_encodes_as_the_cli_encodes_it(tmp_path):
    # Two tetrahedra sharing one vertex: cleaning splits it, as the CLI's does.
    v = np.vstack([TETRA_V, TETRA_V[1:] * -1])
    f = np.vstack([TETRA_F, [[0, 5, 6], [0, 4, 5], [0, 6, 4], [4, 6, 5]]])
    path = tmp_path / "pinched.obj"
    write_obj(path, v, f)
    out = tmp_path / "pinched.mrm"
    code, _, err = run_cli("encode", str(path), str(out), "--eps1", "1%", "--eps2", "1%", check=False)
    if code == 0:
        assert mrmesh.encode(v, f, "1%", "1%", name="pinched.obj") == out.read_bytes()
    else:
        with pytest.raises((ValueError, RuntimeError)) as e:
            mrmesh.encode(v, f, "1%", "1%")
        assert str(e.value) == err.strip().splitlines()[-1][len("mrmesh: "):].replace(str(path), "input")


@pytest.mark.parametrize("option, value, cli", [
    ("eps1", "abc", ["--eps1", "abc"]),
    ("eps1", "-1", ["--eps1", "-1"]),
    ("eps2", "1%%", ["--eps2", "1%%"]),
    ("eps1", float("nan"), ["--eps1", "nan"]),
    ("eps1", 0, ["--eps1", "0"]),
    ("eps2", "0%", ["--eps2", "0%"]),
    ("wavelet", "haar", ["--wavelet", "haar"]),
    ("sampling", "random", ["--sampling", "random"]),
    ("max_level", 13, ["--max-level", "13"]),
    ("feature_angle", "200", ["--feature-angle", "200"]),
    ("knots", "spline", ["--knots", "spline"]),
])
def test_bad_options_say_what_the_cli_says(cat, tmp_path, option, value, cli):
    expected = cli_error("encode", CAT, str(tmp_path / "out.mrm"), *cli)
    vertices, faces = cat
    with pytest.raises(ValueError) as e:
        mrmesh.encode(vertices, faces, **{option: value})
    spelt = "--" + option.replace("_", "-")
    assert str(e.value) == expected.replace(spelt, option).replace("0.0", "0")


def test_coordinates_whose_diagonal_overflows_say_what_the_cli_says(tmp_path):
    refused_as_the_cli_refuses(tmp_path, TETRA_V * 1e300, TETRA_F, "overflows")


def test_progress_cancels_and_its_exceptions_propagate(cat):
    vertices, faces = cat
    with pytest.raises(RuntimeError, match="cancelled by the progress callback at 'cleaning'"):
        mrmesh.encode(vertices, faces, progress=lambda stage: False)
    seen = []

    def stop_at_analysis(stage):
        seen.append(stage)
        return stage != "wavelet analysis"

    with pytest.raises(RuntimeError, match="wavelet analysis"):
        mrmesh.encode(vertices, faces, **EPS, progress=stop_at_analysis)
    assert seen[-1] == "wavelet analysis" and len(seen) >= 3

    def boom(stage):
        raise ZeroDivisionError("boom at " + stage)

    with pytest.raises(ZeroDivisionError, match="boom at cleaning"):
        mrmesh.encode(vertices, faces, progress=boom)


def test_truncated_and_corrupted_data_raise_value_error(cat_data, tmp_path):
    path = tmp_path / "cut.mrm"
    for cut in (0, 4, 20, 100):
        path.write_bytes(cat_data[:cut])
        expected = cli_error("info", str(path)).replace(str(path), "data")
        for call in (mrmesh.info, mrmesh.decode):
            with pytest.raises(ValueError) as e:
                call(cat_data[:cut])
            assert str(e.value) == expected
    assert "truncated" in expected
    damaged = bytearray(cat_data)
    damaged[len(damaged) // 2] ^= 0x40
    with pytest.raises(ValueError, match="checksum"):
        mrmesh.decode(bytes(damaged))
    with pytest.raises(ValueError, match="not an .mrm file"):
        mrmesh.decode(b"PK\x03\x04" + cat_data[4:])
    with pytest.raises(TypeError):
        mrmesh.decode("not bytes")
    with pytest.raises(ValueError, match="faces must be non-negative"):
        mrmesh.decode(cat_data, faces=-1)
    # Every prefix either decodes a checkpoint it contains or raises ValueError: never a crash.
    for cut in range(0, len(cat_data), 97):
        try:
            v, f, bound = mrmesh.decode(cat_data[:cut])
            assert f.max() < len(v) and bound > 0
        except ValueError:
            pass


def test_load_errors(tmp_path):
    with pytest.raises(RuntimeError, match="missing.obj"):
        mrmesh.load(tmp_path / "missing.obj")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 x\n")
    expected = cli_error("encode", str(bad), str(tmp_path / "out.mrm"))
    with pytest.raises(ValueError) as e:
        mrmesh.load(bad)
    assert str(e.value) == expected
