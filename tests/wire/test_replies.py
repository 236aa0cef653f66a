"""Writing answers (service/api/wire/replies.py): a JSON answer written a block of rows at a
time is byte for byte what orjson writes of the whole document, and orjson is never given
more than a block of a long array at once."""

from types import SimpleNamespace
from typing import Any
from unittest import mock

import numpy as np
import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from service.api.wire import replies
from service.api.wire.replies import Answer, json_document, render
from tests.support.formats import read_npy
from tests.support.hypothesis_profiles import examples

pytestmark = pytest.mark.contract

FLOATS = hnp.arrays(
    np.float64,
    st.tuples(st.integers(0, 30)).flatmap(
        lambda n: st.sampled_from([n, (*n, 3), (*n, 4), (*n, 3, 3), (*n, 1, 2)])
    ),
    elements=st.one_of(
        st.floats(allow_nan=False, allow_infinity=False),
        st.sampled_from([-0.0, 5e-324, 1.7976931348623157e308, 0.1]),
    ),
)
FIELDS = st.dictionaries(
    st.sampled_from(["quaternion", "angles", "gimbal_lock", "rssd"]),
    st.one_of(
        FLOATS,
        hnp.arrays(np.bool_, st.integers(0, 30)),
        st.floats(allow_nan=False, allow_infinity=False),
        st.booleans(),
    ),
    max_size=3,
)


@settings(max_examples=examples(300), deadline=None)
@given(document=FIELDS, rows=st.integers(1, 8))
def test_json_in_blocks_is_orjsons_whole_document(document: dict[str, Any], rows: int) -> None:
    with mock.patch.object(replies, "ENCODE_ROWS", rows):
        written = json_document(document)
    assert written == orjson.dumps(document, option=orjson.OPT_SERIALIZE_NUMPY)


def test_orjson_is_given_one_block_of_a_long_array_at_a_time(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    matrices = np.random.default_rng(2).normal(size=(3 * replies.ENCODE_ROWS + 5, 3, 3))
    given: list[Any] = []

    def dumps(value: Any, option: int | None = None) -> bytes:
        given.append(value)
        return orjson.dumps(value, option=option)

    monkeypatch.setattr(
        replies,
        "orjson",
        SimpleNamespace(
            dumps=dumps, **{name: getattr(orjson, name) for name in ("OPT_SERIALIZE_NUMPY",)}
        ),
    )
    response = render(
        Answer(single=False, matrix=matrices), "application/json", "wxyz", frozenset()
    )
    assert bytes(response.body) == orjson.dumps(
        {"matrix": matrices}, option=orjson.OPT_SERIALIZE_NUMPY
    )
    arrays = [value for value in given if isinstance(value, np.ndarray)]
    assert len(arrays) == 4
    assert max(len(value) for value in arrays) == replies.ENCODE_ROWS


@pytest.mark.parametrize("rows", [0, 1, 5])
def test_a_npy_answer_of_several_fields_is_their_columns_side_by_side(rows: int) -> None:
    rng = np.random.default_rng(rows)
    rotation, translation = rng.normal(size=(rows, 4)), rng.normal(size=(rows, 3))
    answer = Answer(single=False, rotation=rotation, translation=translation)
    response = render(answer, "application/x-npy", "xyzw", frozenset({"rotation"}))
    array = read_npy(bytes(response.body))
    assert array.shape == (rows, 7)
    assert np.array_equal(array, np.concatenate([rotation[:, [1, 2, 3, 0]], translation], axis=1))
