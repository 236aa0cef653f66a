"""deploy/: the Compose project and its HAProxy agree with each other, with the image and with
what ``make scale-test`` shows them doing; scripts/check_kubernetes.py catches manifests that
break the same promises; the README's Deploy section is one that ``make deploy-check`` can
replay, and that check fails a section that stops doing what it says."""

import json
import re
import shlex
import shutil
import subprocess
import tomllib
from pathlib import Path
from typing import Any

import pytest
import yaml  # type: ignore[import-untyped]

from load.traffic import BATCH_POINTS, build_kinds
from scripts import check_kubernetes, deploy_check
from tests.support import ROOT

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


def version() -> str:
    project: dict[str, Any] = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    return str(project["version"])


def image_healthcheck() -> list[str]:
    """The CMD of the final stage's HEALTHCHECK, as an exec array."""
    text = (ROOT / "Dockerfile").read_text().replace("\\\n", " ")
    match = re.findall(r"^HEALTHCHECK\b.*?\bCMD\s+(\[.*\])\s*$", text, re.M)
    assert match, "the Dockerfile has no HEALTHCHECK CMD [...]"
    command: list[str] = json.loads(match[-1])
    return command


def image_healthcheck_options() -> dict[str, str]:
    text = (ROOT / "Dockerfile").read_text().replace("\\\n", " ")
    line = re.findall(r"^HEALTHCHECK\b(.*?)\bCMD\b", text, re.M)[-1]
    return dict(re.findall(r"--([a-z-]+)=(\S+)", line))


def test_compose_runs_three_replicas_of_the_image_by_default(compose: dict[str, Any]) -> None:
    versor = compose["services"]["versor"]
    assert versor["build"] == {"context": "..", "dockerfile": "Dockerfile"}
    # One image for every replica: the README's versor:VERSION, built once.
    assert default_of(versor["image"]) == f"versor:{version()}"
    assert default_of(compose["services"]["balancer"]["image"]) == f"versor-haproxy:{version()}"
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


def test_the_replicas_have_the_images_health_check_whatever_its_format(
    compose: dict[str, Any],
) -> None:
    """podman's default OCI format drops the image's HEALTHCHECK: Compose gives it again."""
    check = compose["services"]["versor"]["healthcheck"]
    assert check["test"] == ["CMD", *image_healthcheck()]
    options = image_healthcheck_options()
    assert seconds(check["interval"]) == seconds(options["interval"])
    assert seconds(check["timeout"]) == seconds(options["timeout"])
    assert seconds(check["start_period"]) == seconds(options["start-period"])
    assert check["retries"] == int(options["retries"])


# -- the README's Deploy section, as make deploy-check replays it ---------------------------

README = (ROOT / "README.md").read_text()


def deploy_commands(readme: str = README) -> list[deploy_check.Command]:
    text, first = deploy_check.section(readme)
    return [c for block in deploy_check.blocks(text, first) for c in block]


def test_the_deploy_section_is_one_the_check_can_replay() -> None:
    commands = deploy_commands()
    assert deploy_check.required(commands) == []
    texts = [c.text for c in commands]
    assert texts[0].startswith("export CONTAINERS_CONF=$(scripts/container/setup-podman.sh)")
    # The podman build keeps the HEALTHCHECK and uses the local base image.
    (build,) = [t for t in texts if t.startswith("podman build")]
    assert {"--format", "docker", "--pull=never", f"versor:{version()}"} <= set(shlex.split(build))


def test_the_container_examples_do_not_take_the_port_of_make_run() -> None:
    """Every container the Deploy section starts is published on loopback, never on 8000."""
    text, _ = deploy_check.section(README)
    runs = re.findall(r"^\$?\s*(?:docker|podman) run\b.*$", text, re.M)
    assert len(runs) >= 3
    for run in runs:
        published = re.findall(r"-p\s+(\S+)", run)
        assert published, run
        for spec in published:
            host, port, _ = spec.split(":")
            assert host == "127.0.0.1", run
            assert port != "8000", run


