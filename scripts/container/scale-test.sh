#!/usr/bin/env bash
# make scale-test: deploy/compose.yaml (3 replicas behind HAProxy) with podman-compose, on
# loopback, as a user would run it, then:
#
#   1. set up rootful podman and a local debian:bookworm-slim (setup-podman.sh); build the
#      versor image and the balancer's image (deploy/haproxy/) with --pull=never;
#   2. bring the project up (its own name, free loopback ports), wait until HAProxy has every
#      replica UP, run the contract suite against the balancer (pytest -m "contract and not
#      slow": the slow ones check the arithmetic, which make container-test checks);
#   3. python -m load.scale: 30 s of mixed load while one replica is SIGKILLed and another
#      SIGTERMed and both started again (no failed or wrong answer allowed), then the
#      throughput of 10 000-point batches with 3, 2 and 1 replicas, and the ratios;
#   4. tear the project down (containers and network), also on failure.
#
# Env: VERSOR_CONTAINER_KEEP=1 keeps the project of a failed run for a look.
set -euo pipefail

cd "$(dirname "$0")/../.."
BIN=${VENV_BIN:-.venv/bin}
PYTHON=$BIN/python
IMAGE=localhost/versor:scale-test
BALANCER_IMAGE=localhost/versor-haproxy:scale-test
PROJECT=versor-scale-$$
COMPOSE=(timeout 300 "$BIN/podman-compose" --project-name "$PROJECT" --file deploy/compose.yaml)
# step, ok, fail, podman, setup_podman, build_image
source scripts/container/lib.sh

# project_down: everything the project made, whatever state it is in.
project_down() {
    "${COMPOSE[@]}" down --timeout 3 >/dev/null 2>&1
    local ids
    ids=$(command podman ps --all --quiet --filter "label=com.docker.compose.project=$PROJECT")
    [ -z "$ids" ] || command podman rm --force --time 3 $ids >/dev/null 2>&1
    ids=$(command podman network ls --quiet --filter "label=com.docker.compose.project=$PROJECT")
    [ -z "$ids" ] || command podman network rm --force $ids >/dev/null 2>&1
    command podman network exists "${PROJECT}_default" 2>/dev/null \
        && command podman network rm --force "${PROJECT}_default" >/dev/null 2>&1
    return 0
}

cleanup() {
    local rc=$?
    set +e
    if [ "$rc" -ne 0 ] && [ -n "${CONTAINERS_CONF:-}" ]; then
        for name in $(command podman ps --all --format '{{.Names}}' \
            --filter "label=com.docker.compose.project=$PROJECT" 2>/dev/null); do
            printf '\n---- logs of %s (HAProxy: requests that went wrong) ----\n' "$name" >&2
            # HAProxy logs each retried or failed request; ---- and CD-- (the client closed,
            # as wrk does at its end) are normal endings.
            command podman logs "$name" 2>&1 | grep -vE '^[0-9.:]+ \[.* (----|CD--) ' | tail -n 60 >&2
        done
    fi
    if [ "$rc" -ne 0 ] && [ "${VERSOR_CONTAINER_KEEP:-}" = 1 ]; then
        echo "kept: project $PROJECT (podman-compose -p $PROJECT -f deploy/compose.yaml down)" >&2
    elif [ -n "${CONTAINERS_CONF:-}" ]; then
        project_down
        left=$(command podman ps --all --quiet --filter "label=com.docker.compose.project=$PROJECT")
        [ -z "$left" ] || echo "warning: containers left: $left" >&2
    fi
    rm -rf "$work"
    finish "scale test" "$rc"
}
work=$(mktemp -d)
trap cleanup EXIT
trap 'exit 130' INT TERM

# 1. ------------------------------------------------------------------------------
step "podman and a local debian:bookworm-slim"
setup_podman
"$BIN/podman-compose" --version | head -n 1

step "build the versor image and the balancer's"
"$BIN/hadolint" --failure-threshold warning deploy/haproxy/Dockerfile
t_build=$SECONDS
build_image "$IMAGE" "$work/build.log" --file Dockerfile .
build_image "$BALANCER_IMAGE" "$work/build-balancer.log" deploy/haproxy
ok "built $IMAGE and $BALANCER_IMAGE in $((SECONDS - t_build))s (hadolint: deploy/haproxy/Dockerfile)"

# 2. ------------------------------------------------------------------------------
step "podman-compose up: project $PROJECT, 3 replicas behind HAProxy"
ports=$("$PYTHON" -c 'from scripts.processes import free_port; print(free_port(), free_port())')
read -r port stats_port <<<"$ports"
export VERSOR_IMAGE=$IMAGE VERSOR_BALANCER_IMAGE=$BALANCER_IMAGE VERSOR_REPLICAS=3 \
    VERSOR_BALANCER_PORT=$port VERSOR_STATS_PORT=$stats_port
"${COMPOSE[@]}" up --detach --no-build >"$work/up.log" 2>&1 \
    || { tail -n 40 "$work/up.log" >&2; fail "podman-compose up"; }
url=http://127.0.0.1:$port
stats=http://127.0.0.1:$stats_port/stats
# up_replicas: how many servers HAProxy has UP (0 while its statistics do not answer).
up_replicas() {
    "$PYTHON" - "$stats" <<'PY' 2>/dev/null || echo 0
import sys, httpx
from load.scale import read_stats
with httpx.Client(timeout=2, trust_env=False) as client:
    print(len(read_stats(client, sys.argv[1]).up()))
PY
}
deadline=$((SECONDS + 90))
until [ "$(up_replicas)" = 3 ]; do
    [ "$SECONDS" -lt "$deadline" ] || fail "HAProxy does not have 3 replicas UP after 90 s"
    sleep 0.5
done
ok "HAProxy on $url has 3 replicas UP (checked on /ready); statistics on $stats"
podman ps --filter "label=com.docker.compose.project=$PROJECT" \
    --format '    {{.Names}}  {{.Image}}  {{.Ports}}'

# The slow contract tests (the mpmath sweeps, schemathesis over the spec) check the image's
# arithmetic and spec, which make container-test checks against this image; through the
# balancer, every other contract test, in two test processes.
step "contract suite against the balancer (but the slow tests)"
VERSOR_TEST_BASE_URL=$url timeout 600 "$BIN/pytest" -n 2 --dist worksteal \
    -m "contract and not slow" -q -p no:cacheprovider

# 3. ------------------------------------------------------------------------------
step "faults under load, then throughput against replicas (python -m load.scale)"
timeout 600 "$PYTHON" -m load.scale --url "$url" --stats "$stats" --project "$PROJECT"

# 4. is the trap: cleanup tears the project down.
