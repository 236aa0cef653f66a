"""The playground and the docs pages in a real browser (``make browser-test``).

Headless Chromium from Debian's packages, driven by Selenium, against ``python -m service`` on
a loopback port (or the server at ``VERSOR_TEST_BASE_URL``). The playground calls the API
through the TypeScript client (the copy the service serves in static/client/), so these tests
run the client in a real browser too. Every number the playground shows is compared with what
the API answers for the same request; every test fails on a console error, on a
Content-Security-Policy violation or on a request to another origin. The one kind of console
entry allowed is Chromium's note that an API request got a 4xx answer, and only where a test
sends a bad value on purpose (Enter on a non-unit quaternion): typing, key by key, sends only
complete candidates, and the test that types so allows no console entry at all. The forms for
endpoints the server does not list in /openapi.json must be disabled, and are exercised when
it does.

A page served from a second loopback port (another origin, tests/pages/cross-origin.html)
calls the API with the same client: it reads the answers with ``VERSOR_CORS_ORIGINS`` set to
its origin, and the browser refuses them without. Screenshots go to build/browser/.
"""

import functools
import itertools
import json
import math
import os
import re
import shutil
import struct
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any
from urllib.parse import quote, urlsplit

import httpx
import pytest
from selenium.webdriver import Chrome
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.remote.webelement import WebElement
from selenium.webdriver.support.ui import Select

from scripts.browser import (
    DESKTOP,
    PHONE_WIDTH,
    emulate_width,
    find_browser,
    foreign,
    full_page_png,
    requested_urls,
    start_chromium,
    versor_server,
    wait_for,
)
from scripts.processes import PROJECT_DIR
from service.app import create_app
from service.settings import Settings
from service.web.pages import STATIC_DIR
from tests.support import ok, spec
from tests.support.formats import npy_bytes, read_npy
from tests.support.servers import BASE_URL_VARIABLE, serve

pytestmark = pytest.mark.browser

API_REFUSAL = re.compile(
    r"\S+/v1/\S+ - Failed to load resource: the server responded with a status of 4\d\d .*"
)
SHOTS = PROJECT_DIR / "build" / "browser"
OTHER_ORIGIN_PAGES = Path(__file__).resolve().parents[1] / "pages"
# Installed in every document before its own scripts: the policy violations it reports.
RECORD_VIOLATIONS = """
window.cspViolations = [];
document.addEventListener("securitypolicyviolation", (event) => window.cspViolations.push(
  `${event.effectiveDirective} refused ${event.blockedURI} (${event.sourceFile})`,
));
"""
CORS_REFUSAL = re.compile(
    r".* from origin '[^']+' has been blocked by CORS policy: Response to preflight request "
    r"doesn't pass access control check: .*"
)
C = 0.7071067811865476
# The endpoints that may or may not be there: the page enables their forms from the spec.
OPTIONAL_PATHS = {
    "euler": ("/v1/rotations/from-euler", "/v1/rotations/to-euler"),
    "rotation-vector": ("/v1/rotations/from-rotation-vector", "/v1/rotations/to-rotation-vector"),
    "slerp": ("/v1/rotations/slerp",),
    "transform": (
        "/v1/transforms/to-matrix",
        "/v1/transforms/to-dual-quaternion",
        "/v1/transforms/to-exp-coords",
    ),
    "screw": ("/v1/transforms/interpolate",),
}
# The element each of them disables.
OPTIONAL_FORMS = {
    "euler": "form-euler",
    "rotation-vector": "form-rotation-vector",
    "slerp": "slerp",
    "transform": "transform-inputs",
    "screw": "screw",
}


class Page:
    """The browser on one server: helpers to drive the playground and read what it shows."""

    def __init__(self, driver: Chrome, base_url: str, api: httpx.Client) -> None:
        self.driver = driver
        self.base_url = base_url
        self.api = api
        self.spec: dict[str, Any] = api.get("/openapi.json").json()

    def open(self, path: str = "/") -> None:
        self.driver.get(self.base_url + path)
        if path == "/":
            wait_for(lambda: self.script("return document.body.dataset.ready"), what="playground")
            self.settle()

    def script(self, source: str, *args: Any) -> Any:
        return self.driver.execute_script(source, *args)

    def settle(self) -> None:
        wait_for(lambda: self.script("return document.body.dataset.pending") == "0", what="answers")

    def require(self, name: str) -> None:
        """The form's endpoints must be listed: this project's server has them all. A server
        elsewhere (VERSOR_TEST_BASE_URL) may be older, and its missing forms are skipped."""
        missing = [path for path in OPTIONAL_PATHS[name] if path not in self.spec["paths"]]
        if missing and os.environ.get(BASE_URL_VARIABLE):
            pytest.skip(f"the server at {self.base_url} does not offer {', '.join(missing)}")
        assert missing == [], f"the spec does not list {missing}"

    def inputs(self, form: str, key: str) -> list[WebElement]:
        found = self.driver.find_elements(By.CSS_SELECTOR, f"#{form} [data-key='{key}'] input")
        assert found, (form, key)
        return found

    def type(self, form: str, key: str, values: list[Any]) -> None:
        """Type ``values`` into the inputs of ``key``, then wait for what they sent."""
        fields = self.inputs(form, key)
        assert len(fields) == len(values)
        for field, value in zip(fields, values, strict=True):
            field.send_keys(Keys.CONTROL, "a")
            field.send_keys(Keys.DELETE)
            field.send_keys(str(value))
        self.settle()

    def type_slowly(self, form: str, key: str, values: list[Any]) -> None:
        """Clear the inputs of ``key``, then type ``values`` one key at a time, waiting after
        each key until the page has settled (a person slower than its debounce)."""
        fields = self.inputs(form, key)
        assert len(fields) == len(values)
        for field in fields:
            field.send_keys(Keys.CONTROL, "a")
            field.send_keys(Keys.DELETE)
            self.settle()
        for field, value in zip(fields, values, strict=True):
            for key_ in str(value):
                field.send_keys(key_)
                self.settle()

    def enter(self, form: str, key: str) -> None:
        """Press Enter in the last input of ``key``: the form is sent as it is."""
        self.inputs(form, key)[-1].send_keys(Keys.ENTER)
        self.settle()

    def hint(self, form: str, key: str) -> str:
        node = self.driver.find_element(By.CSS_SELECTOR, f"#{form} [data-key='{key}'] .hint-line")
        return str(node.text) if node.is_displayed() else ""

    def shown(self, selector: str) -> Any:
        """The value an output holds (its data-value, JSON)."""
        node = self.driver.find_element(By.CSS_SELECTOR, selector)
        return json.loads(node.get_attribute("data-value") or "null")

    def logged(self) -> int:
        return len(self.driver.find_elements(By.CSS_SELECTOR, "#log .entry"))

    def numbers(self, form: str, key: str) -> list[float]:
        return [float(field.get_attribute("value") or "nan") for field in self.inputs(form, key)]

    def error(self, form: str, key: str) -> str:
        node = self.driver.find_element(By.CSS_SELECTOR, f"#{form} [data-key='{key}'] .error")
        return str(node.text) if node.is_displayed() else ""

    def curls(self) -> list[str]:
        return [pre.text for pre in self.driver.find_elements(By.CSS_SELECTOR, "#log .curl")]

    def entries(self) -> list[tuple[str, str, str, str]]:
        """The requests panel, newest first: (method and path, status, curl, answer)."""

        def text(entry: WebElement, part: str) -> str:
            return str(entry.find_element(By.CSS_SELECTOR, part).get_attribute("textContent"))

        return [
            (text(e, ".path"), text(e, ".code"), text(e, ".curl"), text(e, ".answer"))
            for e in self.driver.find_elements(By.CSS_SELECTOR, "#log .entry")
        ]

    def canvas_pixels(self) -> tuple[int, str]:
        """How many pixels differ from the background, and the picture as a data URL."""
        counted = self.script(
            """const c = document.getElementById('view');
            const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            let n = 0;
            for (let i = 0; i < d.length; i += 4) {
              if (d[i] !== 247 || d[i + 1] !== 248 || d[i + 2] !== 251) n++;
            }
            return [n, c.toDataURL()];"""
        )
        return int(counted[0]), str(counted[1])

    def check_clean(self) -> None:
        """No console error (but 4xx answers of the API), no request to another origin."""
        log = self.driver.get_log("browser")  # type: ignore[no-untyped-call]
        errors = [
            entry["message"]
            for entry in log
            if entry["level"] == "SEVERE" and not API_REFUSAL.fullmatch(entry["message"])
        ]
        assert errors == [], errors
        assert self.script("return window.cspViolations") == []
        elsewhere = foreign(requested_urls(self.driver), self.base_url)
        assert elsewhere == [], elsewhere


