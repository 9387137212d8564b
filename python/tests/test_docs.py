"""Every ```python block in docs/ and the README runs, from the repository's root."""

from __future__ import annotations

import re

import pytest

from conftest import ROOT


def blocks() -> list[tuple[str, int, str]]:
    out = []
    for doc in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        text = doc.read_text()
        for m in re.finditer(r"^```python\n(.*?)^```", text, re.S | re.M):
            line = text[: m.start()].count("\n") + 1
            out.append((doc.name, line, m.group(1)))
    return out


def test_docs_have_python_examples():
    docs = {doc for doc, _, _ in blocks()}
    assert {"python.md", "README.md"} <= docs


@pytest.mark.parametrize("doc,line,code", blocks(), ids=[f"{d}:{n}" for d, n, _ in blocks()])
def test_the_example_runs(doc, line, code):
    where = ROOT / doc if doc == "README.md" else ROOT / "docs" / doc
    exec(compile(code, f"{where}:{line}", "exec"), {})
