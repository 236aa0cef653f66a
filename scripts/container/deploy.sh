#!/usr/bin/env bash
# The README's Deploy section, as make targets that work with Docker or podman:
#
#   deploy.sh image                build versor:VERSION once (make image)
#   deploy.sh health NAME          wait until container NAME is healthy; print its health
#   deploy.sh compose-up           build the images once, start deploy/compose.yaml with
#                                  VERSOR_REPLICAS replicas (default 3), wait until every
#                                  replica is healthy and HAProxy has them all UP
#   deploy.sh compose-ps           the project's containers and their health
#   deploy.sh compose-down         remove every container, pod and network of the project,
#                                  whatever VERSOR_REPLICAS was when it went up
#
# The engine: Docker when `docker info` succeeds (a daemon answers), podman otherwise; for
# podman, scripts/container/setup-podman.sh installs it (apt, as root) and its containers.conf.
# VERSOR_ENGINE=docker|podman chooses. podman-compose comes from the dev lock (make puts it in
# .venv/bin); Docker needs its compose plugin (`docker compose`).
#
# Env: VERSOR_IMAGE (default versor:VERSION), VERSOR_BALANCER_IMAGE (default
# versor-haproxy:VERSION), VERSOR_REPLICAS, VERSOR_BALANCER_PORT (8080), VERSOR_STATS_PORT
# (8404), VERSOR_PROJECT (the Compose project, default versor), VENV_BIN (.venv/bin).
set -euo pipefail

cd "$(dirname "$0")/../.."
BIN=${VENV_BIN:-.venv/bin}
COMPOSE_FILE=deploy/compose.yaml
PROJECT=${VERSOR_PROJECT:-versor}
VERSION=$(sed -n 's/^version = "\(.*\)"$/\1/p' pyproject.toml | head -n 1)
export VERSOR_IMAGE=${VERSOR_IMAGE:-versor:$VERSION}
export VERSOR_BALANCER_IMAGE=${VERSOR_BALANCER_IMAGE:-versor-haproxy:$VERSION}
REPLICAS=${VERSOR_REPLICAS:-3}
STATS_PORT=${VERSOR_STATS_PORT:-8404}
LOGS=build/deploy
mkdir -p "$LOGS"

say() { printf '%s\n' "$*"; }
die() {
    printf 'error: %s\n' "$*" >&2
    exit 1
}

# choose_engine: ENGINE=docker or podman, and what podman needs.
choose_engine() {
    ENGINE=${VERSOR_ENGINE:-}
    if [ -z "$ENGINE" ]; then
        if command -v docker >/dev/null && docker info >/dev/null 2>&1; then
            ENGINE=docker
        else
            ENGINE=podman
        fi
    fi
    case $ENGINE in
    docker) ;;
    podman)
        if [ -z "${CONTAINERS_CONF:-}" ] || ! command -v podman >/dev/null; then
            CONTAINERS_CONF=$(scripts/container/setup-podman.sh)
            export CONTAINERS_CONF
        fi
        ;;
    *) die "VERSOR_ENGINE is '$ENGINE': docker or podman" ;;
    esac
}

# engine ARGS...: docker or podman; podman without its "no systemd" notice, which says that
# it cannot time health checks (this script runs them itself).
engine() {
    if [ "$ENGINE" = podman ]; then
        command podman "$@" 2> >(grep -v 'unable to get systemd connection' >&2)
    else
        docker "$@"
    fi
}

compose() {
    if [ "$ENGINE" = podman ]; then
        [ -x "$BIN/podman-compose" ] || die "$BIN/podman-compose is missing: run it through make"
        "$BIN/podman-compose" --project-name "$PROJECT" --file "$COMPOSE_FILE" "$@" \
            2> >(grep -v 'unable to get systemd connection' >&2)
    else
        docker compose --project-name "$PROJECT" --file "$COMPOSE_FILE" "$@"
    fi
}

