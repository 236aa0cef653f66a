"""scripts/processes.py: the ports the tools hand out, and when a server process counts as
ready."""

import sys
import threading
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from scripts.processes import HOST, ServerProcess, free_port


class _Ok(BaseHTTPRequestHandler):
    def do_GET(self) -> None:
        self.send_response(200)
        self.send_header("Content-Length", "0")
        self.end_headers()

    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture
def other_holder() -> Iterator[int]:
    """A port on which another server (not a process of the tool's) answers 200 to any GET."""
    server = ThreadingHTTPServer((HOST, 0), _Ok)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield server.server_address[1]
    finally:
        server.shutdown()
        server.server_close()


def _http_server(port: int) -> ServerProcess:
    argv = [sys.executable, "-m", "http.server", "--bind", HOST, str(port)]
    return ServerProcess("http.server", argv, port, {}, ready_path="/")


def test_no_port_is_handed_out_twice() -> None:
    # The kernel gives a port freed a moment ago to the next bind often enough that 500 binds
    # in a row repeat some (about 9 repeats expected of 14,000 odd ephemeral ports).
    ports = [free_port() for _ in range(500)]
    assert len(set(ports)) == len(ports)


def test_a_server_is_ready_once_it_answers_on_its_own_socket() -> None:
    port = free_port()
    with _http_server(port) as server:
        assert server.holds_port()


def test_another_process_answering_on_the_port_is_not_the_server_being_ready(
    other_holder: int,
) -> None:
    # Before, the other server's 200 counted, and the tool went on to measure it.
    failing = _http_server(other_holder)
    with pytest.raises(RuntimeError, match="exited during start-up") as failure, failing:
        pass
    assert "Address already in use" in str(failure.value)
