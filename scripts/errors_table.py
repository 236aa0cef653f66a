"""Print the README's table of bad requests, built from the catalogue the tests send.

tests/support/errors.py holds one row per kind of bad request with the exact status and
errors it must get; the README shows the same rows (a test checks they agree). Run it after
changing the catalogue (``--write`` puts the table between the README's markers).
"""

import sys
from pathlib import Path

from tests.support.errors import CATALOGUE

BEGIN = "<!-- errors table: python -m scripts.errors_table --write -->"
END = "<!-- end of errors table -->"


def table() -> str:
    lines = ["| bad request | status | pointer and message (or detail) |", "|---|---|---|"]
    for bad in sorted(CATALOGUE, key=lambda bad: bad.status):
        if bad.errors:
            what = "; ".join(
                f"`{pointer or '(body)'}` {message}" for pointer, message in bad.errors
            )
        else:
            what = f"detail: …{bad.detail}…" if bad.detail else "(detail names the problem)"
        escaped = what.replace("|", "\\|")  # a literal | inside a Markdown table cell
        lines.append(f"| {bad.name} | {bad.status} | {escaped} |")
    lines += [f"| {name} | {status} | {what} |" for name, status, what in ELSEWHERE]
    return "\n".join([BEGIN, *lines, END])


# Rows whose tests need a server with other settings, or a large body (tests/api/test_errors.py).
ELSEWHERE = [
    ("a body over VERSOR_MAX_BODY_BYTES", 413, "detail: the limit, in bytes; refused unread"),
    ("a field over VERSOR_MAX_ITEMS items", 413, "`/points` 11 items, limit 10"),
    ("100 000 bad items", 422, "the first 50 errors, `error_count` 100000"),
    ("an unknown path", 404, "detail: there is no resource at the path"),
    ("a method the path does not take", 405, "detail: the method and the path; `Allow` header"),
    ("an Accept the route cannot serve", 406, "detail: the media types it answers in"),
    ("a body slower than VERSOR_BODY_TIMEOUT", 408, "detail: the timeout"),
    ("over VERSOR_MAX_CONCURRENCY in flight", 503, "detail: the limit; `Retry-After: 1`"),
    (
        "a CORS preflight from an origin VERSOR_CORS_ORIGINS does not list, for a method the "
        "path does not take or with a header not allowed",
        403,
        "detail: what was refused",
    ),
    # Answered by the HTTP protocol itself (service/protocol.py; tests/server/test_protocol.py)
    ("a malformed request line or header, bad framing", 400, "detail: what the parser refused"),
    ("a Transfer-Encoding in an HTTP/1.0 request", 400, "detail: faulty framing (RFC 9112 6.1)"),
    (
        "no Host (HTTP/1.1), two Host lines or values, or a Host not host[:port]",
        400,
        "detail: the Host rule, and what breaks it",
    ),
    (
        "a trailing slash, other case, a misspelt name",
        404,
        "detail: there is no resource at the path; the resource it likely meant (no redirect)",
    ),
    ("a head slower than VERSOR_HEADER_TIMEOUT", 408, "detail: the timeout; then closed"),
    ("a target over VERSOR_MAX_REQUEST_LINE_BYTES", 414, "detail: the limit"),
    (
        "a header over VERSOR_MAX_HEADER_LINE_BYTES, VERSOR_MAX_HEADER_BYTES or VERSOR_MAX_HEADERS",
        431,
        "detail: the limit",
    ),
    ("a Transfer-Encoding other than chunked", 501, "detail: the coding"),
    ("an HTTP version other than 1.1 and 1.0 (2.0, 0.9)", 505, "detail: the version"),
    ("in flight at the VERSOR_SHUTDOWN_TIMEOUT deadline", 503, "type `shutting-down`"),
    ("a random count over VERSOR_MAX_ITEMS", 422, "`/count` count 11 is over the limit of 10"),
    (
        "a group over VERSOR_MAX_ITEMS rotations",
        422,
        "`/group` D6 has 12 rotations, over the limit of 10",
    ),
    (
        "a cubic spline whose rates do not settle",
        422,
        "`/rotations` keyframes too far apart for a cubic spline",
    ),
]


README = Path(__file__).resolve().parent.parent / "README.md"


def write(readme: Path = README) -> None:
    """Replace the table between the README's markers."""
    text = readme.read_text()
    start, end = text.index(BEGIN), text.index(END) + len(END)
    readme.write_text(text[:start] + table() + text[end:])


if __name__ == "__main__":
    if "--write" in sys.argv[1:]:
        write()
    else:
        print(table())
