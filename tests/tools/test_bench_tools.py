"""The bench tools no CI step runs otherwise (bench/protocol_bench.py, side_by_side.py,
profile_layers.py): each runs at its smallest size and prints what its README says.

What they measure is not judged here (no test asserts on wall-clock time); that they run, and
that what they print adds up, is.
"""

import re
import subprocess
import sys

import pytest

from scripts.processes import PROJECT_DIR

pytestmark = pytest.mark.slow  # server processes, wrk, py-spy

RATE = r"(\d+) req/s \((\d+\.\d\d)\)"


def run(*args: str) -> str:
    done = subprocess.run(
        [sys.executable, "-m", *args],
        cwd=PROJECT_DIR,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


def test_protocol_bench_times_both_protocols_on_both_apps() -> None:
    out = run("bench.protocol_bench", "--rounds", "1")
    head = r"^(.+): uvicorn's httptools protocol [\d.]+ us/request, the service's"
    found = re.findall(head, out, re.M)
    assert found == ["bare ASGI app", "versor app"], out


def test_side_by_side_gives_each_tree_a_rate_and_the_first_a_ratio_of_one() -> None:
    out = run("bench.side_by_side", "first=.", "second=.", "--rounds", "1", "--connections", "2")
    lines = out.splitlines()
    assert [line.split(",")[0] for line in lines] == ["multiply", "health"], out
    for line in lines:
        (first, ratio), (second, _) = re.findall(RATE, line)
        assert ratio == "1.00", line
        assert int(first) > 0, line
        assert int(second) > 0, line
        assert re.search(r"first \d+ req/s .*, second \d+ req/s", line), line


def test_profile_layers_shares_add_up_to_all_samples() -> None:
    out = run("bench.profile_layers", "--seconds", "1")
    head, *rows = out.splitlines()
    assert re.match(r"multiply, wrk -c1: [\d,]+ req/s while sampled; [1-9]\d* samples", head), out
    shares = [float(m.group(1)) for row in rows if (m := re.search(r"([\d.]+) %$", row))]
    assert len(shares) == len(rows) >= 3, out
    assert sum(shares) == pytest.approx(100, abs=0.1 * len(shares)), out  # each rounded to 0.1
