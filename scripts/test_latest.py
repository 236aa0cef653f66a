"""``make test-latest``: the test suite against the newest releases of the stack versor pins.

    python3 scripts/test_latest.py [PYTEST ARGUMENTS]

(default: make unit's, -n auto -m "not slow and not browser").

Builds ``.venv-latest/`` afresh: the project and its dev tools from the lock files, as
``make install`` does, then ``uv pip install --upgrade`` of FastAPI, Starlette, pydantic,
pydantic-core, uvicorn, httptools, NumPy and orjson. Runs pytest there (without its cache),
then prints which versions ran, the locked ones beside them, and the result. Exits with
pytest's status. Run it before raising a pin: a failure here is what the raise would break.
"""

import re
import subprocess
import sys
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parent.parent
VENV = PROJECT / ".venv-latest"
PYTHON = VENV / "bin" / "python"
LOCK = PROJECT / "requirements" / "dev.lock"
PACKAGES = (
    "fastapi",
    "starlette",
    "pydantic",
    "pydantic-core",
    "uvicorn",
    "httptools",
    "numpy",
    "orjson",
)
PIP = ("-m", "pip", "install", "--quiet", "--disable-pip-version-check")
#: uv (from the dev lock, as make install does) installs the rest.
UV_PIP = (VENV / "bin" / "uv", "pip", "install", "--quiet", "--python", PYTHON)


def run(*argv: str | Path) -> None:
    subprocess.run([str(a) for a in argv], cwd=PROJECT, check=True)


def locked(name: str) -> str:
    pattern = re.compile(rf"^{re.escape(name)}==(\S+)", re.MULTILINE | re.IGNORECASE)
    found = pattern.search(LOCK.read_text())
    return found.group(1) if found else "-"


def installed(name: str) -> str:
    code = f"from importlib.metadata import version; print(version({name!r}))"
    done = subprocess.run([PYTHON, "-c", code], capture_output=True, text=True, check=False)
    return done.stdout.strip() or "not installed"


def lock_excerpt(package: str, target: Path) -> Path:
    """One package's lines (its pin and hashes) from the dev lock, as a requirements file."""
    found = re.search(rf"^{re.escape(package)}==(.*\\\n)*.*", LOCK.read_text(), re.MULTILINE)
    target.write_text((found[0] if found else "") + "\n")
    return target


def main(argv: list[str]) -> int:
    started = time.monotonic()
    print(f"test-latest: building {VENV.name}/ from the lock files ...", flush=True)
    run(sys.executable, "-m", "venv", "--clear", VENV)
    run(PYTHON, *PIP, "--require-hashes", "-r", lock_excerpt("pip", VENV / "pip.lock"))
    run(PYTHON, *PIP, "--require-hashes", "-r", lock_excerpt("uv", VENV / "uv.lock"))
    run(*UV_PIP, "--require-hashes", "-r", LOCK)
    run(*UV_PIP, "--no-deps", "--no-build-isolation", "-e", ".", "-e", "./clients/python")
    print(f"test-latest: uv pip install --upgrade {' '.join(PACKAGES)} ...", flush=True)
    run(*UV_PIP, "--upgrade", *PACKAGES)
    arguments = argv or ["-n", "auto", "--dist", "worksteal", "-m", "not slow and not browser"]
    pytest = [str(PYTHON), "-m", "pytest", "-p", "no:cacheprovider", *arguments]
    status = subprocess.run(pytest, cwd=PROJECT, check=False).returncode
    width = max(map(len, PACKAGES))
    print(
        f"\ntest-latest: the suite against the newest releases ({time.monotonic() - started:.0f} s)"
    )
    print(f"  {'package'.ljust(width)}  {'ran':>12}  {'locked':>12}")
    for name in PACKAGES:
        now, pinned = installed(name), locked(name)
        mark = "" if now == pinned else "  (newer)"
        print(f"  {name.ljust(width)}  {now:>12}  {pinned:>12}{mark}")
    verdict = "passed" if status == 0 else f"FAILED (pytest exit {status})"
    print(f"test-latest: {verdict}: pytest {' '.join(arguments)}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