@pytest.fixture(scope="module")
def browser_paths() -> tuple[str, str]:
    paths = find_browser(install=False)
    if paths is None:
        pytest.skip("chromium and chromedriver are not installed (make browser-test installs them)")
    return paths


@pytest.fixture(scope="module")
def server_url() -> Iterator[str]:
    external = os.environ.get(BASE_URL_VARIABLE)
    if external:
        yield external.rstrip("/")
        return
    with versor_server() as running:
        yield running.base_url


@pytest.fixture(scope="module")
def driver(browser_paths: tuple[str, str]) -> Iterator[Chrome]:
    chrome = start_chromium(browser_paths, *DESKTOP)
    chrome.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": RECORD_VIOLATIONS})
    try:
        yield chrome
    finally:
        chrome.quit()


@pytest.fixture
def page(driver: Chrome, server_url: str) -> Iterator[Page]:
    emulate_width(driver, *DESKTOP)
    with httpx.Client(base_url=server_url, timeout=30) as api:
        browser = Page(driver, server_url, api)
        driver.get_log("browser")  # type: ignore[no-untyped-call]  # what earlier tests left
        requested_urls(driver)
        yield browser
        browser.check_clean()


# --- The API docs (first: the longest tests, shared best by two processes when they start) ---


def found_in(element: WebElement, selector: str) -> Callable[[], list[WebElement]]:
    return lambda: element.find_elements(By.CSS_SELECTOR, selector)


def texts_in(element: WebElement, selector: str) -> Callable[[], list[str]]:
    return lambda: [e.text for e in element.find_elements(By.CSS_SELECTOR, selector) if e.text]


def operations(spec: dict[str, Any]) -> list[tuple[str, str, str]]:
    """(method, path, summary) of every operation the spec lists."""
    return [
        (method, path, operation["summary"])
        for path, item in spec["paths"].items()
        for method, operation in item.items()
    ]


def one_per_operation(page: Page, selector: str, count: int) -> list[WebElement]:
    """The page's elements matching ``selector``, once there are ``count`` of them."""

    def found() -> list[WebElement]:
        elements = page.driver.find_elements(By.CSS_SELECTOR, selector)
        return elements if len(elements) == count else []

    return list(wait_for(found, what=f"the {count} operations"))


#: The spec's tags: "Try it out" is run tag by tag, so that two test processes share the work.
TAGS = sorted({op["tags"][0] for item in spec()["paths"].values() for op in item.values()})


@pytest.mark.parametrize("tag", TAGS)
def test_swagger_ui_lists_every_operation_and_try_it_out_runs_each_example(
    page: Page, tag: str
) -> None:
    page.open("/docs")
    listed = operations(page.spec)
    blocks = one_per_operation(page, ".opblock", len(listed))
    assert {b.find_element(By.CSS_SELECTOR, ".opblock-summary-path").text for b in blocks} == {
        path for _, path, _ in listed
    }
    if tag == TAGS[0]:  # (one picture of the page)
        SHOTS.mkdir(parents=True, exist_ok=True)
        (SHOTS / "docs.png").write_bytes(page.driver.get_screenshot_as_png())
    tagged = {
        path
        for path, item in page.spec["paths"].items()
        if item.get("post", {}).get("tags") == [tag]
    }
    tried = []
    for block in blocks:
        path = block.find_element(By.CSS_SELECTOR, ".opblock-summary-path").text
        if "opblock-post" not in (block.get_attribute("class") or "") or path not in tagged:
            continue
        tried.append(path)
        page.script("arguments[0].scrollIntoView({block: 'center'})", block)
        block.find_element(By.CSS_SELECTOR, ".opblock-summary-control").click()
        wait_for(found_in(block, "button.execute"), what=path)[0].click()
        status = wait_for(
            texts_in(block, ".live-responses-table tbody .response-col_status"),
            what=f"the answer of {path}",
        )
        assert status == ["200"], path
        body = block.find_element(
            By.CSS_SELECTOR, ".live-responses-table tbody .response-col_description pre"
        )
        example = page.spec["paths"][path]["post"]["responses"]["200"]["content"][
            "application/json"
        ]["example"]
        assert json.loads(body.text) == example, path
        block.find_element(By.CSS_SELECTOR, ".opblock-summary-control").click()  # fold it again
    assert sorted(tried) == sorted(tagged)


