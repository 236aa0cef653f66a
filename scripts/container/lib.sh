# Shared by scripts/container/test.sh and scale-test.sh (sourced from the repository root):
# progress lines, podman without its systemd noise, the set-up and the build.

t0=$SECONDS

step() { printf '\n==> [%3ss] %s\n' "$((SECONDS - t0))" "$*"; }
ok() { printf '    ok: %s\n' "$*"; }
fail() {
    printf '    FAIL: %s\n' "$*" >&2
    exit 1
}

# Without systemd, podman cannot time health checks (and says so on every run and rm).
podman() {
    command podman "$@" 2> >(grep -v 'unable to get systemd connection' >&2)
}

# finish NAME RC: say how the run ended and after how long; exit with RC.
finish() {
    if [ "$2" -eq 0 ]; then
        printf '\n%s passed in %ss\n' "$1" "$((SECONDS - t0))"
    else
        printf '\n%s FAILED (exit %s) after %ss\n' "$1" "$2" "$((SECONDS - t0))" >&2
    fi
    exit "$2"
}

# setup_podman: rootful podman and a local debian:bookworm-slim; exports CONTAINERS_CONF.
setup_podman() {
    CONTAINERS_CONF=$(scripts/container/setup-podman.sh)
    export CONTAINERS_CONF
    podman --version
}

# build_image TAG LOG [podman build options...] CONTEXT: build with --pull=never (the base
# image is local) and the host network for the RUN steps. --format docker keeps HEALTHCHECK
# (the OCI image config has no field for it).
build_image() {
    local tag=$1 log=$2
    shift 2
    timeout 900 podman build --pull=never --network=host --format docker --jobs 2 \
        --tag "$tag" "$@" >"$log" 2>&1 \
        || { tail -n 60 "$log" >&2; fail "podman build $tag"; }
}
