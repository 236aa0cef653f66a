#!/usr/bin/env bash
# make container-test: build the image from the Dockerfile as it is and test it as a user would.
#
#   1. set up rootful podman and a local debian:bookworm-slim (setup-podman.sh);
#   2. lint the Dockerfile with hadolint, build the image with --pull=never;
#   3. run it read-only with no capabilities, wait for its own HEALTHCHECK to say
#      healthy, run the contract suite (pytest -m contract) against it;
#   4. check: non-root user, VERSOR_* settings given with -e take effect, VERSOR_WORKERS=2
#      starts two workers that both serve, `podman stop` during a request lets it finish
#      and ends the container cleanly (exit 0) within the timeouts;
#   5. remove every container it started, also on failure, and the images of earlier runs
#      (the image it built, localhost/versor:container-test, and its build stage are kept,
#      tagged, as the build cache).
#
# Env: VERSOR_CONTAINER_KEEP=1 keeps the containers of a failed run for a look.
set -euo pipefail

cd "$(dirname "$0")/../.."
BIN=${VENV_BIN:-.venv/bin}
IMAGE=localhost/versor:container-test
BUILD_IMAGE=localhost/versor:container-test-build
PREFIX=versor-ctest-$$
PYTHON=$BIN/python
PROBE=scripts/container/probe.py
STOP_TIMEOUT=15
started=()
# step, ok, fail, podman, setup_podman, build_image
source scripts/container/lib.sh

cleanup() {
    local rc=$?
    set +e
    local pending pids_left
    pending=$(jobs -pr)
    if [ -n "$pending" ]; then
        mapfile -t pids_left <<<"$pending"
        kill "${pids_left[@]}" 2>/dev/null
    fi
    if [ "$rc" -ne 0 ]; then
        for name in "${started[@]}"; do
            printf '\n---- logs of %s ----\n' "$name" >&2
            podman logs --tail 40 "$name" >&2 2>&1
        done
    fi
    if [ "$rc" -ne 0 ] && [ "${VERSOR_CONTAINER_KEEP:-}" = 1 ]; then
        echo "kept: ${started[*]}" >&2
        exit "$rc"
    fi
    for name in "${started[@]}"; do podman rm --force --time 3 "$name" >/dev/null 2>&1; done
    # The image and its build stage stay, tagged, as the build cache of the next run; the
    # images of earlier builds that nothing uses any more go (in rounds: each round frees
    # the images under the ones it removed).
    for _ in $(seq 30); do
        [ -n "$(podman image prune --force --filter label=org.opencontainers.image.title=versor \
            2>/dev/null)$(podman image prune --force --filter label=versor.stage=build \
            2>/dev/null)" ] || break
    done
    rm -rf "$work"
    finish "container test" "$rc"
}
work=$(mktemp -d)
trap cleanup EXIT
trap 'exit 130' INT TERM

# Without systemd, podman cannot time health checks: wait_healthy runs the image's own
# HEALTHCHECK command with `podman healthcheck run`.

# run NAME [podman run options...]: start the image detached, with the restrictions of
# deploy/kubernetes (read-only root filesystem, no capabilities, no privilege escalation).
run() {
    local name=$PREFIX-$1
    shift
    started+=("$name")
    podman run --detach --name "$name" --stop-timeout "$STOP_TIMEOUT" \
        --read-only --cap-drop=ALL --security-opt=no-new-privileges "$@" "$IMAGE" >/dev/null
}

# url NAME PORT: the host URL of the container's PORT.
url() {
    local hostport
    hostport=$(podman port "$PREFIX-$1" "$2/tcp" | head -n 1)
    echo "http://$hostport"
}

# wait_healthy NAME SECONDS
wait_healthy() {
    local name=$PREFIX-$1 deadline=$((SECONDS + $2)) state
    while :; do
        state=$(podman inspect --format '{{.State.Status}}' "$name")
        [ "$state" = running ] || fail "$name is $state before it became healthy"
        podman healthcheck run "$name" >/dev/null 2>&1 && break
        [ "$SECONDS" -lt "$deadline" ] || fail "$name not healthy after $2 s"
        sleep 0.5
    done
    state=$(podman inspect --format '{{.State.Health.Status}}' "$name")
    [ "$state" = healthy ] || fail "$name: health status is '$state'"
    ok "$name is healthy (image HEALTHCHECK)"
}

