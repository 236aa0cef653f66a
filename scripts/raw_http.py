"""HTTP/1.1 over a raw socket, for what an HTTP client library will not send: oversized and
malformed heads, bad framing, bytes one at a time, silence (tests and the attack run)."""

import json
import select
import socket
import time
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit


@dataclass(frozen=True)
class Answer:
    status: int
    headers: dict[str, str]
    body: bytes

    def problem(self) -> Any:
        """The body as a problem document (asserting the media type)."""
        assert self.headers.get("content-type") == "application/problem+json", self
        document = json.loads(self.body)
        assert document["status"] == self.status
        return document


def connect(base_url: str, timeout: float = 10) -> socket.socket:
    parts = urlsplit(base_url)
    assert parts.hostname is not None
    assert parts.port is not None
    return socket.create_connection((parts.hostname, parts.port), timeout=timeout)


def read_until_closed(sock: socket.socket) -> bytes:
    """Everything the server sends until it closes the connection (or the timeout)."""
    received = bytearray()  # grows in place: a large answer is not copied once per read
    try:
        while chunk := sock.recv(1 << 20):
            received += chunk
    except ConnectionResetError:
        pass  # closed with unread bytes of ours in its buffer: what it sent still counts
    return bytes(received)


def parse(raw: bytes) -> Answer:
    """The first response in ``raw`` (skipping any 100 Continue)."""
    answer = parse_or_none(raw)
    assert answer is not None, "the server closed the connection without an answer"
    return answer


def parse_or_none(raw: bytes) -> Answer | None:
    """The first response in ``raw`` (skipping any 100 Continue), None if there is none."""
    while raw.startswith(b"HTTP/1.1 100"):
        raw = raw.split(b"\r\n\r\n", 1)[1]
    head, _, body = raw.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    if not lines[0].startswith("HTTP/1.") or lines[0].count(" ") < 1:
        return None
    headers = {}
    for line in lines[1:]:
        name, _, value = line.partition(":")
        headers[name.strip().lower()] = value.strip()
    length = int(headers.get("content-length", len(body)))
    return Answer(int(lines[0].split(" ", 2)[1]), headers, body[:length])


def exchange(base_url: str, *pieces: bytes, pause: float = 0.0, timeout: float = 10) -> Answer:
    """Send ``pieces`` (``pause`` seconds apart) on a new connection; the answer, read until
    the server closes the connection."""
    with connect(base_url, timeout) as sock:
        try:
            for piece in pieces:
                sock.sendall(piece)
                time.sleep(pause)
        except (BrokenPipeError, ConnectionResetError):
            pass  # the server refused before we were done: its answer is what counts
        return parse(read_until_closed(sock))


def trickle(sock: socket.socket, data: bytes, pause: float) -> int:
    """Send ``data`` a byte at a time, ``pause`` seconds apart, until the server answers or
    closes; the number of bytes sent."""
    sent = 0
    try:
        for byte in data:
            sock.sendall(bytes([byte]))
            sent += 1
            readable, _, _ = select.select([sock], [], [], pause)
            if readable:  # an answer, or the close: the server is done with the head
                break
    except (BrokenPipeError, ConnectionResetError):
        pass
    return sent


def unread_by_server(sockets: list[socket.socket]) -> int:
    """The bytes the server has not yet read of what ``sockets`` (connected on 127.0.0.1)
    sent: the receive queues of the server's ends, from /proc/net/tcp (Linux)."""
    ends = {(_hex_address(s.getpeername()), _hex_address(s.getsockname())) for s in sockets}
    unread = 0
    with open("/proc/net/tcp") as table:
        next(table)
        for line in table:
            fields = line.split()
            if (fields[1], fields[2]) in ends:
                unread += int(fields[4].split(":")[1], 16)
    return unread


def _hex_address(address: tuple[str, int]) -> str:
    host, port = address
    return f"{socket.inet_aton(host)[::-1].hex().upper()}:{port:04X}"


def request(
    target: str = "/health",
    method: str = "GET",
    headers: list[tuple[str, str]] | None = None,
    body: bytes = b"",
    version: str = "HTTP/1.1",
) -> bytes:
    """A request head (and body) as bytes; Host and Connection: close unless ``headers`` is
    given, which then says everything."""
    if headers is None:
        headers = [("Host", "versor.test"), ("Connection", "close")]
    lines = [f"{method} {target} {version}", *(f"{n}: {v}" for n, v in headers)]
    return ("\r\n".join(lines) + "\r\n\r\n").encode("latin-1") + body
