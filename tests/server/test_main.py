"""``python -m service`` starts a real server that honours the VERSOR_* settings and flags."""

import os
import signal
import subprocess
import sys

import httpx
import pytest

from scripts.processes import free_port
from service.settings import Settings
from tests.support.processes import running, wait_healthy


@pytest.mark.slow  # a server process of its own
def test_port_and_settings_come_from_the_environment_and_sigterm_stops_cleanly() -> None:
    port = free_port()
    env = {"VERSOR_PORT": str(port), "VERSOR_UNIT_TOLERANCE": "0.25", "VERSOR_LOG_LEVEL": "info"}
    with running([], env) as process:
        assert wait_healthy(port).json()["status"] == "ok"
        loose = httpx.post(
            f"http://127.0.0.1:{port}/v1/rotations/to-matrix", json={"quaternion": [1.2, 0, 0, 0]}
        )
        assert loose.status_code == 200
        process.send_signal(signal.SIGTERM)
        # uvicorn shuts down gracefully, then re-raises the signal it caught, as it should
        assert process.wait(timeout=15) == -signal.SIGTERM
        assert process.stdout is not None
        log = process.stdout.read().decode()
        assert "Waiting for application shutdown" in log or "Finished server process" in log
        assert "Traceback" not in log


@pytest.mark.slow  # a server process of its own
def test_port_flag_overrides_the_environment() -> None:
    flag_port, env_port = free_port(), free_port()
    with running(["--host", "127.0.0.1", "--port", str(flag_port)], {"VERSOR_PORT": str(env_port)}):
        assert wait_healthy(flag_port).status_code == 200
        with pytest.raises(httpx.TransportError):
            httpx.get(f"http://127.0.0.1:{env_port}/health", timeout=1)


@pytest.mark.slow  # a server process of its own
def test_a_bad_setting_exits_2_with_one_line_per_bad_variable() -> None:
    env = {**os.environ, "VERSOR_UNIT_TOLERANCE": "abc", "VERSOR_MAX_HEADERS": "0"}
    done = subprocess.run(
        [sys.executable, "-m", "service"], env=env, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 2
    assert done.stdout == ""
    lines = done.stderr.splitlines()
    assert len(lines) == 2, done.stderr
    assert lines[0].startswith("python -m service: VERSOR_UNIT_TOLERANCE='abc': ")
    assert "valid number" in lines[0]
    assert lines[1] == (
        "python -m service: VERSOR_MAX_HEADERS='0': Input should be greater than or equal to 1"
    )


def test_invalid_setting_is_refused_at_start(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("VERSOR_UNIT_TOLERANCE", "-1")
    with pytest.raises(ValueError, match="unit_tolerance"):
        Settings()


def test_defaults_are_the_documented_ones() -> None:
    settings = Settings()
    assert (settings.host, settings.port) == ("127.0.0.1", 8000)
    assert settings.unit_tolerance == settings.matrix_tolerance == 1e-6
    assert settings.max_items == 1_000_000
    assert settings.max_body_bytes == 64 * 1024 * 1024
    assert settings.log_level == "info"


def test_a_variable_that_is_no_setting_is_named_with_the_closest_setting() -> None:
    from service.__main__ import unknown_variables

    environ = {"VERSOR_PROT": "9001", "VERSOR_PORT": "1", "VERSOR_REPLICAS": "3", "HOME": "/"}
    assert unknown_variables(environ) == [
        "VERSOR_PROT is not a setting, so it is ignored; did you mean VERSOR_PORT?"
    ]
    assert unknown_variables({"VERSOR_COLOUR": "blue"}) == [
        "VERSOR_COLOUR is not a setting, so it is ignored (see the README's settings table)"
    ]


@pytest.mark.slow  # a server process of its own
def test_a_port_in_use_stops_the_server_with_one_line_naming_it() -> None:
    import socket

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        done = subprocess.run(
            [sys.executable, "-m", "service", "--port", str(port)],
            env={**os.environ, "VERSOR_PROT": "1"},
            capture_output=True,
            text=True,
            timeout=60,
        )
    assert done.returncode == 1
    lines = done.stderr.strip().splitlines()
    assert lines == [
        "python -m service: warning: VERSOR_PROT is not a setting, so it is ignored; "
        "did you mean VERSOR_PORT?",
        f"python -m service: port {port} on 127.0.0.1 is in use (another server?); stop it, "
        "or serve elsewhere with VERSOR_PORT=... or --port ...",
    ]