# stop_during_request NAME PORT POINTS HOLD EXPECT: with a rotation of POINTS points in flight
# (half of its body sent, the rest HOLD s later), `podman stop` the container.
# EXPECT=finish: the request completes right; the container exits 0 before the stop timeout.
# EXPECT=cut:N: the server's shutdown timeout of N s ends the request; exit 0 after N s and
# well before the stop timeout.
stop_during_request() {
    local name=$PREFIX-$1 base points=$3 hold=$4 expect=$5 out=$work/inflight-$1 t_stop elapsed code
    base=$(url "$1" "$2")
    "$PYTHON" "$PROBE" inflight "$base" --points "$points" --hold "$hold" >"$out" &
    local probe_pid=$!
    for _ in $(seq 100); do
        grep -q started "$out" 2>/dev/null && break
        sleep 0.1
    done
    grep -q started "$out" || fail "$name: the in-flight request did not start"
    t_stop=$(date +%s.%N)
    podman stop --time "$STOP_TIMEOUT" "$name" >/dev/null
    elapsed=$(awk -v a="$t_stop" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    local probe_rc=0
    wait "$probe_pid" || probe_rc=$?
    code=$(podman inspect --format '{{.State.ExitCode}}' "$name")
    [ "$code" = 0 ] || fail "$name exited $code after podman stop (${elapsed}s)"
    awk -v e="$elapsed" -v t="$STOP_TIMEOUT" 'BEGIN { exit !(e < t - 1) }' \
        || fail "$name took ${elapsed}s to stop: killed at the ${STOP_TIMEOUT}s stop timeout?"
    if [ "$expect" = finish ]; then
        [ "$probe_rc" -eq 0 ] || fail "$name: the in-flight request failed: $(tail -n 1 "$out")"
        ok "podman stop during a request: it completed ($(tail -n 1 "$out")); exit 0 in ${elapsed}s"
    else
        local grace=${expect#cut:}
        [ "$probe_rc" -ne 0 ] || fail "$name: a request held past the shutdown timeout completed"
        awk -v e="$elapsed" -v g="$grace" 'BEGIN { exit !(e >= g - 0.5) }' \
            || fail "$name stopped in ${elapsed}s, before its ${grace}s shutdown timeout"
        ok "podman stop with a request held past VERSOR_SHUTDOWN_TIMEOUT=$grace: cut, exit 0 in ${elapsed}s"
    fi
}

# 1. ------------------------------------------------------------------------------
step "podman and a local debian:bookworm-slim"
setup_podman

# 2. ------------------------------------------------------------------------------
step "hadolint --failure-threshold warning Dockerfile"
"$BIN/hadolint" --failure-threshold warning Dockerfile
ok "hadolint"

step "podman build --pull=never"
t_build=$SECONDS
build_image "$IMAGE" "$work/build.log" --file Dockerfile .
# Tag the build stage too (all cached), so that its layers stay as the next run's cache.
podman build --pull=never --network=host --format docker --target build --quiet \
    --file Dockerfile --tag "$BUILD_IMAGE" . >/dev/null
ok "built $IMAGE in $((SECONDS - t_build))s"
version=$("$PYTHON" -c 'import tomllib; print(tomllib.load(open("pyproject.toml", "rb"))["project"]["version"])')
label() { podman image inspect --format "{{index .Labels \"org.opencontainers.image.$1\"}}" "$IMAGE"; }
[ "$(label title)" = versor ] || fail "label title"
[ "$(label version)" = "$version" ] || fail "label version '$(label version)' is not pyproject's $version"
podman image inspect --format '{{range $k, $_ := .Labels}}{{$k}} {{end}}' "$IMAGE" \
    | grep -qw org.opencontainers.image.source || fail "label source"
[ "$(label licenses)" = MIT ] || fail "label licenses"
[ "$(podman image inspect --format '{{.Config.User}}' "$IMAGE")" = 10001:10001 ] || fail "image user"
healthcheck=$(podman image inspect --format '{{.Config.Healthcheck.Test}}' "$IMAGE")
[[ $healthcheck == *healthcheck.py* ]] || fail "image has no HEALTHCHECK"
exposed=$(podman image inspect --format '{{range $p, $_ := .Config.ExposedPorts}}{{$p}} {{end}}' "$IMAGE")
[[ " $exposed " == *" 8000/tcp "* ]] || fail "image does not EXPOSE 8000"
podman run --rm --entrypoint /opt/venv/bin/python "$IMAGE" -c '
import importlib.metadata as m, importlib.util as u, shutil, sys
assert m.version("versor") == sys.argv[1], m.version("versor")
assert u.find_spec("pip") is None and u.find_spec("setuptools") is None, "build tools left in"
assert shutil.which("curl") is None and shutil.which("pip") is None
' "$version" || fail "image contents"
size=$(podman image inspect --format '{{.Size}}' "$IMAGE")
ok "image $IMAGE: labels, user 10001, HEALTHCHECK, EXPOSE 8000, versor $version installed, no pip"
echo "    image size: $((size / 1000000)) MB; largest layers:"
podman history --format '{{.Size}}\t{{.CreatedBy}}' "$IMAGE" | grep -v '^0 B' \
    | awk -F'\t' '{ printf "      %9s  %.90s\n", $1, $2 }'

# 3. ------------------------------------------------------------------------------
step "run read-only, no capabilities; wait for healthy; contract suite against it"
run main --publish 127.0.0.1::8000
wait_healthy main 60
main_url=$(url main 8000)
[ "$("$PYTHON" "$PROBE" health "$main_url")" = "$version" ] || fail "/health version"
# Two test processes (the client side is what takes the time: references, hypothesis).
VERSOR_TEST_BASE_URL=$main_url timeout 600 "$BIN/pytest" -n 2 --dist worksteal -m contract -q \
    -p no:cacheprovider
read -r n_pages n_assets n_bytes < <("$PYTHON" "$PROBE" pages "$main_url") || fail "pages and assets"
[ "$n_assets" -ge 7 ] || fail "the pages load $n_assets assets, expected the playground's and both docs bundles"
ok "the playground, /docs and /redoc: $n_pages pages, $n_assets assets ($((n_bytes / 1000)) kB), all from the container"

# 4. ------------------------------------------------------------------------------
step "non-root"
[ "$(podman exec "$PREFIX-main" id -u)" = 10001 ] || fail "exec user is not 10001"
grep -Eq '^Uid:\s+10001\s+10001\s+10001\s+10001$' \
    <(podman exec "$PREFIX-main" cat /proc/1/status) || fail "the server (PID 1) is not uid 10001"
ok "the server runs as uid 10001, not root"

step "settings from -e: VERSOR_PORT, VERSOR_MAX_BODY_BYTES, VERSOR_LOG_LEVEL, VERSOR_SHUTDOWN_TIMEOUT"
run settings --publish 127.0.0.1::9000 -e VERSOR_PORT=9000 -e VERSOR_MAX_BODY_BYTES=32768 \
    -e VERSOR_LOG_LEVEL=warning -e VERSOR_SHUTDOWN_TIMEOUT=2
wait_healthy settings 60
ok "VERSOR_PORT=9000: served there, and the HEALTHCHECK follows it"
settings_url=$(url settings 9000)
answer=$("$PYTHON" "$PROBE" post "$settings_url" --size 16000)
[ "$answer" = "200 application/json" ] || fail "a 16 kB body under a 32 KiB limit: $answer"
answer=$("$PYTHON" "$PROBE" post "$settings_url" --size 64000)
[ "$answer" = "413 application/problem+json" ] || fail "a 64 kB body over a 32 KiB limit: $answer"
answer=$("$PYTHON" "$PROBE" post "$main_url" --size 64000)
[ "$answer" = "200 application/json" ] || fail "a 64 kB body with the default limit: $answer"
ok "VERSOR_MAX_BODY_BYTES=32768: 64 kB gets 413 application/problem+json (200 with the default)"
# info_lines NAME: how many info-level lines the container logged (plain or JSON lines).
info_lines() {
    local log
    log=$(podman logs "$PREFIX-$1" 2>&1)
    grep -cE '^INFO:|"level": ?"info"' <<<"$log" || true
}
[ "$(info_lines settings)" -eq 0 ] || fail "info lines at VERSOR_LOG_LEVEL=warning"
[ "$(info_lines main)" -gt 0 ] || fail "no info lines at the default level"
ok "VERSOR_LOG_LEVEL=warning: no info lines (the default level logs them)"
stop_during_request settings 9000 1000 30 cut:2

step "VERSOR_WORKERS=2: two worker processes, each serving"
run workers --publish 127.0.0.1::8000 -e VERSOR_WORKERS=2
wait_healthy workers 60
workers_url=$(url workers 8000)
pids=()
for _ in $(seq 40); do
    mapfile -t pids < <(podman exec "$PREFIX-workers" /opt/venv/bin/python -c '
import os
for pid in filter(str.isdigit, os.listdir("/proc")):
    if int(pid) == os.getpid():
        continue
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            if b"spawn_main" in f.read():
                print(pid)
    except OSError:
        pass
')
    started_lines=$(podman logs "$PREFIX-workers" 2>&1 | grep -c 'Application startup complete' || true)
    [ "${#pids[@]}" -eq 2 ] && [ "$started_lines" -eq 2 ] && break
    sleep 0.5
done
[ "${#pids[@]}" -eq 2 ] || fail "expected 2 worker processes, found ${#pids[@]}"
[ "$started_lines" -eq 2 ] || fail "expected 2 started workers in the log, found $started_lines"
ok "worker processes ${pids[*]} under the supervisor (PID 1)"
# Each worker alone: pause the other one (SIGSTOP) for a moment; every new connection must
# then be accepted and answered by the one still running.
for i in 0 1; do
    serving=${pids[$i]} paused=${pids[$((1 - i))]}
    podman exec "$PREFIX-workers" sh -c "kill -STOP $paused"
    probe_rc=0
    "$PYTHON" "$PROBE" health "$workers_url" --count 10 >/dev/null || probe_rc=$?
    podman exec "$PREFIX-workers" sh -c "kill -CONT $paused"
    [ "$probe_rc" -eq 0 ] || fail "worker $serving did not serve while $paused was paused"
    ok "worker $serving served 10 connections alone"
done
stop_during_request workers 8000 200000 2 finish

step "podman stop with a request in flight (1 worker)"
stop_during_request main 8000 200000 2 finish
