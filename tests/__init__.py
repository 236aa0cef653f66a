import pytest

# The checks of tests/support/ report their operands on failure, as a test's own asserts do.
pytest.register_assert_rewrite("tests.support")
