"""The TypeScript client the playground loads: ``service/web/static/client/``.

It is the ES modules tsc makes of ``clients/typescript/src`` (no types, no source maps), kept
in the service's static files so that the image and the page need no Node and nothing from
another origin. ``make web-client`` rewrites it; the test here fails, naming the files,
where it is not what a fresh build of the client gives (``make ts-client-test`` runs it
after installing the client's npm packages). The other tests need no Node: the copy is
served as JavaScript modules whose relative imports all resolve within it.
"""

import re
import shutil
import subprocess
from pathlib import Path

import httpx
import pytest

from service.web.pages import STATIC_DIR

CLIENT = STATIC_DIR / "client"
SOURCE = Path(__file__).resolve().parents[2] / "clients" / "typescript"
TSC = SOURCE / "node_modules" / ".bin" / "tsc"
# As the Makefile's web-client target builds it.
BUILD_FLAGS = ("--declaration", "false", "--sourceMap", "false")
IMPORT = re.compile(r"""^(?:import|export)\b[^;]*?\bfrom\s+"([^"]+)";""", re.MULTILINE)


def files(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in root.rglob("*") if p.is_file()}


def test_the_served_copy_is_a_fresh_build_of_the_client(tmp_path: Path) -> None:
    if shutil.which("node") is None or not TSC.exists():
        pytest.skip("no clients/typescript/node_modules: make ts-client-test or make web-client")
    out = tmp_path / "client"
    subprocess.run(
        [str(TSC), "-p", str(SOURCE / "tsconfig.json"), "--outDir", str(out), *BUILD_FLAGS],
        check=True,
        capture_output=True,
        timeout=300,
    )
    built, served = files(out), files(CLIENT)
    assert sorted(built) == sorted(served), "make web-client rewrites the copy"
    stale = [name for name in built if built[name] != served[name]]
    assert stale == [], f"{stale} differ from a fresh build: make web-client rewrites them"


def test_the_copy_holds_the_client_modules_and_nothing_else() -> None:
    served = files(CLIENT)
    assert "index.js" in served
    assert "client.js" in served
    assert all(name.endswith(".js") for name in served), sorted(served)
    assert b"export class VersorClient" in served["client.js"]
    assert not any(b"sourceMappingURL" in text for text in served.values())


def test_every_import_of_the_copy_is_a_file_of_the_copy() -> None:
    for name, text in files(CLIENT).items():
        for target in IMPORT.findall(text.decode()):
            assert target.startswith("./") or target.startswith("../"), (name, target)
            resolved = (CLIENT / name).parent / target
            assert resolved.resolve().is_relative_to(CLIENT.resolve()), (name, target)
            assert resolved.is_file(), (name, target)


@pytest.mark.contract
def test_the_copy_is_served_as_javascript(client: httpx.Client) -> None:
    for name in ("index.js", "client.js", "generated/endpoints.js"):
        response = client.get(f"/static/client/{name}")
        assert response.status_code == 200, name
        assert response.headers["content-type"].split(";")[0] in (
            "text/javascript",
            "application/javascript",
        )
        assert response.content == (CLIENT / name).read_bytes()
