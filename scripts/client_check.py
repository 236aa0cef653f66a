"""``make client-check``: the Python client installs on its own and works, as a user meets it.

Makes a fresh virtual environment, runs ``pip install ./clients/python`` in it (which brings
httpx and NumPy, nothing of the server), checks that the package ships ``py.typed`` and that
no server dependency came along, then runs the client README's Python example with that
environment's interpreter against a server started from this checkout. Exits non-zero on any
failure.
"""

import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from scripts.processes import PROJECT_DIR, ServerProcess, free_port

CLIENT_DIR = PROJECT_DIR / "clients" / "python"
EXAMPLE = re.compile(r"```python\n(?P<code>.*?)```", re.DOTALL)
CHECK = """
import importlib.metadata as m, importlib.resources as r, importlib.util as u
assert r.files("versor_client").joinpath("py.typed").is_file(), "no py.typed"
for name in ("fastapi", "pydantic", "uvicorn", "service"):
    assert u.find_spec(name) is None, f"{name} came with the client"
print("versor-client", m.version("versor-client"), "with httpx", m.version("httpx"),
      "and numpy", m.version("numpy"))
"""


def run(*args: str | Path) -> None:
    argv = [str(arg) for arg in args]
    done = subprocess.run(argv, capture_output=True, text=True, check=False, cwd=PROJECT_DIR)
    if done.returncode != 0:
        sys.exit(f"client-check: {' '.join(argv)} failed:\n{done.stdout}{done.stderr}")


def main() -> int:
    started = time.monotonic()
    code = EXAMPLE.search((CLIENT_DIR / "README.md").read_text())
    if code is None:
        sys.exit("client-check: the client README has no Python example")
    with tempfile.TemporaryDirectory(prefix="versor-client-check-") as tmp:
        venv = Path(tmp) / "venv"
        python = str(venv / "bin" / "python")
        run(sys.executable, "-m", "venv", venv)
        run(python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", CLIENT_DIR)
        took = time.monotonic() - started
        print(f"client-check: pip install ./clients/python in a fresh venv: {took:.1f} s")
        subprocess.run([python, "-c", CHECK], check=True, cwd=tmp)
        port = free_port()
        argv = [sys.executable, "-m", "service", "--port", str(port)]
        env = dict(os.environ, VERSOR_LOG_LEVEL="warning")
        with ServerProcess("versor", argv, port, env, "/health") as server:
            example = code["code"].replace("http://127.0.0.1:8000", server.base_url)
            subprocess.run([python, "-c", example], check=True, cwd=tmp)  # not from the checkout
    took = time.monotonic() - started
    print(f"client-check: the README example ran against a live server; {took:.1f} s in all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