# build TAG CONTEXT [DOCKERFILE]: one build, its log in build/deploy/; podman keeps the Docker
# image format (the OCI format has no HEALTHCHECK and no SHELL) and uses the local base image.
build() {
    local tag=$1 context=$2 dockerfile=${3:-$2/Dockerfile} log t=$SECONDS
    log=$LOGS/build-${tag//[^a-zA-Z0-9.-]/_}.log
    if [ "$ENGINE" = podman ]; then
        say "podman build --pull=never --network=host --format docker -t $tag -f $dockerfile $context"
        timeout 1800 podman build --pull=never --network=host --format docker \
            --tag "$tag" --file "$dockerfile" "$context" >"$log" 2>&1 \
            || { tail -n 40 "$log" >&2; die "podman build $tag (log: $log)"; }
    else
        say "docker build -t $tag -f $dockerfile $context"
        timeout 1800 docker build --tag "$tag" --file "$dockerfile" "$context" >"$log" 2>&1 \
            || { tail -n 40 "$log" >&2; die "docker build $tag (log: $log)"; }
    fi
    local size
    size=$(engine image inspect --format '{{.Size}}' "$tag")
    say "  built $tag in $((SECONDS - t)) s: $((size / 1000000)) MB"
}

# health_of NAME: the container's health status (podman: after running its check once, since
# without systemd nothing runs it on a timer).
health_of() {
    if [ "$ENGINE" = podman ]; then
        command podman healthcheck run "$1" >/dev/null 2>&1 || true
    fi
    local status
    status=$(engine inspect --format '{{if .State.Health}}{{.State.Health.Status}}{{end}}' "$1")
    echo "${status:-none}"
}

# wait_healthy SECONDS NAME...: until each is healthy; fails when one stops or time runs out.
wait_healthy() {
    local deadline=$((SECONDS + $1)) name state status
    shift
    for name in "$@"; do
        while :; do
            state=$(engine inspect --format '{{.State.Status}}' "$name")
            [ "$state" = running ] || die "$name is $state (logs: $ENGINE logs $name)"
            status=$(health_of "$name")
            [ "$status" = healthy ] && break
            [ "$status" != none ] || die "$name has no health check"
            [ "$SECONDS" -lt "$deadline" ] || die "$name is still $status after $1 s"
            sleep 1
        done
    done
}

# remove NAME...: stop (SIGTERM, then SIGKILL after 15 s) and remove.
remove() {
    if [ "$ENGINE" = podman ]; then
        command podman rm --force --time 15 "$@" >/dev/null
    else
        docker stop --time 15 "$@" >/dev/null 2>&1 || true
        docker rm --force "$@" >/dev/null
    fi
}

project_containers() {
    engine ps --all --format '{{.Names}}' --filter "label=com.docker.compose.project=$PROJECT" "$@" \
        | sort
}

cmd_image() {
    choose_engine
    build "$VERSOR_IMAGE" . Dockerfile
}

cmd_health() {
    [ $# -ge 1 ] || die "usage: deploy.sh health NAME"
    choose_engine
    wait_healthy "${2:-60}" "$1"
    health_of "$1"
}

cmd_compose_ps() {
    choose_engine
    local name
    for name in $(project_containers); do
        printf '%-22s %-10s %s\n' "$name" "$(engine inspect --format '{{.State.Status}}' "$name")" \
            "$(health_of "$name")"
    done
}

# up_in_haproxy N: HAProxy's statistics list exactly N servers UP.
up_in_haproxy() {
    local up
    up=$(python3 -c '
import csv, sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=2) as r:
    rows = list(csv.DictReader(r.read().decode().lstrip("# ").splitlines()))
print(sum(row["pxname"] == "versor" and row["svname"] != "BACKEND" and row["status"] == "UP" for row in rows))
' "http://127.0.0.1:$STATS_PORT/stats;csv" 2>/dev/null) || return 1
    [ "$up" = "$1" ]
}

cmd_compose_up() {
    choose_engine
    [[ $REPLICAS =~ ^[1-9][0-9]*$ ]] && [ "$REPLICAS" -le 10 ] \
        || die "VERSOR_REPLICAS is '$REPLICAS': 1 to 10 (HAProxy has 10 server slots)"
    build "$VERSOR_IMAGE" . Dockerfile
    build "$VERSOR_BALANCER_IMAGE" deploy/haproxy
    say "$ENGINE compose up: $REPLICAS replicas of $VERSOR_IMAGE behind HAProxy (project $PROJECT)"
    # --no-build: the images are built above, once (podman-compose would build once per
    # replica); a container whose service changed (another VERSOR_REPLICAS) is made anew.
    compose up --detach --no-build >"$LOGS/compose-up.log" 2>&1 \
        || { tail -n 40 "$LOGS/compose-up.log" >&2; die "compose up (log: $LOGS/compose-up.log)"; }
    # Replicas beyond VERSOR_REPLICAS from an earlier, larger `up` (podman-compose keeps them).
    local name number extra=()
    for name in $(project_containers --filter "label=com.docker.compose.service=versor"); do
        number=$(engine inspect --format '{{index .Config.Labels "com.docker.compose.container-number"}}' "$name")
        [ "$number" -le "$REPLICAS" ] || extra+=("$name")
    done
    [ "${#extra[@]}" -eq 0 ] || remove "${extra[@]}"
    local replicas
    mapfile -t replicas < <(project_containers --filter "label=com.docker.compose.service=versor")
    [ "${#replicas[@]}" -eq "$REPLICAS" ] || die "${#replicas[@]} replicas, not $REPLICAS"
    wait_healthy 120 "${replicas[@]}"
    local deadline=$((SECONDS + 60))
    until up_in_haproxy "$REPLICAS"; do
        [ "$SECONDS" -lt "$deadline" ] || die "HAProxy does not have $REPLICAS replicas UP after 60 s"
        sleep 1
    done
    cmd_compose_ps
    say "HAProxy: $REPLICAS replicas UP; http://127.0.0.1:${VERSOR_BALANCER_PORT:-8080}, statistics on http://127.0.0.1:$STATS_PORT/stats"
}

cmd_compose_down() {
    choose_engine
    # --remove-orphans: every container of the project, however many replicas it had
    # (podman-compose otherwise stops only the VERSOR_REPLICAS it is told now).
    compose down --remove-orphans --timeout 15 >"$LOGS/compose-down.log" 2>&1 || true
    # What a failed or interrupted run may have left: the project's containers, pods, networks.
    local ids
    ids=$(project_containers)
    [ -z "$ids" ] || remove $ids
    if [ "$ENGINE" = podman ]; then
        ids=$(command podman pod ls --quiet --filter "label=com.docker.compose.project=$PROJECT")
        [ -z "$ids" ] || command podman pod rm --force $ids >/dev/null
    fi
    ids=$(engine network ls --quiet --filter "label=com.docker.compose.project=$PROJECT")
    [ -z "$ids" ] || engine network rm $ids >/dev/null
    local left
    left=$(project_containers)$(engine network ls --quiet --filter "label=com.docker.compose.project=$PROJECT")
    [ -z "$left" ] || die "left after down: $left"
    say "project $PROJECT: no container, no network left"
}

command=${1:-}
[ $# -eq 0 ] || shift
case $command in
image) cmd_image "$@" ;;
health) cmd_health "$@" ;;
compose-up) cmd_compose_up "$@" ;;
compose-ps) cmd_compose_ps "$@" ;;
compose-down) cmd_compose_down "$@" ;;
*) die "usage: deploy.sh image | health NAME | compose-up | compose-ps | compose-down" ;;
esac
