"""What the runs print and keep: plain-text tables, goals and their verdicts, result files."""

import json
import sys
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from scripts.processes import PROJECT_DIR


def say(text: str = "") -> None:
    print(text, flush=True)


def table(headers: list[str], rows: list[list[str]], indent: str = "") -> str:
    """A plain-text table: the first column left-aligned, the others right-aligned."""
    widths = [max(len(str(cell)) for cell in column) for column in zip(headers, *rows, strict=True)]

    def line(cells: list[str]) -> str:
        first, *rest = cells
        parts = [
            first.ljust(widths[0]),
            *(c.rjust(w) for c, w in zip(rest, widths[1:], strict=True)),
        ]
        return (indent + "  ".join(parts)).rstrip()

    rule = indent + "  ".join("-" * w for w in widths)
    return "\n".join([line(headers), rule, *(line(row) for row in rows)])


@dataclass
class Goal:
    """A goal and its verdict: ``met`` None when it could not be measured; a goal that does
    not ``fail_run`` is reported only."""

    name: str
    met: bool | None
    detail: str = ""
    target: str = ""
    fails_run: bool = True
    section: str = ""

    @property
    def status(self) -> str:
        if self.met is None:
            return "unavailable" + (f" ({self.detail})" if self.detail else "")
        return ("met" if self.met else "NOT MET") + ("" if self.fails_run else ", reported")

    def line(self) -> str:
        return f"  [{self.status}] {self.name}: {self.detail}"


def goal_table(goals: list[Goal]) -> str:
    """Goal, target, measured and status, one line each, and how many were met."""
    rows = [[g.name, g.target, g.detail if g.met is not None else "-", g.status] for g in goals]
    met = sum(g.met is True for g in goals)
    return (
        table(["goal", "target", "measured", "status"], rows)
        + f"\n{met} of {len(goals)} goals met."
    )


def failed(goals: list[Goal]) -> list[str]:
    return [goal.name for goal in goals if goal.met is False and goal.fails_run]


def scrub(text: str) -> str:
    """``text`` without this machine's directories (server logs and tracebacks name them)."""
    for directory, name in (
        (str(PROJECT_DIR), "."),
        (sys.prefix, "<venv>"),
        (sys.base_prefix, "<python>"),
        (str(Path.home()), "~"),
    ):
        text = text.replace(directory, name)
    return text


def stamp() -> str:
    return datetime.now(UTC).strftime("%Y%m%dT%H%M%SZ")


def write_json(path: Path, document: dict[str, Any]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(document, indent=1, ensure_ascii=False, default=str) + "\n")
    return path


def finish(goals: list[Goal], path: Path, document: dict[str, Any], seconds: float) -> int:
    """Print the goals, write ``document`` (with them) to ``path``, say PASSED or FAILED;
    the exit code: 1 when a goal that fails the run is not met."""
    say("\nGoals:")
    for goal in goals:
        say(goal.line())
    names = failed(goals)
    document |= {"goals": [asdict(g) for g in goals], "passed": not names}
    write_json(path, document)
    shown = path.relative_to(PROJECT_DIR) if path.is_relative_to(PROJECT_DIR) else path
    say(f"\nResults: {shown} ({seconds:.0f} s)")
    say(f"FAILED: {', '.join(names)}" if names else "PASSED")
    return 1 if names else 0
