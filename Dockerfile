# versor: HTTP service for unit quaternions and 3D rotations.
#
# Build:  docker build -t versor:0.1.0 .   (podman: podman build --format docker -t versor:0.1.0 .)
# Run:    docker run --rm -p 127.0.0.1:8001:8000 versor:0.1.0   (the README's Deploy section)
#
# The base image is named by tag. To make builds reproducible, pin it by digest in
# both stages, e.g. FROM debian:bookworm-slim@sha256:<digest>, where <digest> is what
#   docker buildx imagetools inspect debian:bookworm-slim
# (or `skopeo inspect docker://docker.io/library/debian:bookworm-slim`) reports.
# Debian's python3 in bookworm is 3.11, the version requirements/*.lock are resolved for.

# ---- build: a virtual environment from the hash-pinned lock file ----------------------
FROM debian:bookworm-slim AS build

# Marks this stage's intermediate images, so that stale build caches can be pruned with
# `docker image prune --filter label=versor.stage=build`.
LABEL versor.stage=build

SHELL ["/bin/bash", "-o", "pipefail", "-c"]

# Debian's python3 3.11 meta packages (their version is fixed for bookworm's life; the
# interpreter under them gets Debian's security updates). python3-venv brings ensurepip's
# pip and, through it, ca-certificates for PyPI.
# binutils: strip, to drop the debug information some wheels ship (below); build stage only.
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
        python3=3.11.2-1+b1 \
        python3-venv=3.11.2-1+b1 \
        binutils=2.40-2 \
    && apt-get clean \
    && rm -rf /var/lib/apt/lists/*

ENV PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_ROOT_USER_ACTION=ignore

WORKDIR /src

# Third-party packages: every one pinned by version and hash, wheels only.
COPY requirements/runtime.lock requirements/
RUN python3 -m venv /opt/venv \
    && /opt/venv/bin/pip install --require-hashes --only-binary=:all: -r requirements/runtime.lock

# What the server never reads leaves the environment (about 45 MB): the packages' own test
# suites, the C, C++ and Cython sources and headers that wheels ship beside their compiled
# modules, and the debug information in compiled modules that carry it (uvloop and pysimdjson:
# 13.6 and 7.5 MB, 1.9 and 0.7 MB without). Libraries that auditwheel bundled (*.libs/) are
# left as they are. The import checks here and after versor's install keep this honest.
RUN site=$(/opt/venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])') \
    && du -sk /opt/venv | sed 's/^/before (kB): /' \
    && find "$site" -depth -type d -name tests -exec rm -rf {} + \
    && find "$site" -type f \( -name '*.c' -o -name '*.cpp' -o -name '*.h' -o -name '*.hpp' \
        -o -name '*.pyx' -o -name '*.pxd' \) -delete \
    && find "$site" -type f -name '*.so' -not -path '*.libs/*' -exec sh -c \
        'for so; do if readelf -S "$so" | grep -q "\.debug_info"; then strip --strip-debug "$so"; fi; done' \
        sh {} + \
    && du -sk /opt/venv | sed 's/^/after (kB): /' \
    && /opt/venv/bin/python -I -c 'import numpy, uvloop, simdjson, orjson, pydantic_core, httptools, yaml; print("imports ok")'

# setuptools, to build the project, pinned with its hashes in the dev lock.
COPY requirements/dev.lock requirements/
RUN awk '/^setuptools==/ {p = 1} p {print} p && !/\\$/ {exit}' requirements/dev.lock > /tmp/build.lock \
    && grep -q '^setuptools==' /tmp/build.lock \
    && /opt/venv/bin/pip install --require-hashes --only-binary=:all: -r /tmp/build.lock

# The project itself (not editable), built with the pinned setuptools; then the build
# tools leave the environment.
COPY pyproject.toml README.md LICENSE ./
COPY service/ service/
RUN /opt/venv/bin/pip install --no-deps --no-build-isolation . \
    && /opt/venv/bin/pip uninstall -y setuptools pip \
    && /opt/venv/bin/python -I -c 'import importlib.metadata as m, service.app; print("versor", m.version("versor"))'

# ---- runtime: python3 and the environment, nothing else --------------------------------
FROM debian:bookworm-slim

# VERSION must equal pyproject.toml's (the container test checks). SOURCE is the URL of the
# repository the image is built from: pass it with --build-arg SOURCE=<url>.
ARG VERSION=0.1.0
ARG SOURCE=""

LABEL org.opencontainers.image.title="versor" \
      org.opencontainers.image.description="HTTP service for unit quaternions and 3D rotations" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.source="${SOURCE}" \
      org.opencontainers.image.licenses="MIT"

RUN apt-get update \
    && apt-get install -y --no-install-recommends python3=3.11.2-1+b1 \
    && apt-get clean \
    && rm -rf /var/lib/apt/lists/* \
    && groupadd --gid 10001 versor \
    && useradd --uid 10001 --gid 10001 --no-create-home --home-dir /nonexistent \
        --shell /usr/sbin/nologin versor

COPY --from=build /opt/venv /opt/venv
COPY scripts/healthcheck.py /opt/versor/healthcheck.py

# Settings (see the README for all of them). VERSOR_WORKERS uvicorn processes share the
# port; on SIGTERM each stops accepting, lets in-flight requests finish for up to
# VERSOR_SHUTDOWN_TIMEOUT seconds and exits. Keep that below the orchestrator's grace
# period (docker/podman stop: 10 s unless -t/--stop-timeout; Kubernetes: 30 s).
# One BLAS thread per process: concurrency comes from workers and replicas. Two malloc
# arenas: with one per thread-pool thread, glibc kept growing RSS under sustained load
# (make load: +10.5% over 200 s, flat at +3% with MALLOC_ARENA_MAX=2).
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    PYTHONDONTWRITEBYTECODE=1 \
    OPENBLAS_NUM_THREADS=1 \
    MALLOC_ARENA_MAX=2 \
    VERSOR_HOST=0.0.0.0 \
    VERSOR_PORT=8000 \
    VERSOR_WORKERS=1 \
    VERSOR_SHUTDOWN_TIMEOUT=8

WORKDIR /opt/versor
USER 10001:10001
EXPOSE 8000
STOPSIGNAL SIGTERM

HEALTHCHECK --interval=15s --timeout=5s --start-period=10s --retries=3 \
    CMD ["/opt/venv/bin/python", "/opt/versor/healthcheck.py"]

ENTRYPOINT ["/opt/venv/bin/python", "-m", "service"]
