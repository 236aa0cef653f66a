"""Small helpers shared by the tools that start servers and drive them (tests, fuzz, bench,
load): a free loopback port, and a Debian command installed on demand."""

import os
import shutil
import socket
import subprocess

HOST = "127.0.0.1"


def free_port() -> int:
    """An ephemeral TCP port that is free on the loopback interface right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind((HOST, 0))
        port: int = sock.getsockname()[1]
        return port


def debian_command(command: str, package: str) -> str | None:
    """The path of ``command``; if it is missing and this runs as root with apt-get, installs
    Debian's ``package`` first (so a fresh machine needs nothing by hand). None if neither."""
    found = shutil.which(command)
    apt = shutil.which("apt-get")
    if found or not apt or os.geteuid() != 0:
        return found
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    quiet = subprocess.DEVNULL
    for args in (["install", "-y", package], ["update"], ["install", "-y", package]):
        subprocess.run([apt, *args], env=env, stdout=quiet, stderr=quiet, check=False)
        found = shutil.which(command)
        if found:
            return found
    return None