def test_redoc_lists_every_operation(page: Page) -> None:
    page.open("/redoc")
    listed = operations(page.spec)
    sections = one_per_operation(page, "[data-section-id^='operation/']", len(listed))
    text = page.driver.find_element(By.TAG_NAME, "body").text
    for _, _, summary in listed:
        assert summary in text, summary
    assert len(sections) == len(listed)


# --- The playground ------------------------------------------------------------------------


def test_typed_quaternion_shows_the_matrix_and_axis_angle_the_api_answers(page: Page) -> None:
    page.open()
    q = [0.9238795325112867, 0.0, 0.3826834323650898, 0.0]  # 45 degrees about y
    page.type("form-quaternion", "quaternion", q)
    matrix = ok(page.api, "/v1/rotations/to-matrix", {"quaternion": q})["matrix"]
    assert page.numbers("form-matrix", "matrix") == [v for row in matrix for v in row]
    axis_angle = ok(page.api, "/v1/rotations/to-axis-angle", {"quaternion": q})
    assert page.numbers("form-axis-angle", "axis") == axis_angle["axis"]
    assert page.numbers("form-axis-angle", "angle") == [axis_angle["angle"]]


def test_each_request_is_shown_as_a_curl_command_that_gives_the_answer_shown(page: Page) -> None:
    page.open()
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    _, code, command, answer = next(
        entry for entry in page.entries() if entry[0] == "POST /v1/rotations/to-matrix"
    )
    assert code == "200"
    assert '"quaternion":[0.5,0.5,0.5,0.5]' in command
    # The answer as the server wrote it: 0.0, not the 0 of a number parsed and printed again.
    assert answer == '{"matrix":[[0.0,0.0,1.0],[1.0,0.0,0.0],[0.0,1.0,0.0]]}'
    if shutil.which("curl") is None:
        pytest.skip("curl is not installed: the command's answer was not checked")
    run = subprocess.run(["bash", "-c", command], capture_output=True, text=True, timeout=30)
    assert run.stdout == answer


