"""Requests to a server, one new connection each and timed, and the checks of their answers
against the numerical core: a wrong answer fails the run before anything is measured."""

import http.client
import io
import time
from dataclasses import dataclass
from urllib.parse import urlsplit

import numpy as np
import numpy.typing as npt
import orjson

from scripts.harness.servers import ToolError
from scripts.processes import HOST

FloatArray = npt.NDArray[np.float64]

JSON = "application/json"
NPY = "application/x-npy"
PROBLEM = "application/problem+json"
AGREEMENT = 1e-12


@dataclass(frozen=True)
class Reply:
    status: int
    content_type: str
    body: bytes
    seconds: float

    def excerpt(self, limit: int = 300) -> str:
        return self.body[:limit].decode("utf-8", "replace")


class Client:
    """Requests to one server, each on a new connection, timing the whole round trip.

    A new connection per request costs a loopback TCP handshake (tens of microseconds, below
    the resolution that matters for batches) and spares the client from racing the server's
    keep-alive timeout while other paths take their turn.
    """

    def __init__(self, base_url: str, timeout: float = 600.0) -> None:
        parts = urlsplit(base_url)
        self.host, self.port = parts.hostname or HOST, parts.port or 80
        self.timeout = timeout

    def request(
        self,
        method: str,
        path: str,
        body: bytes | None = None,
        headers: dict[str, str] | None = None,
    ) -> Reply:
        conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)
        try:
            start = time.perf_counter()
            conn.request(method, path, body=body, headers=headers or {})
            response = conn.getresponse()
            data = response.read()
            seconds = time.perf_counter() - start
        finally:
            conn.close()
        return Reply(response.status, response.getheader("content-type", ""), data, seconds)

    def post(self, path: str, body: bytes, content_type: str = JSON, accept: str = "") -> Reply:
        headers = {"Content-Type": content_type} | ({"Accept": accept} if accept else {})
        return self.request("POST", path, body, headers)


def npy_bytes(array: npt.NDArray[np.generic]) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=False)
    return buffer.getvalue()


def unit_quaternion(rng: np.random.Generator, n: int | None = None) -> FloatArray:
    """One random unit quaternion (4,), or ``n`` of them (n, 4)."""
    q: FloatArray = rng.normal(size=4 if n is None else (n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return q


def check_close(what: str, got: FloatArray, expected: FloatArray) -> None:
    """A ToolError unless ``got`` is float64 of ``expected``'s shape and within 1e-12 of it."""
    if got.shape != expected.shape or got.dtype != np.float64:
        raise ToolError(
            f"{what}: got an array {got.dtype} {got.shape}, not float64 {expected.shape}"
        )
    error = float(np.max(np.abs(got - expected), initial=0.0))
    if not error <= AGREEMENT:
        raise ToolError(f"{what}: differs from the core's result by {error:.3g}")


def answer_array(what: str, reply: Reply, key: str) -> FloatArray:
    """Field ``key`` of a 200 JSON answer, or the array of a 200 .npy answer, as float64."""
    if reply.status != 200:
        raise ToolError(f"{what}: status {reply.status}: {reply.excerpt()}")
    if reply.content_type.startswith(NPY):
        array: FloatArray = np.load(io.BytesIO(reply.body), allow_pickle=False)
        return array
    document = orjson.loads(reply.body)
    if not isinstance(document, dict) or key not in document:
        raise ToolError(f"{what}: the answer has no {key}: {reply.excerpt()}")
    return np.asarray(document[key], dtype=np.float64)


def check_problem(
    what: str, reply: Reply, status: int, type_suffix: str, pointer: str | None
) -> None:
    """A ToolError unless ``reply`` is the problem document of ``status`` with that type and,
    unless ``pointer`` is None, exactly one error at ``pointer``."""
    document = orjson.loads(reply.body) if reply.content_type.startswith(PROBLEM) else {}
    if document.get("status") != status or not str(document.get("type")).endswith(type_suffix):
        raise ToolError(f"{what}: not the expected problem document: {reply.excerpt()}")
    pointers = [item.get("pointer") for item in document.get("errors", [])]
    if pointer is not None and pointers != [pointer]:
        raise ToolError(f"{what}: expected one error at {pointer!r}, got {pointers}")
