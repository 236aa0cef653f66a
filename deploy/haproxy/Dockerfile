# versor's load balancer: Debian's HAProxy with deploy/haproxy/haproxy.cfg, for
# deploy/compose.yaml (which builds it). On the same base as the versor image.
#
# Build:  docker build -t versor-haproxy deploy/haproxy
#         (podman: podman build --format docker -t versor-haproxy deploy/haproxy)
FROM debian:bookworm-slim

SHELL ["/bin/bash", "-o", "pipefail", "-c"]

# HAProxy 2.6, bookworm's (its security updates keep the 2.6 series).
RUN apt-get update \
    && apt-get install -y --no-install-recommends 'haproxy=2.6.*' \
    && apt-get clean \
    && rm -rf /var/lib/apt/lists/*

COPY haproxy.cfg /etc/haproxy/haproxy.cfg
RUN haproxy -c -f /etc/haproxy/haproxy.cfg

# The package's unprivileged user; the ports are above 1024 and nothing is written.
USER haproxy
EXPOSE 8080 8404

# SIGUSR1 is HAProxy's soft stop: stop listening, let the requests in flight finish (for at
# most hard-stop-after, 25 s), then exit. SIGTERM would drop them at once.
STOPSIGNAL SIGUSR1

ENTRYPOINT ["haproxy", "-db", "-f", "/etc/haproxy/haproxy.cfg"]