def test_typing_quaternions_key_by_key_shows_the_norm_and_logs_no_error(page: Page) -> None:
    page.open()
    page.type_slowly("form-quaternion", "quaternion", ["0.5", "0.5", "", ""])
    so_far = page.hint("form-quaternion", "quaternion")
    assert so_far == "‖q‖ so far: 0.7071067811865476 (2 of 4 components)"
    page.type_slowly("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    assert page.hint("form-quaternion", "quaternion") == "‖q‖ = 1: a unit quaternion"
    matrix = ok(page.api, "/v1/rotations/to-matrix", {"quaternion": [0.5] * 4})["matrix"]
    assert page.numbers("form-matrix", "matrix") == [v for row in matrix for v in row]
    page.type_slowly("pair-inputs", "q1", [C, C, 0, 0])
    page.type_slowly("pair-inputs", "q2", [0.5, 0.5, 0.5, 0.5])
    assert page.hint("pair-inputs", "q2") == "‖q2‖ = 1: a unit quaternion"
    composed = ok(page.api, "/v1/rotations/compose", {"rotations": [[C, C, 0, 0], [0.5] * 4]})
    assert page.shown("#compose-0") == composed["quaternion"]
    # Not one request refused, not one red line in the console.
    assert [code for _, code, _, _ in page.entries() if code != "200"] == []
    assert page.driver.get_log("browser") == []  # type: ignore[no-untyped-call]


def test_non_unit_quaternion_waits_for_enter_then_shows_the_api_message_and_normalize_fixes_it(
    page: Page,
) -> None:
    page.open()
    before = page.logged()
    page.type("form-quaternion", "quaternion", [1.5, 0, 0, 0])
    hint = page.hint("form-quaternion", "quaternion")
    assert hint.startswith("‖q‖ = 1.5: not a unit quaternion yet; Enter sends it as it is.")
    assert page.error("form-quaternion", "quaternion") == ""
    assert page.logged() == before  # nothing sent while it is not a unit quaternion
    page.enter("form-quaternion", "quaternion")
    assert "norm 1.5 is not within 1e-06 of 1" in page.error("form-quaternion", "quaternion")
    field = page.inputs("form-quaternion", "quaternion")[0]
    assert field.get_attribute("aria-invalid") == "true"
    page.driver.find_element(By.CSS_SELECTOR, "#form-quaternion button.normalize").click()
    page.settle()
    normalized = ok(page.api, "/v1/quaternions/normalize", {"quaternion": [1.5, 0, 0, 0]})
    assert page.numbers("form-quaternion", "quaternion") == normalized["quaternion"]
    assert page.error("form-quaternion", "quaternion") == ""
    assert page.numbers("form-matrix", "matrix") == [1, 0, 0, 0, 1, 0, 0, 0, 1]


def test_a_value_that_is_not_a_number_is_named_at_once_and_half_typed_ones_on_enter(
    page: Page,
) -> None:
    page.open()
    page.type("form-axis-angle", "axis", ["0", "x", "1"])
    assert page.error("form-axis-angle", "axis") == '/axis/1: "x" is not a number'
    assert page.inputs("form-axis-angle", "axis")[1].get_attribute("aria-invalid") == "true"
    page.type("form-axis-angle", "axis", ["0", "1e", "-"])
    assert page.error("form-axis-angle", "axis") == ""  # on their way to numbers: no error yet
    # (A slow machine may have sent a whole axis on the way, such as [0, 2, 3]: never these.)
    assert [code for _, code, _, _ in page.entries() if code != "200"] == []
    before = page.logged()
    page.enter("form-axis-angle", "axis")
    assert page.error("form-axis-angle", "axis") == (
        "/axis/1: 1e is not a whole number yet\n/axis/2: - is not a whole number yet"
    )
    assert page.logged() == before  # the client was never asked to send them
    page.type("form-axis-angle", "axis", ["0", "1e0", "-0"])
    assert page.error("form-axis-angle", "axis") == ""
    answer = ok(page.api, "/v1/rotations/from-axis-angle", {"axis": [0, 1, 0], "angle": 1.2})
    assert page.numbers("form-quaternion", "quaternion") == answer["quaternion"]


def test_a_matrix_that_is_not_a_rotation_gets_orthonormalize(page: Page) -> None:
    page.open()
    before = page.logged()
    skewed: list[list[float]] = [[1, 0.1, 0], [0, 1, 0], [0, 0.2, 1]]
    page.type("form-matrix", "matrix", [v for row in skewed for v in row])
    assert page.hint("form-matrix", "matrix").startswith("Not a rotation matrix: max |RᵀR − I| = ")
    assert page.logged() == before
    page.driver.find_element(By.CSS_SELECTOR, "#form-matrix button.orthonormalize").click()
    page.settle()
    q = ok(page.api, "/v1/rotations/from-matrix", {"matrix": skewed, "orthonormalize": True})
    matrix = ok(page.api, "/v1/rotations/to-matrix", {"quaternion": q["quaternion"]})["matrix"]
    assert page.numbers("form-matrix", "matrix") == [v for row in matrix for v in row]
    assert page.hint("form-matrix", "matrix") == ""
    # The other forms follow from that matrix, as the API reads it.
    again = ok(page.api, "/v1/rotations/from-matrix", {"matrix": matrix})["quaternion"]
    assert page.numbers("form-quaternion", "quaternion") == again


def test_no_number_is_cut_off_at_1280_pixels(page: Page) -> None:
    page.open()
    page.type("form-quaternion", "quaternion", [-C, 0, C, 0])  # matrix entries like 2.2e-16
    page.type("pair-inputs", "q1", [-C, 0, 0, -C])
    fields = page.driver.find_elements(By.CSS_SELECTOR, ".numbers input")
    assert len(fields) > 30
    assert any(len(f.get_attribute("value") or "") >= 19 for f in fields)
    cut = page.script(
        """return arguments[0].filter((f) => f.scrollWidth > f.clientWidth)
          .map((f) => `${f.id}: ${f.value}`);""",
        fields,
    )
    assert cut == []


def test_axis_angle_and_matrix_forms_give_the_api_quaternion(page: Page) -> None:
    page.open()
    page.type("form-axis-angle", "axis", [0, 0, 2])
    page.type("form-axis-angle", "angle", [1.5707963267948966])
    answer = ok(
        page.api, "/v1/rotations/from-axis-angle", {"axis": [0, 0, 2], "angle": 1.5707963267948966}
    )
    assert page.numbers("form-quaternion", "quaternion") == answer["quaternion"]
    matrix = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    page.type("form-matrix", "matrix", [v for row in matrix for v in row])
    answer = ok(page.api, "/v1/rotations/from-matrix", {"matrix": matrix})
    assert page.numbers("form-quaternion", "quaternion") == answer["quaternion"]
    axis_angle = ok(page.api, "/v1/rotations/to-axis-angle", {"quaternion": answer["quaternion"]})
    assert page.numbers("form-axis-angle", "axis") == axis_angle["axis"]


def test_scalar_last_order_is_sent_to_the_api_and_labels_follow(page: Page) -> None:
    page.open()
    Select(page.driver.find_element(By.ID, "quaternion-order")).select_by_value("xyzw")
    page.settle()
    labels = page.driver.find_elements(By.CSS_SELECTOR, "#form-quaternion .cell label")
    assert [label.text for label in labels] == ["x", "y", "z", "w"]
    q = [0, 0, C, C]  # x, y, z, w: a quarter turn about z
    page.type("form-quaternion", "quaternion", q)
    matrix = ok(page.api, "/v1/rotations/to-matrix", {"quaternion": q, "order": "xyzw"})["matrix"]
    assert page.numbers("form-matrix", "matrix") == [v for row in matrix for v in row]
    assert any('"order":"xyzw"' in command for command in page.curls())
    page.type("form-axis-angle", "angle", [1.0])
    axis = page.numbers("form-axis-angle", "axis")
    answer = ok(
        page.api, "/v1/rotations/from-axis-angle", {"axis": axis, "angle": 1.0, "order": "xyzw"}
    )
    assert page.numbers("form-quaternion", "quaternion") == answer["quaternion"]


def test_compose_shows_both_products_as_the_api_answers_them(page: Page) -> None:
    page.open()
    q1, q2 = [C, C, 0, 0], [C, 0, 0, C]
    page.type("pair-inputs", "q1", q1)
    page.type("pair-inputs", "q2", q2)
    shown = [
        json.loads(out.get_attribute("data-value") or "null")
        for out in page.driver.find_elements(By.CSS_SELECTOR, "#compose output")
    ]
    assert shown == [
        ok(page.api, "/v1/rotations/compose", {"rotations": [q1, q2]})["quaternion"],
        ok(page.api, "/v1/rotations/compose", {"rotations": [q2, q1]})["quaternion"],
    ]
    assert shown[0] != shown[1]  # the order matters, and the page says which is which
    assert "Rq2 Rq1 = Rq2·q1" in page.driver.find_element(By.CSS_SELECTOR, "#compose .rule").text
    page.driver.find_element(By.CSS_SELECTOR, "#compose .use").click()
    page.settle()
    assert page.numbers("form-quaternion", "quaternion") == shown[0]


def test_3d_view_draws_and_changes_with_the_rotation_and_the_camera(page: Page) -> None:
    page.open()
    drawn, before = page.canvas_pixels()
    assert drawn > 5000  # frames, aircraft, axis and arc: far from blank
    page.type("form-quaternion", "quaternion", [C, 0, 0, C])
    _, turned = page.canvas_pixels()
    assert turned != before
    canvas = page.driver.find_element(By.ID, "view")
    assert "90.0 degrees" in (canvas.get_attribute("aria-label") or "")
    ActionChains(page.driver).click_and_hold(canvas).move_by_offset(60, 20).release().perform()
    _, dragged = page.canvas_pixels()
    assert dragged != turned
    canvas.send_keys(Keys.ARROW_LEFT)
    _, keyed = page.canvas_pixels()
    assert keyed != dragged


def test_forms_are_enabled_for_the_paths_the_server_lists(page: Page) -> None:
    page.open()
    for name in OPTIONAL_PATHS:
        page.require(name)
        form = page.driver.find_element(By.ID, OPTIONAL_FORMS[name])
        assert form.get_attribute("disabled") is None, name
        assert "does not offer" not in form.text, name


def test_forms_are_disabled_where_the_server_does_not_list_their_paths(
    driver: Chrome, browser_paths: tuple[str, str]
) -> None:
    app = create_app(Settings())
    spec = app.openapi()
    listed = {path for paths in OPTIONAL_PATHS.values() for path in paths}
    # What an older server's /openapi.json says: the same, without these paths.
    app.openapi_schema = {
        **spec,
        "paths": {path: item for path, item in spec["paths"].items() if path not in listed},
    }
    with serve(app) as url, httpx.Client(base_url=url, timeout=30) as api:
        emulate_width(driver, *DESKTOP)
        driver.get_log("browser")  # type: ignore[no-untyped-call]  # what earlier tests left
        requested_urls(driver)
        older = Page(driver, url, api)
        older.open()
        for name, paths in OPTIONAL_PATHS.items():
            # Without the transforms, the screw motion is off for the same reason.
            if name == "screw":
                paths = OPTIONAL_PATHS["transform"]
            form = driver.find_element(By.ID, OPTIONAL_FORMS[name])
            assert form.get_attribute("disabled") is not None, name
            assert (form.get_attribute("data-missing") or "").split() == list(paths)
            assert f"does not offer POST {paths[0]}" in form.text
        # The rest of the page still works.
        older.type("form-quaternion", "quaternion", [C, 0, 0, C])
        matrix = ok(api, "/v1/rotations/to-matrix", {"quaternion": [C, 0, 0, C]})["matrix"]
        assert older.numbers("form-matrix", "matrix") == [v for row in matrix for v in row]
        older.check_clean()


def test_controls_have_names_for_screen_readers(page: Page) -> None:
    page.open()
    controls = page.driver.find_elements(By.CSS_SELECTOR, "input, select, button, canvas")
    assert len(controls) > 30
    shown = [c for c in controls if c.is_displayed()]
    unnamed = [c.get_attribute("id") or c.tag_name for c in shown if not c.accessible_name]
    assert unnamed == []


def test_the_page_fits_a_375_pixel_screen(page: Page) -> None:
    emulate_width(page.driver, PHONE_WIDTH, 812, scale=2)
    page.open()
    assert page.script("return document.documentElement.scrollWidth") <= PHONE_WIDTH
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    assert page.numbers("form-matrix", "matrix") == [0, 0, 1, 1, 0, 0, 0, 1, 0]
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "playground-375.png").write_bytes(full_page_png(page.driver))


