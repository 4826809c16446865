"""The Python module in a few lines: load a mesh, encode it, look at the file's checkpoint
table, and decode levels of detail by tolerance, triangle budget and bytes received.

    PYTHONPATH=build/python python3 examples/encode_decode.py data/cat_head.obj
(or, after `cmake --install build --prefix P`, PYTHONPATH=P/lib/python3.11/dist-packages)
"""
import sys

import numpy as np

import mrmesh


def main(path):
    print(f"mrmesh {mrmesh.__version__} from {mrmesh.__file__}")
    vertices, faces = mrmesh.load(path)  # cleaned as the encoder cleans
    print(f"{path}: {len(vertices)} vertices, {len(faces)} triangles")

    data, stats = mrmesh.encode(vertices, faces, eps1="1%", eps2="0.5%", return_stats=True)
    print(f"encoded: {len(data)} bytes, {stats['base_faces']} base faces, level {stats['level']}, "
          f"bound {stats['eps_bound']:.4g}")

    table = mrmesh.info(data)["checkpoints"]
    print(f"{len(table)} checkpoints, bounds {table[0]['error_bound']:.4g} .. {table[-1]['error_bound']:.4g}")

    # Coarse to fine: by tolerance (a percentage of the diagonal, or an absolute length),
    # by triangle budget, and by the bytes received so far.
    for request in ({"tolerance": "5%"}, {"tolerance": 0.05}, {"faces": 1000}, {"bytes": len(data) // 2}, {}):
        v, f, bound = mrmesh.decode(data, **request)
        assert np.isfinite(v).all() and f.max() < len(v)
        print(f"  decode({request}): {len(f)} triangles, error bound {bound:.4g}")
    print("ok")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/cat_head.obj")
