"""encode and decode release the GIL: two threads are inside them at the same time.

The extension's test hook _test_rendezvous(2) makes each call wait, after it has released
the GIL, until two calls are inside at once (10 s at most), and counts the calls that met.
Had a call kept the GIL, the other thread could not have entered, and neither would meet."""
import threading

import numpy as np

import mrmesh
from mrmesh import _mrmesh
from conftest import EPS


def run_in_two_threads(call):
    results, errors = [None, None], []

    def work(k):
        try:
            results[k] = call()
        except Exception as e:  # reported below
            errors.append(e)

    _mrmesh._test_rendezvous(2)
    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    try:
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        met = _mrmesh._test_rendezvous(0)
    assert not errors, errors
    return results, met


def test_two_threads_decode_at_once(cat_data):
    alone = mrmesh.decode(cat_data, uniform=True)
    (a, b), met = run_in_two_threads(lambda: mrmesh.decode(cat_data, uniform=True))
    assert met == 2
    for r in (a, b):
        assert np.array_equal(r[0], alone[0]) and np.array_equal(r[1], alone[1]) and r[2] == alone[2]


def test_two_threads_encode_at_once(cat, cat_data):
    vertices, faces = cat
    (a, b), met = run_in_two_threads(lambda: mrmesh.encode(vertices, faces, **EPS, name="cat_head.obj"))
    assert met == 2
    assert a == b == cat_data