def test_the_desktop_screenshot_shows_the_drawn_view(page: Page) -> None:
    page.open()
    drawn, _ = page.canvas_pixels()
    assert drawn > 5000  # frames, aircraft, axis and arc: far from blank
    box = page.script(
        "const r = document.getElementById('view').getBoundingClientRect();"
        "return [r.left, r.top, r.right, r.bottom];"
    )
    width, height = DESKTOP
    assert 0 <= box[0] < box[2] <= width  # the view is in the picture
    assert 0 <= box[1] < box[3] <= height
    png = page.driver.get_screenshot_as_png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", png[16:24]) == DESKTOP  # IHDR: the whole desktop viewport
    SHOTS.mkdir(parents=True, exist_ok=True)
    (SHOTS / "playground-desktop.png").write_bytes(png)


def test_euler_sequence_picker_offers_exactly_the_24_sequences_the_api_accepts(
    page: Page,
) -> None:
    page.open()
    page.require("euler")
    picker = Select(page.driver.find_element(By.ID, "euler-sequence"))
    offered = [o.get_attribute("value") or "" for o in picker.options]
    candidates = ["".join(letters) for letters in itertools.product("xyz", repeat=3)]
    candidates += [c.upper() for c in candidates]
    accepted = [
        c
        for c in candidates
        if page.api.post(
            "/v1/rotations/to-euler", json={"quaternion": [1, 0, 0, 0], "sequence": c}
        ).status_code
        == 200
    ]
    assert len(offered) == 24
    assert sorted(offered) == sorted(accepted)
    assert {o for o in offered if o.islower()} == {o.lower() for o in offered}
    groups = page.driver.find_elements(By.CSS_SELECTOR, "#euler-sequence optgroup")
    assert [g.get_attribute("label") for g in groups] == [
        "Extrinsic: about the fixed axes",
        "Intrinsic: about the body's axes",
    ]
    assert picker.first_selected_option.get_attribute("value") == "ZYX"
    labels = page.driver.find_elements(By.CSS_SELECTOR, "#form-euler .cell label")
    assert [label.text for label in labels] == ["about Z′ (°)", "about Y′ (°)", "about X′ (°)"]


@pytest.mark.parametrize("sequence", ["xyz", "ZYX", "zxz", "YXY"])
def test_euler_form_shows_the_api_answers_in_degrees_and_radians(page: Page, sequence: str) -> None:
    page.open()
    page.require("euler")
    Select(page.driver.find_element(By.ID, "euler-sequence")).select_by_value(sequence)
    page.settle()
    degrees = page.driver.find_element(By.ID, "euler-degrees")
    assert degrees.is_selected()
    page.type("form-euler", "angles", [30, 20, 10])
    body = {"sequence": sequence, "angles": [30, 20, 10], "degrees": True}
    q = ok(page.api, "/v1/rotations/from-euler", body)["quaternion"]
    assert page.numbers("form-quaternion", "quaternion") == q
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    for in_degrees in (True, False):
        back = ok(
            page.api,
            "/v1/rotations/to-euler",
            {"quaternion": [0.5, 0.5, 0.5, 0.5], "sequence": sequence, "degrees": in_degrees},
        )
        assert back["gimbal_lock"] is False
        assert page.numbers("form-euler", "angles") == back["angles"]
        assert not page.driver.find_element(By.ID, "euler-flag").is_displayed()
        if in_degrees:
            degrees.click()  # to radians: the page asks the API again
            page.settle()
    unit = page.driver.find_element(By.CSS_SELECTOR, "#form-euler .cell label").text
    assert unit.endswith("(rad)")


