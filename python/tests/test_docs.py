"""Every ```python block in docs/ runs, from the repository's root, as the docs say."""

from __future__ import annotations

import re

import pytest

from conftest import ROOT


def blocks() -> list[tuple[str, int, str]]:
    out = []
    for doc in sorted((ROOT / "docs").glob("*.md")):
        text = doc.read_text()
        for m in re.finditer(r"^```python\n(.*?)^```", text, re.S | re.M):
            line = text[: m.start()].count("\n") + 1
            out.append((doc.name, line, m.group(1)))
    return out


def test_docs_have_python_examples():
    assert any(doc == "python.md" for doc, _, _ in blocks())


@pytest.mark.parametrize("doc,line,code", blocks(), ids=[f"{d}:{n}" for d, n, _ in blocks()])
def test_the_example_runs(doc, line, code):
    exec(compile(code, f"{ROOT / 'docs' / doc}:{line}", "exec"), {})
