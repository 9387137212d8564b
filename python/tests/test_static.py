"""ebt.enumerate and ebt.tree against `ebt enumerate` and `ebt tree`."""

from __future__ import annotations

import json

import pytest

import ebt


@pytest.mark.parametrize("skill", ["skills/insert_c.skill", "skills/screwing.skill"])
def test_enumerate_is_the_cli_document(cli_json, skill):
    code, doc = cli_json("enumerate", skill, "--explain")
    got = ebt.enumerate(skill, explain=True)
    assert json.loads(json.dumps(got.document)) == doc
    assert got.count == doc["count"] and len(got.combinations) == len(doc["combinations"])
    assert all(isinstance(w, ebt.Diagnostic) for w in got.warnings)


def test_enumerate_counts(cli_json):
    _, doc = cli_json("enumerate", "skills/insert_c.skill", "--count")
    got = ebt.enumerate("skills/insert_c.skill", count=True)
    assert got.count == doc["count"] and got.combinations == []
    assert got.safety == doc["safety"]


@pytest.mark.parametrize("format", ["ascii", "dot", "btcpp"])
def test_tree_is_the_cli_drawing(cli, format):
    code, out, err = cli("tree", "skills/insert_c.skill", "--format", format)
    assert code == 0, err
    assert ebt.tree("skills/insert_c.skill", format=format) == out.rstrip("\n") or (
        ebt.tree("skills/insert_c.skill", format=format) == out
    )


def test_tree_refuses_an_unknown_format():
    with pytest.raises(ValueError, match="ascii"):
        ebt.tree("skills/insert_c.skill", format="svg")