@pytest.mark.parametrize(
    ("sequence", "angles"),
    [("ZYX", [0.3, math.pi / 2, 0.2]), ("xyz", [0.3, -math.pi / 2, 0.2]), ("zxz", [0.3, 0.0, 0.2])],
)
def test_euler_form_flags_gimbal_lock_when_the_api_says_so(
    page: Page, sequence: str, angles: list[float]
) -> None:
    page.open()
    page.require("euler")
    Select(page.driver.find_element(By.ID, "euler-sequence")).select_by_value(sequence)
    page.driver.find_element(By.ID, "euler-degrees").click()  # radians
    page.settle()
    q = ok(page.api, "/v1/rotations/from-euler", {"sequence": sequence, "angles": angles})[
        "quaternion"
    ]
    page.type("form-quaternion", "quaternion", q)
    lock = ok(page.api, "/v1/rotations/to-euler", {"quaternion": q, "sequence": sequence})
    assert lock["gimbal_lock"] is True
    assert page.numbers("form-euler", "angles") == lock["angles"]
    assert lock["angles"][2] == 0  # the API's choice, which the note states
    flag = page.driver.find_element(By.ID, "euler-flag")
    assert flag.is_displayed()
    assert flag.text == "Gimbal lock"
    card = page.driver.find_element(By.ID, "form-euler")
    assert "flagged" in (card.get_attribute("class") or "")
    note = page.driver.find_element(By.CSS_SELECTOR, "#form-euler .note")
    assert note.is_displayed()
    assert note.text.startswith("Gimbal lock:")
    # Typed as Euler angles, the note also gives the angles the API reads back.
    page.type("form-euler", "angles", angles)
    assert flag.is_displayed()
    assert json.loads(note.text[note.text.rindex("[") : -1]) == lock["angles"]
    # Away from the lock, the flag goes.
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    assert not flag.is_displayed()
    assert not note.is_displayed()


def test_rotation_vector_form_gives_the_api_answers(page: Page) -> None:
    page.open()
    page.require("rotation-vector")
    degrees = page.driver.find_element(By.ID, "rotation-vector-degrees")
    assert not degrees.is_selected()
    vector = [0.1, -0.2, math.pi / 2]
    page.type("form-rotation-vector", "rotation_vector", vector)
    q = ok(page.api, "/v1/rotations/from-rotation-vector", {"rotation_vector": vector})[
        "quaternion"
    ]
    assert page.numbers("form-quaternion", "quaternion") == q
    page.type("form-quaternion", "quaternion", [C, C, 0, 0])
    for in_degrees in (False, True):
        back = ok(
            page.api,
            "/v1/rotations/to-rotation-vector",
            {"quaternion": [C, C, 0, 0], "degrees": in_degrees},
        )
        assert page.numbers("form-rotation-vector", "rotation_vector") == back["rotation_vector"]
        if not in_degrees:
            degrees.click()
            page.settle()
    page.type("form-rotation-vector", "rotation_vector", [0, 90, 0])
    q = ok(
        page.api,
        "/v1/rotations/from-rotation-vector",
        {"rotation_vector": [0, 90, 0], "degrees": True},
    )["quaternion"]
    assert page.numbers("form-quaternion", "quaternion") == q


def slerp_shown(page: Page) -> Any:
    output = page.driver.find_element(By.CSS_SELECTOR, "#slerp output[id^='slerp-0']")
    return json.loads(output.get_attribute("data-value") or "null")


def test_slerp_slider_goes_from_q1_to_q2_as_the_api_answers_and_moves_the_view(
    page: Page,
) -> None:
    page.open()
    page.require("slerp")
    q1, q2 = [C, C, 0, 0], [0.5, 0.5, 0.5, 0.5]
    page.type("pair-inputs", "q1", q1)
    page.type("pair-inputs", "q2", q2)
    slider = page.driver.find_element(By.ID, "slerp-t")

    def api(t: float) -> Any:
        return ok(page.api, "/v1/rotations/slerp", {"start": q1, "end": q2, "t": t})["quaternion"]

    slider.send_keys(Keys.HOME)
    page.settle()
    assert slider.get_attribute("value") == "0"
    assert slerp_shown(page) == api(0) == q1
    assert page.numbers("form-quaternion", "quaternion") != q1  # the view, not the forms
    _, start = page.canvas_pixels()
    for _ in range(25):
        slider.send_keys(Keys.ARROW_RIGHT)
    page.settle()
    t = float(slider.get_attribute("value") or "nan")
    assert t == pytest.approx(0.25)
    assert slerp_shown(page) == api(t)
    _, moved = page.canvas_pixels()
    assert moved != start
    slider.send_keys(Keys.END)
    page.settle()
    assert slider.get_attribute("value") == "1"
    assert slerp_shown(page) == api(1) == q2
    assert page.driver.find_element(By.ID, "slerp-t-value").text == "1.00"
    assert "slerp(q1, q2, 1.00)" in page.driver.find_element(By.ID, "view-caption").text


def test_slerp_play_animates_from_q1_to_q2(page: Page) -> None:
    page.open()
    page.require("slerp")
    q1, q2 = [1, 0, 0, 0], [C, 0, 0, C]
    page.type("pair-inputs", "q1", q1)
    page.type("pair-inputs", "q2", q2)
    play = page.driver.find_element(By.ID, "slerp-play")
    play.click()
    seen = set()
    deadline = time.monotonic() + 30
    while page.script("return document.body.dataset.pending") != "0":
        seen.add(page.driver.find_element(By.ID, "slerp-t-value").text)
        assert time.monotonic() < deadline, "Play did not finish"
        time.sleep(0.05)
    assert len(seen) >= 3  # it moved through the values on the way, not in one jump
    assert play.text == "Play"
    assert play.get_attribute("aria-pressed") == "false"
    assert page.driver.find_element(By.ID, "slerp-t").get_attribute("value") == "1"
    shown = slerp_shown(page)
    assert (
        shown == ok(page.api, "/v1/rotations/slerp", {"start": q1, "end": q2, "t": 1})["quaternion"]
    )
    assert shown == q2


def test_after_play_the_view_says_it_draws_slerp_and_goes_back_to_the_forms(page: Page) -> None:
    page.open()
    page.require("slerp")
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])  # 120 degrees
    page.type("pair-inputs", "q1", [1, 0, 0, 0])
    page.type("pair-inputs", "q2", [C, 0, 0, C])
    canvas = page.driver.find_element(By.ID, "view")
    caption = page.driver.find_element(By.ID, "view-caption")
    back = page.driver.find_element(By.ID, "view-current")
    assert caption.text == "The rotation of the forms."
    assert not back.is_displayed()
    assert "120.0 degrees" in (canvas.get_attribute("aria-label") or "")
    page.driver.find_element(By.ID, "slerp-play").click()
    wait_for(lambda: page.driver.find_element(By.ID, "slerp-play").text == "Play", 30, "Play")
    page.settle()
    assert caption.text == (
        "Drawing slerp(q1, q2, 1.00) from the API, not the rotation of the forms."
    )
    assert "90.0 degrees" in (canvas.get_attribute("aria-label") or "")
    assert page.numbers("form-quaternion", "quaternion") == [0.5, 0.5, 0.5, 0.5]
    back.click()
    assert caption.text == "The rotation of the forms."
    assert "120.0 degrees" in (canvas.get_attribute("aria-label") or "")
    assert not back.is_displayed()


