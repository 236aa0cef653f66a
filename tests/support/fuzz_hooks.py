"""schemathesis hooks: bodies for the media type JSON Schema cannot describe.

The spec can only say that an application/x-npy body is a string; random strings would all be
400s and exercise nothing. This makes real .npy files of the shapes the batch routes take (and
of shapes they do not), with unit quaternions in the leading columns half the time.
"""

import io

import numpy as np
import schemathesis
from hypothesis import strategies as st

SHAPES = [(3,), (4,), (7,), (8,), (3, 3), (5,), (6,), (10,), (14,), (4, 4)]


@st.composite
def npy_files(draw: st.DrawFn) -> bytes:
    rows = draw(st.integers(min_value=0, max_value=8))
    shape = draw(st.sampled_from(SHAPES))
    dtype = draw(st.sampled_from(["<f8", ">f8", "<f4"]))
    seed = draw(st.integers(min_value=0, max_value=2**32 - 1))
    values = np.random.default_rng(seed).normal(size=(rows, *shape))
    if draw(st.booleans()) and shape[0] >= 4 and len(shape) == 1:
        quaternions = values[:, :4]
        quaternions /= np.linalg.norm(quaternions, axis=1, keepdims=True)
    stream = io.BytesIO()
    np.save(stream, values.astype(dtype), allow_pickle=False)
    return stream.getvalue()


schemathesis.openapi.media_type("application/x-npy", npy_files())
