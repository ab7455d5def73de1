# Writes the small .npy files of the CLI tests (tests/cli/npy/). They are checked in, so the
# tests need no Python; rerun this (with numpy) only to change them:
#   /usr/bin/python3 tests/cli/make_npy.py
import os

import numpy as np

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "npy")
os.makedirs(here, exist_ok=True)
# The rows of vector_ok.csv (q[0], q[1], grip of vector_spec.tltl), exact in float32 too.
rows = [[0.25, 0.5, 50.0], [0.5, 0.75, 20.0]]
np.save(os.path.join(here, "vector_ok.npy"), np.array(rows, dtype="<f8"))
np.save(os.path.join(here, "vector_ok_f4_big_fortran.npy"),
        np.asfortranarray(np.array(rows, dtype=">f4")))
np.save(os.path.join(here, "bad_dtype.npy"), np.array([[1, 2, 3]], dtype="<i8"))
np.save(os.path.join(here, "bad_1d.npy"), np.array([0.25, 0.5, 50.0]))
np.save(os.path.join(here, "bad_width.npy"), np.zeros((2, 4)))
np.save(os.path.join(here, "bad_nan.npy"), np.array([[0.25, 0.5, 50.0], [0.5, np.nan, 20.0]]))
with open(os.path.join(here, "vector_ok.npy"), "rb") as f:
    whole = f.read()
with open(os.path.join(here, "truncated.npy"), "wb") as f:
    f.write(whole[:-5])
