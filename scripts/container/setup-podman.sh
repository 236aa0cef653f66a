#!/usr/bin/env bash
# Prepare this machine to build and run the versor image with rootful podman:
#   1. install podman and its helpers with apt when they are missing;
#   2. write a containers.conf that fits a sandbox without CAP_SYS_RESOURCE and
#      without a systemd cgroup manager (printed path: export it as CONTAINERS_CONF);
#   3. when no image named debian:bookworm-slim exists locally (no registry is
#      reachable), make a stand-in for it with debootstrap, cached between runs.
#
# Usage: scripts/container/setup-podman.sh        (as root; idempotent)
# Env:   VERSOR_CONTAINER_CACHE  cache folder (default /var/cache/versor-container)
set -euo pipefail

CACHE_DIR=${VERSOR_CONTAINER_CACHE:-/var/cache/versor-container}
BASE_IMAGE=docker.io/library/debian:bookworm-slim
BASE_TAR=$CACHE_DIR/debian-bookworm-slim.tar
BASE_STAMP=$CACHE_DIR/debian-bookworm-slim.stamp
IMPORTED=$CACHE_DIR/debian-bookworm-slim.imported
MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
# Bump when the recipe below changes, so that a cached tar is made anew.
RECIPE=3

log() { printf '[setup-podman] %s\n' "$*" >&2; }
die() { log "error: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || die "run as root (rootful podman, apt-get and debootstrap need it)"
mkdir -p "$CACHE_DIR"

# 1. Packages ---------------------------------------------------------------
packages=(podman runc debootstrap netavark aardvark-dns uidmap iptables conmon)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
    log "installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    timeout 600 apt-get update -qq
    timeout 600 apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# 2. containers.conf ----------------------------------------------------------
# Limits must stay inside the hard limits of this process (no CAP_SYS_RESOURCE);
# crun cannot drive the hybrid cgroup layout here, runc with cgroupfs can.
nofile=$(ulimit -Hn)
nproc=$(ulimit -Hu)
[ "$nofile" = unlimited ] && nofile=1048576
if [ "$nproc" = unlimited ] || [ "$nproc" -gt 32768 ]; then nproc=32768; fi
conf=$CACHE_DIR/containers.conf
cat >"$conf.tmp" <<CONF
# Written by scripts/container/setup-podman.sh
[containers]
default_ulimits = ["nofile=$nofile:$nofile", "nproc=$nproc:$nproc"]

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"

[network]
network_backend = "netavark"
CONF
mv "$conf.tmp" "$conf"
export CONTAINERS_CONF=$conf

# 3. Base image -------------------------------------------------------------
# What goes into the stand-in: the recipe version and the extra CA certificates
# this host trusts (outgoing HTTPS may pass a TLS-inspecting proxy).
ca_files=()
if [ -d /usr/local/share/ca-certificates ]; then
    while IFS= read -r -d '' f; do ca_files+=("$f"); done \
        < <(find /usr/local/share/ca-certificates -type f -name '*.crt' -print0 | sort -z)
fi
stamp="recipe=$RECIPE mirror=$MIRROR ca=$(cat /dev/null "${ca_files[@]}" | sha256sum | cut -c1-16)"

# An image of that name that this script did not import (a real one) is used as it is;
# a stand-in made by an older recipe is made again.
if podman image exists "$BASE_IMAGE"; then
    present=$(podman image inspect --format '{{.Id}}' "$BASE_IMAGE")
    read -r ours ours_stamp <"$IMPORTED" 2>/dev/null || ours=
    if [ "$present" != "$ours" ] || [ "$ours_stamp" = "$stamp" ]; then
        log "$BASE_IMAGE is present"
        echo "$conf"
        exit 0
    fi
    log "$BASE_IMAGE is a stand-in from an older recipe: making it again"
    podman rmi --force "$BASE_IMAGE" >/dev/null
fi

if [ ! -s "$BASE_TAR" ] || [ "$(cat "$BASE_STAMP" 2>/dev/null)" != "$stamp" ]; then
    log "making a stand-in for $BASE_IMAGE with debootstrap (about a minute)"
    rootfs=$(mktemp -d "$CACHE_DIR/rootfs.XXXXXX")
    trap 'rm -rf "$rootfs" "$BASE_TAR.tmp"' EXIT
    timeout 900 debootstrap --variant=minbase bookworm "$rootfs" "$MIRROR" >"$CACHE_DIR/debootstrap.log" 2>&1 \
        || { tail -n 20 "$CACHE_DIR/debootstrap.log" >&2; die "debootstrap failed"; }

    # Match the official slim image: deb822 sources with updates and security,
    # no docs, man pages or translations installed by later apt-get calls.
    rm -f "$rootfs/etc/apt/sources.list"
    cat >"$rootfs/etc/apt/sources.list.d/debian.sources" <<'SRC'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://deb.debian.org/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    cat >"$rootfs/etc/dpkg/dpkg.cfg.d/docker" <<'DPKG'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/groff/*
path-exclude /usr/share/info/*
path-exclude /usr/share/lintian/*
path-exclude /usr/share/linda/*
path-exclude /usr/share/locale/*
DPKG
    echo 'Acquire::Languages "none";' >"$rootfs/etc/apt/apt.conf.d/docker-no-languages"
    cat >"$rootfs/etc/apt/apt.conf.d/docker-clean" <<'APT'
DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
APT::Update::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
Dir::Cache::pkgcache "";
Dir::Cache::srcpkgcache "";
APT
    find "$rootfs/usr/share/doc" -mindepth 1 -not -name copyright -not -type d -delete
    rm -rf "$rootfs"/usr/share/{man,groff,info,lintian,linda,locale}/*
    rm -rf "$rootfs"/var/lib/apt/lists/* "$rootfs"/var/cache/apt/*.bin "$rootfs"/var/cache/apt/archives/*.deb

    # Trust the host's extra CAs once ca-certificates gets installed in a build
    # (its postinst runs update-ca-certificates, which reads this folder).
    if [ "${#ca_files[@]}" -gt 0 ]; then
        mkdir -p "$rootfs/usr/local/share/ca-certificates"
        cp "${ca_files[@]}" "$rootfs/usr/local/share/ca-certificates/"
    fi

    tar --numeric-owner -C "$rootfs" -cf "$BASE_TAR.tmp" .
    mv "$BASE_TAR.tmp" "$BASE_TAR"
    echo "$stamp" >"$BASE_STAMP"
    rm -rf "$rootfs"
    trap - EXIT
else
    log "using cached $BASE_TAR"
fi

log "importing $BASE_IMAGE"
timeout 300 podman import --quiet --change 'CMD ["bash"]' --change 'ENV LANG=C.UTF-8' \
    "$BASE_TAR" "$BASE_IMAGE" >/dev/null
echo "$(podman image inspect --format '{{.Id}}' "$BASE_IMAGE") $stamp" >"$IMPORTED"
echo "$conf"
