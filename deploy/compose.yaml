# versor scaled out on one host: VERSOR_REPLICAS replicas (default 3) of the versor image
# behind HAProxy (deploy/haproxy/). Only the balancer is published, on
# 127.0.0.1:VERSOR_BALANCER_PORT (default 8080); its per-replica statistics are on
# 127.0.0.1:VERSOR_STATS_PORT/stats (default 8404).
#
#   make compose-up                      build both images once, up, wait until healthy
#   VERSOR_REPLICAS=5 make compose-up    5 replicas
#   make compose-down                    everything, whatever VERSOR_REPLICAS was
#
# By hand with Docker: `docker compose -f deploy/compose.yaml up --build -d` (one build per
# service) and `docker compose -f deploy/compose.yaml down`. With podman-compose, build the
# images first (it builds once per replica, in parallel, and in the OCI format without
# --format docker) and take the project down with `down --remove-orphans` (without it, only
# the VERSOR_REPLICAS replicas it is told now).
#
# The time limits nest (see deploy/haproxy/haproxy.cfg): VERSOR_SHUTDOWN_TIMEOUT 8 s <
# the replicas' stop_grace_period 15 s; HAProxy's timeout server 30 s; its hard-stop-after
# 25 s < its stop_grace_period 30 s.
name: versor

services:
  versor:
    # The image of the README's `docker build -t versor:0.1.0 .`, shared by every replica.
    image: ${VERSOR_IMAGE:-versor:0.1.0}
    build:
      context: ..
      dockerfile: Dockerfile
    deploy:
      mode: replicated
      replicas: ${VERSOR_REPLICAS:-3}
    environment:
      VERSOR_WORKERS: "1"
      VERSOR_SHUTDOWN_TIMEOUT: "8"
      VERSOR_LOG_LEVEL: warning
    # Reached only through the balancer, on the Compose network.
    expose:
      - "8000"
    # The image's HEALTHCHECK, here too: an image built in the OCI format (podman's default)
    # has none. Without systemd podman runs it only when asked (`podman healthcheck run`).
    healthcheck:
      test: ["CMD", "/opt/venv/bin/python", "/opt/versor/healthcheck.py"]
      interval: 15s
      timeout: 5s
      start_period: 10s
      retries: 3
    stop_grace_period: 15s
    sysctls:
      # A connection's send buffer starts at 1 MiB (Linux: 16 KiB and growing), so that a
      # 10 000-point JSON answer (about 600 kB) leaves the process in one write; with the
      # balancer's receive buffer below, it is in HAProxy's kernel at once. A replica killed
      # after writing an answer has then delivered all of it, not a truncated part.
      net.ipv4.tcp_wmem: "4096 1048576 4194304"
    read_only: true
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true
    restart: "no"

  balancer:
    image: ${VERSOR_BALANCER_IMAGE:-versor-haproxy:0.1.0}
    build:
      context: haproxy
      dockerfile: Dockerfile
    depends_on:
      - versor
    ports:
      - "127.0.0.1:${VERSOR_BALANCER_PORT:-8080}:8080"
      - "127.0.0.1:${VERSOR_STATS_PORT:-8404}:8404"
    stop_grace_period: 30s
    sysctls:
      # Receive buffers start at 1 MiB (Linux: 128 KiB and growing): see the replicas'.
      net.ipv4.tcp_rmem: "4096 1048576 6291456"
    read_only: true
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true

# podman-compose: one container per replica on the project's network (no pod), named
# versor-versor-1, ... as Docker names them. Docker Compose ignores this.
x-podman:
  in_pod: false
  name_separator_compat: true