def test_the_docker_branch_mirrors_the_podman_one() -> None:
    text, _ = deploy_check.section(README)
    blocks = re.findall(r"```console\n(.*?)```", text, re.S)
    docker = next(b for b in blocks if "$ docker build" in b)
    podman = next(b for b in blocks if "$ podman build" in b)

    def shape(block: str) -> list[str]:
        return [
            line.replace("podman", "ENGINE").replace("docker", "ENGINE")
            for line in block.splitlines()
            if not line.startswith("$ export CONTAINERS_CONF")
        ]

    # Same run line, same health and curl steps, same output; only the build flags differ.
    mirrored = [line for line in shape(podman) if "build" not in line]
    assert mirrored == [line for line in shape(docker) if "build" not in line]


@pytest.mark.parametrize(
    ("expected", "output", "missing"),
    [
        (["healthy"], ["[setup] ok", "healthy"], []),
        (["healthy"], ["unhealthy"], ["healthy"]),
        (["healthy"], ["starting"], ["healthy"]),
        (['{"status":"ok",...}'], ['{"status":"ok","version":"0.1.0"}'], []),
        (['{"status":"ok",...}'], ['{"status":"shutting-down"}'], ['{"status":"ok",...}']),
        (["versor Up ... (healthy)"], ["versor Up 5 seconds ago (healthy)"], []),
        (
            ["versor Up ... (healthy)"],
            ["versor Up 5 seconds ago (starting)"],
            ["versor Up ... (healthy)"],
        ),
        (["a   running  healthy"], ["a running healthy"], []),
        (["first", "second"], ["second", "first"], ["second"]),
        (["a.b"], ["axb"], ["a.b"]),
    ],
)
def test_the_check_compares_output_with_the_lines_shown(
    expected: list[str], output: list[str], missing: list[str]
) -> None:
    assert deploy_check.missing_lines(expected, output) == missing


def edited_readme(old: str, new: str) -> str:
    assert old in README
    return README.replace(old, new, 1)


@pytest.mark.parametrize(
    ("old", "new", "problem"),
    [
        ("$ VERSOR_REPLICAS=5 make compose-up", "$ make compose-up", "VERSOR_REPLICAS=5"),
        ("$ make compose-down", "$ podman-compose -f deploy/compose.yaml down", "compose-down"),
        ("\nhealthy\n", "\n", "healthy"),
        (
            "--name versor -p 127.0.0.1:8001:8000 versor:0.1.0\n$ make container-health",
            "-p 127.0.0.1:8001:8000 versor:0.1.0\n$ make container-health",
            "--name versor",
        ),
    ],
)
def test_the_check_fails_a_section_that_stops_doing_what_it_says(
    old: str, new: str, problem: str
) -> None:
    marked = README.index(deploy_check.MARKER)
    start = README.index(old, marked)
    readme = README[:start] + new + README[start + len(old) :]
    problems = deploy_check.required(deploy_commands(readme))
    assert any(problem in p for p in problems), problems


def test_the_check_replays_exactly_the_marked_blocks() -> None:
    readme = (
        "## Deploy\n\n```console\n$ not replayed\n```\n\n"
        f"{deploy_check.MARKER}\n```console\n$ echo one \\\n  two\none two\n$ true\n```\n"
        "## Next\n\n" + f"{deploy_check.MARKER}\n```console\n$ not in the section\n```\n"
    )
    commands = deploy_commands(readme)
    assert [c.text for c in commands] == ["echo one \\\n  two", "true"]
    assert commands[0].expected == ["one two"]
    assert commands[1].expected == []


def test_the_compose_targets_install_podman_compose_alone_from_the_dev_lock(
    tmp_path: Path,
) -> None:
    """After `make run` (the runtime lock only), `make compose-up` needs podman-compose: the
    Makefile takes its pinned, hashed entry out of the dev lock."""
    makefile = (ROOT / "Makefile").read_text()
    # What make would run for the stamp, in a venv of tmp_path (-n: printed, not run).
    planned = subprocess.run(
        ["make", "-n", "--always-make", f"VENV={tmp_path}", f"{tmp_path}/.installed-compose"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.splitlines()
    command = next(line for line in planned if line.endswith(f"> {tmp_path}/compose.lock"))
    subprocess.run(command, shell=True, cwd=ROOT, check=True)
    picked = (tmp_path / "compose.lock").read_text().splitlines()
    assert picked[0].startswith("podman-compose==")
    assert len(picked) >= 2
    assert all(line.strip().startswith("--hash=sha256:") for line in picked[1:])
    for target in ("compose-up", "compose-down", "compose-ps", "deploy-check"):
        assert re.search(rf"^{target}: \$\(COMPOSE_STAMP\)", makefile, re.M), target
