"""Vendor the Swagger UI and ReDoc bundles the docs pages serve (``make vendor-web``).

Each package is fetched from the npm registry with ``npm pack`` (which checks the tarball
against the registry's sha512 integrity), and only the files the pages load are copied, with
their licenses, into ``service/web/static/vendor/<name>/``. ``vendor.json`` there records the
package, its version, the tarball's integrity and the sha256 of every copied file; a test
checks the files against it, so an edit by hand does not go unnoticed.

    python -m scripts.vendor_web_assets                       # the pinned versions below
    python -m scripts.vendor_web_assets --swagger-ui 5.37.0   # move one of them

ReDoc stays on its 2.x line: the 3.x bundles send telemetry to the vendor's host by default.
The 2.x bundle loads the vendor's logo from its CDN into the sidebar; PATCHES replaces that
URL with an empty inline image (each patch must match exactly once, so that a new version
that moved it is noticed), and the manifest lists the patches applied.
"""

import argparse
import base64
import hashlib
import json
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

VENDOR_DIR = Path(__file__).resolve().parent.parent / "service" / "web" / "static" / "vendor"
MANIFEST = VENDOR_DIR / "vendor.json"

#: Directory name -> (npm package, pinned version, files to copy from the tarball's package/).
PACKAGES: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "swagger-ui": (
        "swagger-ui-dist",
        "5.36.0",
        (
            "swagger-ui-bundle.js",
            "swagger-ui-bundle.js.LICENSE.txt",
            "swagger-ui.css",
            "LICENSE",
            "NOTICE",
        ),
    ),
    "redoc": (
        "redoc",
        "2.5.4",
        (
            "bundles/redoc.standalone.js",
            "bundles/redoc.standalone.js.LICENSE.txt",
            "LICENSE",
        ),
    ),
}

#: (directory, file) -> [(what, upstream text, replacement)], applied to the copied file.
EMPTY_SVG = "data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg' width='1' height='1'/%3E"
PATCHES: dict[tuple[str, str], list[tuple[str, str, str]]] = {
    ("redoc", "redoc.standalone.js"): [
        (
            "the sidebar's logo is not loaded from cdn.redoc.ly",
            '"https://cdn.redoc.ly/redoc/logo-mini.svg"',
            f'"{EMPTY_SVG}"',
        ),
    ],
}


def _pack(package: str, version: str, into: Path) -> tuple[Path, str]:
    """Download ``package@version`` with npm; return the tarball and its sha512 integrity."""
    result = subprocess.run(
        ["npm", "pack", f"{package}@{version}", "--json", "--pack-destination", str(into)],
        check=True,
        capture_output=True,
        text=True,
        cwd=into,
    )
    (info,) = json.loads(result.stdout)
    tarball = into / info["filename"]
    digest = base64.b64encode(hashlib.sha512(tarball.read_bytes()).digest()).decode()
    if info["integrity"] != f"sha512-{digest}":
        raise SystemExit(f"{package}@{version}: the tarball does not match its integrity")
    return tarball, str(info["integrity"])


def vendor(versions: dict[str, str]) -> dict[str, dict[str, object]]:
    manifest: dict[str, dict[str, object]] = {}
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch)
        for name, (package, _, files) in PACKAGES.items():
            version = versions[name]
            tarball, integrity = _pack(package, version, work)
            target = VENDOR_DIR / name
            shutil.rmtree(target, ignore_errors=True)
            target.mkdir(parents=True)
            hashes = {}
            with tarfile.open(tarball) as archive:
                for member in files:
                    source = archive.extractfile(f"package/{member}")
                    if source is None:
                        raise SystemExit(f"{package}@{version} has no {member}")
                    data = source.read()
                    for _, old, new in PATCHES.get((name, Path(member).name), []):
                        if data.count(old.encode()) != 1:
                            raise SystemExit(f"{package}@{version}: {member} has no one {old}")
                        data = data.replace(old.encode(), new.encode())
                    (target / Path(member).name).write_bytes(data)
                    hashes[Path(member).name] = hashlib.sha256(data).hexdigest()
            manifest[name] = {
                "package": package,
                "version": version,
                "integrity": integrity,
                "files": hashes,
                "patches": [
                    f"{file}: {what}"
                    for (directory, file), patches in PATCHES.items()
                    if directory == name
                    for what, _, _ in patches
                ],
            }
    return manifest


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    for name, (package, version, _) in PACKAGES.items():
        parser.add_argument(f"--{name}", default=version, help=f"{package} version ({version})")
    args = parser.parse_args()
    versions = {name: getattr(args, name.replace("-", "_")) for name in PACKAGES}
    manifest = vendor(versions)
    MANIFEST.write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    for name, entry in manifest.items():
        print(f"vendored {entry['package']}@{entry['version']} into {name}/")
    print("update the pinned versions in scripts/vendor_web_assets.py if you moved one")
    return 0


if __name__ == "__main__":
    sys.exit(main())
