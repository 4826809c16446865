"""mrmesh: compressed multiresolution triangle meshes (Eck et al., SIGGRAPH 95).

    vertices, faces = mrmesh.load("bunny.ply")           # any format `mrmesh convert` reads
    data = mrmesh.encode(vertices, faces, eps1="0.5%", eps2="0.7%")   # the .mrm file's bytes
    v, f, bound = mrmesh.decode(data, tolerance="1%")      # a level of detail and its bound
    mrmesh.info(data)["checkpoints"]                       # as `mrmesh info --json`

Tolerances (eps1, eps2, tolerance) are what the CLI takes: a number is an absolute length in
the mesh's units, a string such as "1%" a percentage of the bounding-box diagonal (a plain
string number is absolute too). encode and decode release the GIL, so threads run them in
parallel. Errors raise ValueError when the input or an argument is at fault, RuntimeError
otherwise (a mesh the encoder cannot remesh within eps1, an I/O error), with the CLI's
messages. See docs/library.md.
"""

import json as _json
import numbers as _numbers
import operator as _operator
import os as _os

import numpy as _np

from . import _mrmesh

__version__ = _mrmesh.__version__
__all__ = ["encode", "decode", "info", "load", "__version__"]


def _length(value, name):
    """A tolerance as the CLI's text: strings pass, numbers become their exact repr."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{name} must be a number or a string like '1%', not {type(value).__name__}")
    return repr(float(value))


def _count(value, name):
    try:
        n = _operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, not {type(value).__name__}") from None
    if n < 0:
        raise ValueError(f"{name} must be non-negative, not {n}")
    return n


def _vertex_array(vertices):
    a = _np.asarray(vertices)
    if a.dtype.kind not in "fiu":
        raise ValueError(f"vertices must be an (n, 3) array of numbers, not dtype {a.dtype}")
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"vertices must be an (n, 3) array, not shape {a.shape}")
    return _np.ascontiguousarray(a, dtype=_np.float64)


def _face_array(faces):
    a = _np.asarray(faces)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"faces must be an (m, 3) array, not shape {a.shape}")
    if a.size == 0:
        return _np.zeros((0, 3), dtype=_np.uint32)
    if a.dtype.kind not in "iu":
        raise ValueError(f"faces must be an (m, 3) array of integers, not dtype {a.dtype}")
    low, high = int(a.min()), int(a.max())
    if low < 0:
        raise ValueError(f"faces: vertex index {low} is negative")
    if high > 0xFFFFFFFF:
        raise ValueError(f"faces: vertex index {high} does not fit 32 bits")
    return _np.ascontiguousarray(a, dtype=_np.uint32)


def encode(vertices, faces, eps1="0.5%", eps2="0.7%", *, wavelet="lifted", sampling="hybrid",
           max_level=7, feature_angle="off", knots="fit", name="", progress=None, return_stats=False):
    """Encode a triangle mesh as .mrm bytes, as `mrmesh encode` does (same bytes for the same
    mesh, options and name).

    vertices: (n, 3) numbers; faces: (m, 3) integer vertex indices, counter-clockwise. The mesh
    is cleaned first (welded, repaired, oriented), as the CLI cleans it.
    eps1, eps2: remeshing and compression tolerances (number: absolute; "0.5%": of the diagonal).
    wavelet: "lifted" or "lazy"; sampling: "hybrid", "param" or "geom"; max_level: 0..12;
    feature_angle: "off" or degrees in (0, 180); knots: "fit" (the remesh's vertices may leave
    the surface where that lowers the exact error) or "interpolate" (every vertex on the input
    surface, as Eck et al. place them); name: stored in the file.
    progress: called with each stage's name as it starts; returning False cancels
    (RuntimeError). Ctrl-C also cancels at the next stage.
    return_stats: also return the dict `mrmesh encode --stats` writes (without "input" and
    "peak_memory_bytes"), as (bytes, stats).
    """
    v = _vertex_array(vertices)
    f = _face_array(faces)
    if isinstance(max_level, bool) or not isinstance(max_level, _numbers.Integral):
        raise TypeError(f"max_level must be an integer, not {type(max_level).__name__}")
    angle = feature_angle if isinstance(feature_angle, str) else _length(feature_angle, "feature_angle")
    data, stats = _mrmesh.encode(v, f, _length(eps1, "eps1"), _length(eps2, "eps2"), str(wavelet),
                                 str(sampling), int(max_level), angle, str(knots), str(name), progress)
    return (data, _json.loads(stats)) if return_stats else data


def decode(data, tolerance=None, faces=None, level=None, bytes=None, uniform=False):
    """Decode a level of detail of .mrm bytes, as `mrmesh decode` does.

    At most one of: tolerance (the first checkpoint whose bound meets it; number or "1%"),
    faces (the last checkpoint with at most this many triangles), level (the uniform mesh K^level
    with all coefficients below it), bytes (only the first N bytes, a partial stream). None of
    them: the whole file. uniform: the uniform mesh of the deepest level instead of the
    adaptive one.

    Returns (vertices, faces, error_bound): (n, 3) float64, (m, 3) uint32 counter-clockwise,
    and the distance bound to the original mesh in its units.
    """
    chosen = [n for n, v in (("level", level), ("tolerance", tolerance), ("faces", faces), ("bytes", bytes))
              if v is not None]
    if len(chosen) > 1:
        raise ValueError(f"{chosen[0]} excludes {chosen[1]}: give at most one of level, tolerance, faces and bytes")
    if level is not None and (isinstance(level, bool) or not isinstance(level, _numbers.Integral)):
        raise TypeError(f"level must be an integer, not {type(level).__name__}")
    return _mrmesh.decode(data,
                          None if tolerance is None else _length(tolerance, "tolerance"),
                          None if faces is None else _count(faces, "faces"),
                          None if level is None else int(level),
                          None if bytes is None else _count(bytes, "bytes"),
                          bool(uniform))


def info(data):
    """What `mrmesh info --json` prints about .mrm bytes, as a dict."""
    return _json.loads(_mrmesh.info_json(data))


def load(path):
    """Read a mesh file (.obj .ply .off .stl .gltf .glb .drc) and clean it as the encoder does.

    Returns (vertices, faces): (n, 3) float64 and (m, 3) uint32. The reader's warnings (input
    it tolerated) are issued as Python warnings.
    """
    return _mrmesh.load(_os.fspath(path))
