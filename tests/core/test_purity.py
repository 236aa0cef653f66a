"""The layering rule of ``service.core``, checked on its source with ``ast``.

The core is pure NumPy: it imports nothing but ``typing``, ``numpy`` (with ``numpy.typing``) and
its own modules, never a web framework or validation library, and it never loops per item in
Python. The single loop allowed is the ``while`` of ``compose``: a pairwise reduction that runs
log2(N) vectorised rounds, not N, which a behavioural test below also checks.
"""

import ast
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

import service.core
from service.core import quaternion

CORE_DIR = Path(service.core.__file__).parent
CORE_PACKAGE = ["service", "core"]
MODULES = sorted(CORE_DIR.glob("*.py"))

#: Top-level packages the core may import.
ALLOWED_IMPORT_ROOTS = frozenset({"typing", "collections", "numpy", "service"})
#: Packages below ``service`` the core may import: only itself.
ALLOWED_SERVICE_PREFIX = "service.core"
#: Named explicitly, so that a change of the allow-list cannot quietly admit them.
FORBIDDEN_IMPORT_ROOTS = frozenset({"fastapi", "starlette", "pydantic", "pydantic_settings"})

#: (module file, function) -> loop node types it may contain, and how many. Nothing else in the
#: core may contain a for, while, async for or comprehension.
ALLOWED_LOOPS: dict[tuple[str, str], Counter[str]] = {
    ("quaternion.py", "compose"): Counter({"While": 1}),
    # over blocks of BLOCK items, never over items (see its docstring)
    ("quaternion.py", "blockwise"): Counter({"For": 1, "comprehension": 4}),
    # block cyclic reduction: halves the system each round, then recovers it level by level
    ("interpolation.py", "factor_rates_system"): Counter({"While": 1}),
    ("interpolation.py", "solve_rates_system"): Counter({"For": 2}),
    # a level's blocks as products of 2^j Jacobians, j < IMPLICIT_LEVELS; the 3 basis vectors
    ("interpolation.py", "_chain"): Counter({"For": 1}),
    ("interpolation.py", "_stored_blocks"): Counter({"For": 1}),
    # at most 2 × SPLINE_ITERATIONS (10) solves of the spline's rates, whatever the keyframes
    ("interpolation.py", "_angular_rates"): Counter({"For": 1}),
    # pairwise over the k elements of one composition (a handful), ceil(log2 k) rounds
    ("transforms.py", "compose"): Counter({"While": 1, "comprehension": 1}),
}
LOOP_NODES = (ast.For, ast.AsyncFor, ast.While, ast.comprehension)
#: NumPy helpers that are Python loops per item in disguise.
PER_ITEM_HELPERS = frozenset({"vectorize", "frompyfunc", "apply_along_axis", "apply_over_axes"})


