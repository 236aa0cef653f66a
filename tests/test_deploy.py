"""deploy/: the Compose project and its HAProxy agree with each other, with the image and with
what ``make scale-test`` shows them doing; scripts/check_kubernetes.py catches manifests that
break the same promises."""

import re
import shutil
from pathlib import Path
from typing import Any

import pytest
import yaml  # type: ignore[import-untyped]

from load.traffic import BATCH_POINTS, build_kinds
from scripts import check_kubernetes

ROOT = Path(__file__).resolve().parent.parent
DEPLOY = ROOT / "deploy"


def seconds(value: str) -> float:
    """A Compose or HAProxy duration ("15s", "500ms", "1m", or a bare number of seconds)."""
    match = re.fullmatch(r"(\d+(?:\.\d+)?)(ms|s|m)?", str(value))
    assert match, f"not a duration: {value!r}"
    number, unit = float(match[1]), match[2] or "s"
    return number * {"ms": 0.001, "s": 1, "m": 60}[unit]


def default_of(value: Any) -> str:
    """The default of a Compose interpolation such as ${VERSOR_REPLICAS:-3}, or the value."""
    match = re.fullmatch(r"\$\{\w+:-([^}]*)\}", str(value))
    return match[1] if match else str(value)


@pytest.fixture(scope="module")
def compose() -> dict[str, Any]:
    document: dict[str, Any] = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    return document


@pytest.fixture(scope="module")
def haproxy() -> dict[str, list[list[str]]]:
    """haproxy.cfg's directives by section ("global", "defaults", "backend versor", ...)."""
    sections: dict[str, list[list[str]]] = {}
    current: list[list[str]] = []
    for raw in (DEPLOY / "haproxy" / "haproxy.cfg").read_text().splitlines():
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        words = line.split()
        if not raw.startswith((" ", "\t")):
            current = sections.setdefault(" ".join(words), [])
        else:
            current.append(words)
    return sections


def directive(section: list[list[str]], *keyword: str) -> list[str]:
    """The words after the one directive that starts with ``keyword``."""
    found = [words[len(keyword) :] for words in section if tuple(words[: len(keyword)]) == keyword]
    assert len(found) == 1, f"{' '.join(keyword)}: {len(found)} directives"
    return found[0]


def image_port() -> int:
    return int(re.findall(r"^EXPOSE\s+(\d+)\s*$", (ROOT / "Dockerfile").read_text(), re.M)[-1])


def test_compose_runs_three_replicas_of_the_image_by_default(compose: dict[str, Any]) -> None:
    versor = compose["services"]["versor"]
    assert versor["build"] == {"context": "..", "dockerfile": "Dockerfile"}
    assert versor["deploy"]["mode"] == "replicated"
    assert default_of(versor["deploy"]["replicas"]) == "3"
    assert versor["expose"] == [str(image_port())]
    assert "ports" not in versor, "replicas are reached through the balancer only"


def test_only_the_balancer_is_published_and_on_loopback(compose: dict[str, Any]) -> None:
    ports = compose["services"]["balancer"]["ports"]
    assert ports
    assert all(str(port).startswith("127.0.0.1:") for port in ports)


def test_the_shutdown_timeouts_nest(
    compose: dict[str, Any], haproxy: dict[str, list[list[str]]]
) -> None:
    versor, balancer = compose["services"]["versor"], compose["services"]["balancer"]
    shutdown = float(versor["environment"]["VERSOR_SHUTDOWN_TIMEOUT"])
    # A stopped replica finishes its requests before its container is killed ...
    assert shutdown < seconds(versor["stop_grace_period"])
    # ... and HAProxy waits for those answers instead of cutting them.
    (server_timeout,) = directive(haproxy["defaults"], "timeout", "server")
    assert shutdown < seconds(server_timeout)
    # A stopped HAProxy drains its own requests before its container is killed, and the
    # soft stop (SIGUSR1) is what its image's stop signal sends.
    (hard_stop,) = directive(haproxy["global"], "hard-stop-after")
    assert seconds(hard_stop) < seconds(balancer["stop_grace_period"])
    dockerfile = (DEPLOY / "haproxy" / "Dockerfile").read_text()
    assert re.search(r"^STOPSIGNAL SIGUSR1$", dockerfile, re.M)


def test_haproxy_checks_ready_and_finds_every_replica(
    compose: dict[str, Any], haproxy: dict[str, list[list[str]]]
) -> None:
    backend = haproxy["backend versor"]
    assert directive(backend, "http-check", "send") == ["meth", "GET", "uri", "/ready"]
    assert directive(backend, "http-check", "expect") == ["status", "200"]
    defaults = [word for words in backend if words[0] == "default-server" for word in words]
    assert "check" in defaults
    slots, address = directive(backend, "server-template", "versor")
    low, high = (int(n) for n in slots.split("-"))
    host, port = address.split(":")
    assert host == "versor"
    assert host in compose["services"]
    assert int(port) == image_port()
    assert high - low + 1 >= int(default_of(compose["services"]["versor"]["deploy"]["replicas"]))
    frontend = haproxy["frontend versor"]
    published = {p.rsplit(":", 1)[1] for p in compose["services"]["balancer"]["ports"]}
    assert directive(frontend, "bind")[0].lstrip(":") in published


def test_haproxy_retries_failed_requests_on_another_replica(
    haproxy: dict[str, list[list[str]]],
) -> None:
    defaults = haproxy["defaults"]
    retry_on = directive(defaults, "retry-on")
    assert {"conn-failure", "empty-response"} <= set(retry_on)
    assert int(directive(defaults, "retries")[0]) >= 1
    assert directive(defaults, "option", "redispatch") == ["1"]
    assert directive(defaults, "option", "http-buffer-request") == []


def test_a_10000_point_request_fits_haproxys_buffer_so_it_can_be_retried(
    haproxy: dict[str, list[list[str]]],
) -> None:
    (bufsize,) = directive(haproxy["global"], "tune.bufsize")
    kinds, _ = build_kinds()
    batch = max(
        (kind for kind in kinds if kind.name.startswith("batch")), key=lambda k: len(k.body)
    )
    assert BATCH_POINTS == 10_000
    # HAProxy keeps tune.maxrewrite (1024 bytes by default) of the buffer free, plus headers.
    assert len(batch.body) + 16_384 < int(bufsize)


def test_the_kubernetes_manifests_keep_the_promises() -> None:
    assert check_kubernetes.check(DEPLOY / "kubernetes") == []


def edited_manifests(tmp_path: Path, old: str, new: str) -> Path:
    directory = tmp_path / "kubernetes"
    shutil.copytree(DEPLOY / "kubernetes", directory)
    path = directory / "deployment.yaml"
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new))
    return directory


@pytest.mark.parametrize(
    ("old", "new", "problem"),
    [
        ("maxUnavailable: 0", "maxUnavailable: 1", "maxUnavailable is not 0"),
        ("maxSurge: 1", "maxSurge: 0", "maxSurge is 0"),
        ('command: ["sleep", "5"]', 'command: ["true"]', "no preStop sleep"),
        ("terminationGracePeriodSeconds: 30", "terminationGracePeriodSeconds: 20", "do not fit"),
    ],
)
def test_check_kubernetes_catches_a_broken_promise(
    tmp_path: Path, old: str, new: str, problem: str
) -> None:
    problems = check_kubernetes.check(edited_manifests(tmp_path, old, new))
    assert any(problem in p for p in problems), problems