def transform_outputs(page: Page) -> dict[str, Any]:
    return {
        "matrix": page.shown("#transform-matrix"),
        "dual_quaternion": page.shown("#transform-dual-quaternion"),
        "exp_coords": page.shown("#transform-exp-coords"),
    }


def test_transform_panel_shows_the_api_matrix_dual_quaternion_and_exp_coords(page: Page) -> None:
    page.open()
    page.require("transform")
    rotation, translation = [0.5, 0.5, 0.5, 0.5], [1, 2, 3]
    page.type("transform-inputs", "rotation", rotation)
    page.type("transform-inputs", "translation", translation)
    body = {"rotation": rotation, "translation": translation}
    assert transform_outputs(page) == {
        "matrix": ok(page.api, "/v1/transforms/to-matrix", body)["matrix"],
        "dual_quaternion": ok(page.api, "/v1/transforms/to-dual-quaternion", body)[
            "dual_quaternion"
        ],
        "exp_coords": ok(page.api, "/v1/transforms/to-exp-coords", body)["exp_coords"],
    }
    cells = page.driver.find_elements(By.CSS_SELECTOR, "#transform-matrix output")
    assert [c.text for c in cells[12:]] == ["0", "0", "0", "1"]
    # A rotation on its way to unit norm sends nothing; Normalize makes it one.
    before = transform_outputs(page)
    page.type("transform-inputs", "rotation", [1, 1, 1, 1])
    assert page.hint("transform-inputs", "rotation").startswith("‖q of T1‖ = 2: not a unit")
    assert transform_outputs(page) == before
    page.driver.find_element(By.CSS_SELECTOR, "#transform-inputs button.normalize").click()
    page.settle()
    assert page.numbers("transform-inputs", "rotation") == [0.5, 0.5, 0.5, 0.5]
    assert transform_outputs(page) == before


def test_screw_slider_moves_the_body_frame_along_the_api_screw_motion(page: Page) -> None:
    page.open()
    page.require("screw")
    t1 = {"rotation": [1, 0, 0, 0], "translation": [0, 0, 0]}
    t2 = {"rotation": [0, 0, 0, 1], "translation": [2, 0, 0]}
    page.type("transform-inputs", "rotation", t1["rotation"])
    page.type("transform-inputs", "translation", t1["translation"])
    page.type("screw", "rotation", t2["rotation"])
    page.type("screw", "translation", t2["translation"])
    slider = page.driver.find_element(By.ID, "screw-s")
    caption = page.driver.find_element(By.ID, "transform-caption")

    def api(s: float) -> Any:
        body = {
            "times": [0, 1],
            "rotation": [t1["rotation"], t2["rotation"]],
            "translation": [t1["translation"], t2["translation"]],
            "at": s,
            "method": "screw",
        }
        return ok(page.api, "/v1/transforms/interpolate", body)

    def pixels() -> str:
        return str(page.script("return document.getElementById('transform-view').toDataURL()"))

    slider.send_keys(Keys.HOME)
    page.settle()
    assert page.shown("#screw-rotation") == api(0)["rotation"] == t1["rotation"]
    assert page.shown("#screw-translation") == api(0)["translation"] == t1["translation"]
    assert caption.text.startswith("The body frame at s = 0.00 of the screw motion from T1")
    start = pixels()
    for _ in range(50):
        slider.send_keys(Keys.ARROW_RIGHT)
    page.settle()
    s = float(slider.get_attribute("value") or "nan")
    assert s == pytest.approx(0.5)
    halfway = api(s)
    assert page.shown("#screw-rotation") == halfway["rotation"]
    assert page.shown("#screw-translation") == halfway["translation"]
    assert halfway["translation"] == pytest.approx([1, -1, 0])  # along the screw, not the line
    assert "s = 0.50" in caption.text
    assert "(1.000, -1.000, 0.000)" in caption.text
    assert pixels() != start
    slider.send_keys(Keys.END)
    page.settle()
    assert page.shown("#screw-rotation") == api(1)["rotation"] == t2["rotation"]
    assert page.shown("#screw-translation") == api(1)["translation"]


# --- Security headers and calls from another origin -----------------------------------------


class OtherOrigin:
    """A static server on a second loopback port (another origin than the service's): the
    pages of tests/pages with the client the playground loads beside them (``client/``), and
    a record of every path asked for."""

    def __init__(self, root: Path) -> None:
        self.paths: list[str] = []
        recorded = self.paths

        class Handler(SimpleHTTPRequestHandler):
            def do_GET(self) -> None:
                recorded.append(self.path)
                super().do_GET()

            def log_message(self, format: str, *args: Any) -> None:
                pass  # quiet

        shutil.copytree(OTHER_ORIGIN_PAGES, root)
        shutil.copytree(STATIC_DIR / "client", root / "client")
        handler = functools.partial(Handler, directory=str(root))
        self.server = ThreadingHTTPServer(("127.0.0.1", 0), handler)
        host, port = self.server.server_address[:2]
        self.origin = f"http://{host!s}:{port}"
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def __enter__(self) -> "OtherOrigin":
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.server.shutdown()
        self.server.server_close()
        self.thread.join(timeout=10)


@pytest.fixture(scope="module")
def other_origin(tmp_path_factory: pytest.TempPathFactory) -> Iterator[OtherOrigin]:
    with OtherOrigin(tmp_path_factory.mktemp("other-origin") / "pages") as server:
        yield server


def drain(driver: Chrome) -> None:
    """Forget the console and network entries so far (what a test provoked on purpose)."""
    driver.get_log("browser")  # type: ignore[no-untyped-call]
    requested_urls(driver)
    driver.execute_script("window.cspViolations = []")


