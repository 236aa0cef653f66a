"""Check that deploy/kubernetes/*.yaml agree with each other, the Dockerfile and pyproject.toml.

The schemas are checked by kubernetes-validate (``make k8s-validate`` runs both). This adds
what a schema cannot say: the pods run as the image's user with a read-only root filesystem,
on the port the image serves, probed on /health; the Service, HorizontalPodAutoscaler and
PodDisruptionBudget select or name the Deployment; the image tag is the project's version;
the shutdown timeout fits in the termination grace period. And the promises that
deploy/compose.yaml keeps behind HAProxy (``make scale-test``): a rolling update never takes a
serving pod away before its replacement is ready (maxUnavailable 0, maxSurge at least 1); a
stopping pod first waits in preStop while the Service drops it from its endpoints, then
drains for VERSOR_SHUTDOWN_TIMEOUT, all within the grace period.

Usage: python scripts/check_kubernetes.py [DIR]    (default: deploy/kubernetes)
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path
from typing import Any

import yaml  # type: ignore[import-untyped]

ROOT = Path(__file__).resolve().parent.parent


def dockerfile_facts() -> tuple[int, int, int]:
    """(uid, gid, port) of the image's final stage."""
    text = (ROOT / "Dockerfile").read_text()
    user = re.findall(r"^USER\s+(\d+):(\d+)\s*$", text, re.MULTILINE)
    port = re.findall(r"^EXPOSE\s+(\d+)\s*$", text, re.MULTILINE)
    if not user or not port:
        raise SystemExit("Dockerfile: no numeric USER uid:gid or no EXPOSE port")
    return int(user[-1][0]), int(user[-1][1]), int(port[-1])


def load(directory: Path) -> dict[str, dict[str, Any]]:
    """The resources by kind (one of each kind is expected)."""
    found: dict[str, dict[str, Any]] = {}
    for path in sorted(directory.glob("*.yaml")):
        for doc in yaml.safe_load_all(path.read_text()):
            if doc is None:
                continue
            kind = doc["kind"]
            if kind in found:
                raise SystemExit(f"{path}: a second {kind}")
            found[kind] = doc
    return found


def check(directory: Path) -> list[str]:
    problems: list[str] = []

    def expect(condition: bool, message: str) -> None:
        if not condition:
            problems.append(message)

    uid, gid, port = dockerfile_facts()
    with (ROOT / "pyproject.toml").open("rb") as f:
        version = tomllib.load(f)["project"]["version"]
    resources = load(directory)
    wanted = ["Deployment", "Service", "HorizontalPodAutoscaler", "PodDisruptionBudget"]
    missing = [kind for kind in wanted if kind not in resources]
    if missing:
        return [f"missing: {', '.join(missing)}"]

    deployment = resources["Deployment"]
    name = deployment["metadata"]["name"]
    pod = deployment["spec"]["template"]
    pod_labels = pod["metadata"]["labels"]
    selector = deployment["spec"]["selector"]["matchLabels"]
    expect(selector.items() <= pod_labels.items(), "Deployment selector does not match its pods")
    spec = pod["spec"]
    (container,) = spec["containers"]
    security = {**spec.get("securityContext", {}), **container.get("securityContext", {})}
    expect(security.get("runAsNonRoot") is True, "runAsNonRoot is not true")
    expect(security.get("runAsUser") == uid, f"runAsUser is not the image's uid {uid}")
    expect(security.get("runAsGroup") == gid, f"runAsGroup is not the image's gid {gid}")
    expect(security.get("readOnlyRootFilesystem") is True, "root filesystem is not read-only")
    expect(security.get("allowPrivilegeEscalation") is False, "privilege escalation allowed")
    expect("ALL" in security.get("capabilities", {}).get("drop", []), "capabilities not dropped")

    image = container["image"]
    expect(image.rsplit(":", 1)[-1] == version, f"image {image} is not tagged {version}")
    ports = {p["name"]: p["containerPort"] for p in container["ports"]}
    expect(ports.get("http") == port, f"containerPort http is not the image's port {port}")
    env = {e["name"]: e.get("value") for e in container.get("env", [])}
    expect(env.get("VERSOR_PORT", str(port)) == str(port), "VERSOR_PORT is not the image's port")
    paths = {"livenessProbe": "/health", "readinessProbe": "/ready", "startupProbe": "/ready"}
    for probe, path in paths.items():
        get = container.get(probe, {}).get("httpGet", {})
        expect(get.get("path") == path, f"{probe} does not GET {path}")
        expect(get.get("port") in ("http", port), f"{probe} is not on the http port")
    resources_ = container.get("resources", {})
    for bound in ("requests", "limits"):
        for what in ("cpu", "memory"):
            expect(what in resources_.get(bound, {}), f"no {what} in resources.{bound}")

    grace = spec.get("terminationGracePeriodSeconds", 30)
    shutdown = float(env.get("VERSOR_SHUTDOWN_TIMEOUT") or 10)
    pre_stop = container.get("lifecycle", {}).get("preStop", {}).get("exec", {})
    pre_stop_seconds = 0.0
    if pre_stop.get("command", [None])[0] == "sleep":
        pre_stop_seconds = float(pre_stop["command"][1])
    expect(
        pre_stop_seconds + shutdown < grace,
        f"preStop {pre_stop_seconds:g} s + VERSOR_SHUTDOWN_TIMEOUT {shutdown:g} s "
        f"do not fit in terminationGracePeriodSeconds {grace}",
    )

    strategy = deployment["spec"].get("strategy", {})
    rolling = strategy.get("rollingUpdate", {})
    expect(
        strategy.get("type") == "RollingUpdate", "the Deployment's strategy is not RollingUpdate"
    )
    expect(
        str(rolling.get("maxUnavailable", "25%")) in ("0", "0%"),
        "rollingUpdate.maxUnavailable is not 0: an update may take pods away before "
        "their replacements are ready",
    )
    expect(
        str(rolling.get("maxSurge", "25%")) not in ("0", "0%"),
        "rollingUpdate.maxSurge is 0: with maxUnavailable 0 an update cannot start",
    )
    expect(
        pre_stop_seconds > 0,
        "no preStop sleep: a pod gets SIGTERM while the Service may still send it requests",
    )

    service = resources["Service"]["spec"]
    expect(service["selector"].items() <= pod_labels.items(), "Service selects no pod")
    expect(
        all(p["targetPort"] in ("http", port) for p in service["ports"]),
        "Service targetPort is not the http port",
    )
    target = resources["HorizontalPodAutoscaler"]["spec"]["scaleTargetRef"]
    expect(
        (target["kind"], target["name"]) == ("Deployment", name),
        "HorizontalPodAutoscaler does not scale the Deployment",
    )
    hpa = resources["HorizontalPodAutoscaler"]["spec"]
    pdb = resources["PodDisruptionBudget"]["spec"]
    expect(
        pdb["selector"]["matchLabels"].items() <= pod_labels.items(),
        "PodDisruptionBudget selects no pod",
    )
    expect(
        int(pdb.get("minAvailable", 0)) < hpa.get("minReplicas", 1),
        "PodDisruptionBudget minAvailable leaves no pod to evict at minReplicas",
    )
    return problems


def main(argv: list[str]) -> int:
    directory = Path(argv[1]) if len(argv) > 1 else ROOT / "deploy" / "kubernetes"
    problems = check(directory)
    shown = directory.relative_to(ROOT) if directory.is_relative_to(ROOT) else directory
    for problem in problems:
        print(f"{shown}: {problem}", file=sys.stderr)
    if not problems:
        print(f"{shown}: the manifests agree with the Dockerfile and pyproject.toml")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
