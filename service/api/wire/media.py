"""Media types: which one a request body is (415 otherwise), and which one to answer in (406).

JSON is ``application/json``; NumPy's file format is ``application/x-npy``. A response takes
the request's own format unless ``Accept`` prefers another that the route offers.
"""

import functools

from fastapi import Request

from service.api.contract.problems import NOT_ACCEPTABLE, UNSUPPORTED_MEDIA_TYPE, ProblemError

JSON = "application/json"
NPY = "application/x-npy"
_UTF8 = ("charset=utf-8", 'charset="utf-8"')


def request_media_type(request: Request, accepted: tuple[str, ...]) -> str:
    """The media type of the request body, one of ``accepted``; else a 415 problem."""
    return _body_media_type(request.headers.get("content-type"), accepted)


# Clients send the same few headers again and again: each is parsed once (the last 64 kept,
# refusals not at all).
@functools.lru_cache(maxsize=64)
def _body_media_type(header: str | None, accepted: tuple[str, ...]) -> str:
    offer = " or ".join(accepted)
    if header is None:
        raise ProblemError(
            UNSUPPORTED_MEDIA_TYPE,
            f"The request has no Content-Type; send {offer}.",
            headers={"Accept-Post": ", ".join(accepted)},
        )
    media_type, *params = (part.strip().lower() for part in header.split(";"))
    charset_ok = all(p.replace(" ", "") in _UTF8 for p in params)
    if media_type not in accepted or (params and (media_type != JSON or not charset_ok)):
        raise ProblemError(
            UNSUPPORTED_MEDIA_TYPE,
            f"Content-Type {header!r} is not supported here; send {offer}"
            + (" (optionally with charset=utf-8)." if JSON in accepted else "."),
            headers={"Accept-Post": ", ".join(accepted)},
        )
    return media_type


def _quality(media_range: str) -> tuple[str, float]:
    media_type, *params = (part.strip().lower() for part in media_range.split(";"))
    quality = 1.0
    for param in params:
        name, _, value = param.partition("=")
        if name.strip() == "q":
            try:
                quality = float(value)
            except ValueError:
                quality = 0.0
            if not 0 <= quality <= 1:  # also refuses nan
                quality = 0.0
    return media_type, quality


def response_media_type(request: Request, own: str, offered: tuple[str, ...]) -> str:
    """The media type to answer in: the ``offered`` one that ``Accept`` rates highest, the
    request's ``own`` winning ties; with no Accept header, ``own``. Else a 406 problem."""
    header = request.headers.get("accept")
    if not header:
        return own
    return _answer_media_type(header, own, offered)


@functools.lru_cache(maxsize=64)
def _answer_media_type(header: str, own: str, offered: tuple[str, ...]) -> str:
    ranges = [_quality(part) for part in header.split(",") if part.strip()]

    def rating(media_type: str) -> float:
        kind = media_type.split("/")[0]
        specific = [q for r, q in ranges if r == media_type]
        partial = [q for r, q in ranges if r == f"{kind}/*"]
        anything = [q for r, q in ranges if r == "*/*"]
        for qualities in (specific, partial, anything):
            if qualities:
                return max(qualities)
        return 0.0

    best = max(offered, key=lambda media_type: (rating(media_type), media_type == own))
    if rating(best) <= 0:
        raise ProblemError(
            NOT_ACCEPTABLE,
            f"This resource answers in {' or '.join(offered)}; Accept {header!r} allows none.",
        )
    return best