def parse(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"), filename=str(path))


def imported_modules(tree: ast.Module) -> list[str]:
    """Absolute names of every module imported anywhere in the tree (relative imports are
    resolved against ``service.core``)."""
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # `from . import x` is relative to service.core, `..` to service
                package = CORE_PACKAGE[: len(CORE_PACKAGE) - (node.level - 1)]
                names.append(".".join([*package, *([node.module] if node.module else [])]))
            else:
                names.append(node.module or "")
    return names


def loops_by_function(tree: ast.Module) -> dict[str, Counter[str]]:
    """Loop nodes per enclosing top-level function (``<module>`` for module level)."""
    found: dict[str, Counter[str]] = {}

    def visit(node: ast.AST, owner: str) -> None:
        for child in ast.iter_child_nodes(node):
            name = owner
            if owner == "<module>" and isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                name = child.name
            if isinstance(child, LOOP_NODES):
                found.setdefault(name, Counter())[type(child).__name__] += 1
            visit(child, name)

    visit(tree, "<module>")
    return found


def test_the_core_has_modules_to_check() -> None:
    names = {path.name for path in MODULES}
    assert {
        "__init__.py",
        "quaternion.py",
        "rotation.py",
        "euler.py",
        "representations.py",
    } <= names
    assert {"geodesic.py", "interpolation.py", "statistics.py", "sampling.py", "groups.py"} <= names


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_core_module_imports_only_typing_numpy_and_the_core(path: Path) -> None:
    for name in imported_modules(parse(path)):
        root = name.split(".")[0]
        assert root not in FORBIDDEN_IMPORT_ROOTS, f"{path.name} imports {name}"
        assert root in ALLOWED_IMPORT_ROOTS, f"{path.name} imports {name}"
        if root == "service":
            assert name == ALLOWED_SERVICE_PREFIX or name.startswith(
                ALLOWED_SERVICE_PREFIX + "."
            ), f"{path.name} imports {name}"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_core_module_has_no_per_item_loops_beyond_the_allow_list(path: Path) -> None:
    for function, loops in loops_by_function(parse(path)).items():
        allowed = ALLOWED_LOOPS.get((path.name, function), Counter())
        assert loops == allowed, f"{path.name}:{function} has loops {dict(loops)}"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_core_module_uses_no_per_item_numpy_helpers(path: Path) -> None:
    for node in ast.walk(parse(path)):
        if isinstance(node, ast.Attribute):
            assert node.attr not in PER_ITEM_HELPERS, f"{path.name} uses {node.attr}"
        if isinstance(node, ast.Name):
            assert node.id not in PER_ITEM_HELPERS, f"{path.name} uses {node.id}"


def test_every_allowed_loop_exists_so_the_allow_list_stays_narrow() -> None:
    for (file_name, function), expected in ALLOWED_LOOPS.items():
        loops = loops_by_function(parse(CORE_DIR / file_name))
        assert loops.get(function) == expected, f"{file_name}:{function}"


def test_compose_while_loop_halves_the_batch_each_round() -> None:
    # The one allowed loop: `while len(q) > 1`, whose body pairs neighbours with one
    # vectorised multiply over slices of stride 2.
    tree = parse(CORE_DIR / "quaternion.py")
    compose_def = next(
        node for node in tree.body if isinstance(node, ast.FunctionDef) and node.name == "compose"
    )
    (loop,) = [node for node in ast.walk(compose_def) if isinstance(node, ast.While)]
    assert ast.unparse(loop.test) == "len(q) > 1"
    calls = [node for node in ast.walk(loop) if isinstance(node, ast.Call)]
    multiplies = [c for c in calls if isinstance(c.func, ast.Name) and c.func.id == "multiply"]
    assert len(multiplies) == 1
    strides = [
        node.step
        for node in ast.walk(multiplies[0])
        if isinstance(node, ast.Slice) and node.step is not None
    ]
    assert [ast.unparse(step) for step in strides] == ["2", "2"]


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 1000, 1025])
def test_compose_runs_ceil_log2_n_vectorised_rounds(
    n: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    rounds = (n - 1).bit_length()  # ceil(log2(n))
    calls: list[int] = []
    real_multiply = quaternion.multiply

    def counting_multiply(
        a: quaternion.FloatArray, b: quaternion.FloatArray
    ) -> quaternion.FloatArray:
        calls.append(len(a))
        return real_multiply(a, b)

    monkeypatch.setattr(quaternion, "multiply", counting_multiply)
    q = np.tile(np.array([[1.0, 0.0, 0.0, 0.0]]), (n, 1))
    quaternion.compose(q)
    assert len(calls) == rounds
    assert sum(calls) == n - 1  # n - 1 products in all, done in `rounds` batched calls


@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("import fastapi", ["fastapi"]),
        ("from starlette.requests import Request", ["starlette.requests"]),
        ("from . import quaternion", ["service.core"]),
        ("from .quaternion import multiply", ["service.core.quaternion"]),
        ("from ..api import schemas", ["service.api"]),
        ("def f():\n    import pydantic", ["pydantic"]),
    ],
)
def test_import_checker_resolves_what_it_must_reject_or_allow(
    source: str, expected: list[str]
) -> None:
    assert imported_modules(ast.parse(source)) == expected


@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("def f(q):\n    for row in q:\n        pass", {"f": Counter({"For": 1})}),
        ("def f(q):\n    return [r for r in q]", {"f": Counter({"comprehension": 1})}),
        ("def f(q):\n    while q:\n        q = q[1:]", {"f": Counter({"While": 1})}),
        ("total = sum(x for x in range(3))", {"<module>": Counter({"comprehension": 1})}),
        ("def f(q):\n    return q * 2", {}),
    ],
)
def test_loop_checker_finds_loops_and_comprehensions_per_function(
    source: str, expected: dict[str, Counter[str]]
) -> None:
    assert loops_by_function(ast.parse(source)) == expected


@pytest.mark.parametrize("m", [1, 2, 3, 4, 5, 8, 9, 100, 1025])
def test_rates_system_solve_runs_about_log2_m_rounds(
    m: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The loops of the solver run once per halving of the system, not per item.
    from service.core import interpolation

    calls: list[int] = []
    real = interpolation._block_times

    def counting(*args: object, **kwargs: object) -> quaternion.FloatArray:
        calls.append(1)
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(interpolation, "_block_times", counting)
    rng = np.random.default_rng(m)
    dt = rng.uniform(0.5, 2.0, m + 1)
    rotvecs = rng.uniform(-1, 1, size=(m + 1, 3))
    system = interpolation.factor_rates_system(dt, rotvecs)
    interpolation.solve_rates_system(system, rng.normal(size=(m, 3)))
    assert len(system.levels) == max(1, m).bit_length()
    assert len(calls) <= 4 * max(1, m).bit_length()