@pytest.mark.parametrize("path", ["/", "/docs", "/redoc"])
def test_each_page_lets_the_browser_load_nothing_from_another_host(
    page: Page, other_origin: OtherOrigin, path: str
) -> None:
    page.open(path)
    probe = f"{other_origin.origin}/probe"
    before = len(other_origin.paths)
    page.script(
        """const image = document.createElement("img");
        image.src = arguments[0] + ".png";
        document.body.append(image);
        fetch(arguments[0] + ".json").catch(() => {});""",
        probe,
    )
    refused = wait_for(
        lambda: len(violations := page.script("return window.cspViolations")) >= 2 and violations,
        what="the policy to refuse both loads",
    )
    assert sorted(v.split(" ")[0] for v in refused) == ["connect-src", "img-src"], refused
    assert all(f"refused {probe}." in v for v in refused), refused
    assert other_origin.paths[before:] == []  # nothing reached the other host
    drain(page.driver)


def test_the_pages_send_no_referrer(page: Page) -> None:
    page.open()
    page.type("form-quaternion", "quaternion", [0.5, 0.5, 0.5, 0.5])
    sent = []  # (url, the request's referrer policy, the Referer it carries)
    for entry in page.driver.get_log("performance"):  # type: ignore[no-untyped-call]
        message = json.loads(entry["message"])["message"]
        # What the page requested (not the navigation to it, made before its policy came).
        if message["method"] == "Network.requestWillBeSent" and message["params"]["type"] != (
            "Document"
        ):
            request = message["params"]["request"]
            referer = {k.lower(): v for k, v in request["headers"].items()}.get("referer", "")
            sent.append((request["url"], request["referrerPolicy"], referer))
    urls = [url for url, _, _ in sent]
    assert any(url.endswith("/static/playground/playground.js") for url in urls)
    # The page's requests went through the TypeScript client the service serves.
    assert any(url.endswith("/static/client/index.js") for url in urls)
    assert any(url.endswith("/static/client/wire.js") for url in urls)
    assert any(url.endswith("/v1/rotations/to-matrix") for url in urls)
    assert foreign(urls, page.base_url) == []
    assert [url for url, policy, referer in sent if policy != "no-referrer" or referer] == []


def cross_origin_calls(driver: Chrome, page_origin: str, versor: str) -> dict[str, Any]:
    """Open the other origin's page calling ``versor``; the outcomes of its calls."""
    driver.get(f"{page_origin}/cross-origin.html?versor={quote(versor, safe='')}")
    wait_for(lambda: driver.execute_script("return document.body.dataset.done"), what="calls")
    calls: dict[str, Any] = driver.execute_script("return window.versorCalls")
    return calls


def console_errors(driver: Chrome) -> list[str]:
    log = driver.get_log("browser")  # type: ignore[no-untyped-call]
    return [entry["message"] for entry in log if entry["level"] == "SEVERE"]


QUARTER_TURN = [C, 0, 0, C]
POINT = [1, 0, 0]


def test_a_page_on_an_allowed_origin_reads_the_answers(
    driver: Chrome, other_origin: OtherOrigin
) -> None:
    app = create_app(Settings(cors_origins=(other_origin.origin,)))
    with serve(app) as url, httpx.Client(base_url=url, timeout=30) as api:
        assert urlsplit(url).netloc != urlsplit(other_origin.origin).netloc
        emulate_width(driver, *DESKTOP)
        drain(driver)
        calls = cross_origin_calls(driver, other_origin.origin, url)
        SHOTS.mkdir(parents=True, exist_ok=True)
        (SHOTS / "cross-origin-allowed.png").write_bytes(driver.get_screenshot_as_png())
        answer = ok(api, "/v1/rotations/rotate", {"quaternion": QUARTER_TURN, "points": POINT})
        npy = api.post(
            "/v1/rotations/rotate",
            params={"quaternion": ",".join(map(str, QUARTER_TURN))},
            content=npy_bytes([POINT]),
            headers={"content-type": "application/x-npy", "accept": "application/x-npy"},
        )
        metrics = api.get("/metrics").text
    # The client's answers: the rotated point, in JSON and in .npy.
    assert calls["json"]["status"] == 200
    assert calls["json"]["contentType"] == "application/json"
    assert calls["json"]["body"] == answer["points"]
    assert calls["npy"]["status"] == 200
    assert calls["npy"]["contentType"] == "application/x-npy"
    assert calls["npy"]["body"] == read_npy(npy.content).tolist()[0]
    # A failed request: the client throws the problem itself, not an opaque CORS failure.
    assert calls["problem"]["status"] == 422
    assert calls["problem"]["error"] == "InvalidInput"
    assert calls["problem"]["problem"]["type"] == "urn:versor:problem:invalid"
    assert [e["pointer"] for e in calls["problem"]["problem"]["errors"]] == ["/quaternion"]
    # X-Request-ID is exposed to the page (and to the client's error).
    assert all(re.fullmatch(r"[0-9a-f]{32}", call["requestId"]) for call in calls.values())
    assert calls["problem"]["problem"]["requestId"] == calls["problem"]["requestId"]
    # The browser asked first: JSON and .npy bodies are not simple requests.
    route = 'route="/v1/rotations/rotate"'
    preflights = f'versor_requests_total{{method="OPTIONS",{route},status="200"}}'
    assert re.search(re.escape(preflights) + r" [1-9]", metrics)
    assert [m for m in console_errors(driver) if not API_REFUSAL.fullmatch(m)] == []
    assert driver.execute_script("return window.cspViolations") == []


def test_a_page_on_another_origin_is_refused_by_the_browser_without_the_setting(
    driver: Chrome, other_origin: OtherOrigin
) -> None:
    with serve(create_app(Settings())) as url, httpx.Client(base_url=url, timeout=30) as api:
        emulate_width(driver, *DESKTOP)
        drain(driver)
        calls = cross_origin_calls(driver, other_origin.origin, url)
        SHOTS.mkdir(parents=True, exist_ok=True)
        (SHOTS / "cross-origin-refused.png").write_bytes(driver.get_screenshot_as_png())
        metrics = api.get("/metrics").text
    # The client sees what fetch sees: no answer at all.
    refused = {"error": "ConnectionFailed", "cause": "TypeError: Failed to fetch"}
    assert calls == dict.fromkeys(calls, refused)
    assert set(calls) == {"json", "npy", "problem"}
    errors = console_errors(driver)
    refusals = [m for m in errors if CORS_REFUSAL.fullmatch(m)]
    assert len(refusals) == 3, errors
    assert all(f"from origin '{other_origin.origin}'" in m for m in refusals)
    # versor refused each preflight, and so never saw the requests themselves.
    route = 'route="/v1/rotations/rotate"'
    assert f'versor_requests_total{{method="OPTIONS",{route},status="403"}} 3.0' in metrics
    assert 'method="POST"' not in metrics
    drain(driver)
