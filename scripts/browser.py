"""Headless Chromium from Debian's packages, driven by Selenium: the browser test's driver and
the README's picture of the playground.

    python -m scripts.browser --install       # chromium and chromium-driver, with apt if missing
    python -m scripts.browser --screenshot docs/playground.png   # serve, open /, save a picture

No browser is downloaded: Chromium and its driver are Debian's ``chromium`` and
``chromium-driver``, installed on demand by ``processes.debian_command`` (as root).
"""

import argparse
import base64
import json
import os
import shutil
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service

from scripts.processes import HOST, PROJECT_DIR, ServerProcess, debian_command, free_port

#: (command, Debian package)
CHROMIUM = ("chromium", "chromium")
CHROMEDRIVER = ("chromedriver", "chromium-driver")
DESKTOP = (1280, 1000)
PHONE_WIDTH = 375

# Chromium's own traffic (updates, sync, metrics) is off: the page's requests are what counts.
CHROMIUM_FLAGS = (
    "--headless=new",
    "--no-sandbox",  # runs as root in CI
    "--disable-dev-shm-usage",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-default-apps",
    "--disable-extensions",
    "--disable-sync",
    "--no-first-run",
    "--no-pings",
    "--hide-scrollbars",
    "--force-color-profile=srgb",
    "--lang=en-US",
)


def find_browser(install: bool) -> tuple[str, str] | None:
    """The paths of chromium and chromedriver; with ``install``, apt-get installs what is
    missing first (as root). None when either is missing."""
    found = []
    for command, package in (CHROMIUM, CHROMEDRIVER):
        path = debian_command(command, package) if install else shutil.which(command)
        if path is None:
            return None
        found.append(path)
    return found[0], found[1]


def start_chromium(paths: tuple[str, str], width: int, height: int) -> webdriver.Chrome:
    """A headless Chromium with a window of ``width`` x ``height`` CSS pixels that records
    its console (``browser`` log) and its network events (``performance`` log)."""
    options = Options()
    options.binary_location = paths[0]
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--window-size={width},{height}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(options=options, service=Service(executable_path=paths[1]))


def emulate_width(driver: webdriver.Chrome, width: int, height: int, scale: float = 1) -> None:
    """Lay the page out for a viewport ``width`` CSS pixels wide (a phone at 375)."""
    driver.execute_cdp_cmd(
        "Emulation.setDeviceMetricsOverride",
        {"width": width, "height": height, "deviceScaleFactor": scale, "mobile": width < 600},
    )


def full_page_png(driver: webdriver.Chrome) -> bytes:
    """A picture of the whole page, not only of the viewport."""
    metrics = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})
    size = metrics["cssContentSize"]
    shot = driver.execute_cdp_cmd(
        "Page.captureScreenshot",
        {
            "format": "png",
            "captureBeyondViewport": True,
            "clip": {"x": 0, "y": 0, "width": size["width"], "height": size["height"], "scale": 1},
        },
    )
    return base64.b64decode(shot["data"])


def requested_urls(driver: webdriver.Chrome) -> list[str]:
    """The URLs the page requested since the last call (from the performance log)."""
    urls = []
    for entry in driver.get_log("performance"):  # type: ignore[no-untyped-call]
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    return urls


def foreign(urls: list[str], base_url: str) -> list[str]:
    """The URLs that are not of ``base_url``'s origin (data: and blob: URLs are the page's)."""
    origin = urlsplit(base_url)[:2]
    return [
        url
        for url in urls
        if urlsplit(url).scheme not in ("data", "blob") and urlsplit(url)[:2] != origin
    ]


def wait_for(condition: Callable[[], Any], timeout: float = 15, what: str = "condition") -> Any:
    """Poll ``condition`` until it returns something true; fail after ``timeout`` s."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out waiting for {what}")
        time.sleep(0.05)


@contextmanager
def versor_server() -> Iterator[ServerProcess]:
    """``python -m service`` on a free loopback port, stopped (its process group) at exit."""
    port = free_port()
    env = {
        **os.environ,
        "VERSOR_HOST": HOST,
        "VERSOR_PORT": str(port),
        "VERSOR_LOG_LEVEL": "warning",
    }
    argv = [sys.executable, "-m", "service"]
    with ServerProcess("versor", argv, port, env, ready_path="/ready") as server:
        yield server


def screenshot(target: Path) -> None:
    paths = find_browser(install=True)
    if paths is None:
        raise SystemExit("chromium and chromium-driver are needed (apt-get, as root)")
    with versor_server() as server:
        driver = start_chromium(paths, *DESKTOP)
        try:
            emulate_width(driver, 1200, 860)
            driver.get(server.base_url + "/")
            wait_for(lambda: driver.execute_script("return document.body.dataset.ready"))
            wait_for(lambda: driver.execute_script("return document.body.dataset.pending") == "0")
            target.write_bytes(driver.get_screenshot_as_png())
        finally:
            driver.quit()
    print(
        f"wrote {target.relative_to(PROJECT_DIR) if target.is_relative_to(PROJECT_DIR) else target}"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--install", action="store_true", help="install chromium if missing")
    parser.add_argument("--screenshot", type=Path, help="write a picture of the playground")
    args = parser.parse_args()
    if args.install:
        paths = find_browser(install=True)
        if paths is None:
            print("chromium and chromium-driver are missing (apt-get, as root)", file=sys.stderr)
            return 1
        print(f"browser: {paths[0]}, driver: {paths[1]}")
    if args.screenshot:
        screenshot(args.screenshot.resolve())
    return 0


if __name__ == "__main__":
    sys.exit(main())
