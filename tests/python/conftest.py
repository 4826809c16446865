"""Shared fixtures of the Python module's tests (run by ctest, tests/python/CMakeLists.txt).

PYTHONPATH points at the build tree's python/ folder; MRMESH_CLI is the CLI built beside it,
MRMESH_DATA the repository's data/ folder. The meshes are small: data/cat_head.obj (248
triangles) encodes in well under a second.
"""
import os
import subprocess

import numpy as np
import pytest

import mrmesh

DATA = os.environ.get("MRMESH_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
CLI = os.environ.get("MRMESH_CLI", "mrmesh")
CAT = os.path.join(DATA, "cat_head.obj")
EPS = {"eps1": "1%", "eps2": "0.5%"}


def run_cli(*args, check=True):
    """The CLI's exit code, stdout and stderr."""
    p = subprocess.run([CLI, "--quiet", *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"mrmesh {' '.join(args)} failed: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The CLI's error message without its "mrmesh: " prefix (it must fail)."""
    code, _, err = run_cli(*args, check=False)
    assert code != 0, f"mrmesh {' '.join(args)} succeeded"
    line = err.strip().splitlines()[-1]
    assert line.startswith("mrmesh: ")
    return line[len("mrmesh: "):]


def write_obj(path, vertices, faces):
    with open(path, "w") as f:
        for v in vertices:
            f.write("v %r %r %r\n" % tuple(float(x) for x in v))
        for t in faces:
            f.write("f %d %d %d\n" % tuple(int(i) + 1 for i in t))


@pytest.fixture(scope="session")
def cat():
    return mrmesh.load(CAT)


@pytest.fixture(scope="session")
def cat_data(cat):
    vertices, faces = cat
    return mrmesh.encode(vertices, faces, **EPS, name="cat_head.obj")


def point_triangle_distances(points, a, b, c):
    """Distance from each point to the nearest of the triangles (a[k], b[k], c[k]) (Ericson,
    Real-Time Collision Detection §5.1.5: the Voronoi regions in his order, the earliest
    winning, so they are assigned here from the last to the first), exact up to rounding."""
    best = np.full(len(points), np.inf)
    for start in range(0, len(a), 256):
        A, B, C = (x[start:start + 256][None, :, :] for x in (a, b, c))
        P = points[:, None, :]
        ab, ac, ap = B - A, C - A, P - A
        d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
        bp = P - B
        d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
        cp = P - C
        d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        denom = va + vb + vc
        with np.errstate(divide="ignore", invalid="ignore"):
            v = vb / denom
            w = vc / denom
        q = A + ab * v[..., None] + ac * w[..., None]  # inside the face
        def put(mask, value):
            nonlocal q
            q = np.where(mask[..., None], value, q)
        with np.errstate(divide="ignore", invalid="ignore"):
            put((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),
                B + ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[..., None] * (C - B))
            put((vb <= 0) & (d2 >= 0) & (d6 <= 0), A + (d2 / (d2 - d6))[..., None] * ac)
            put((d6 >= 0) & (d5 <= d6), np.broadcast_to(C, q.shape))
            put((vc <= 0) & (d1 >= 0) & (d3 <= 0), A + (d1 / (d1 - d3))[..., None] * ab)
        put((d3 >= 0) & (d4 <= d3), np.broadcast_to(B, q.shape))
        put((d1 <= 0) & (d2 <= 0), np.broadcast_to(A, q.shape))
        best = np.minimum(best, np.sqrt(((P - q) ** 2).sum(-1)).min(axis=1))
    return best


def distance_to_mesh(points, vertices, faces):
    return point_triangle_distances(points, vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]])
