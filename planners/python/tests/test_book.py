"""Every Python block of the book's Python chapter and of the READMEs runs as written."""

from __future__ import annotations

import re
from pathlib import Path
from typing import List

import pytest

ROOT = Path(__file__).resolve().parents[3]
PAGES = [ROOT / "book" / "src" / "python.md", ROOT / "README.md", ROOT / "planners" / "python" / "README.md"]


def python_blocks(page: Path) -> List[str]:
    return re.findall(r"```python\n(.*?)```", page.read_text(), flags=re.S)


def test_the_pages_have_python_blocks() -> None:
    assert all(python_blocks(page) for page in PAGES)


@pytest.mark.parametrize(
    "page, index",
    [(page, i) for page in PAGES for i in range(len(python_blocks(page)))],
    ids=lambda v: v.name if isinstance(v, Path) else str(v),
)
def test_block_runs(page: Path, index: int, capsys: pytest.CaptureFixture[str]) -> None:
    code = python_blocks(page)[index]
    exec(compile(code, f"{page.name}[{index}]", "exec"), {})
    # a block's printed values are the ones its comments show
    printed = capsys.readouterr().out.splitlines()
    shown = [m.group(1).strip() for m in re.finditer(r"print\(.*\)\s+# (.*)", code)]
    for out, comment in zip(printed, shown):
        expected = comment.split("...")[0].strip()
        assert out.startswith(expected), f"printed {out!r}, the page shows {comment!r}"
