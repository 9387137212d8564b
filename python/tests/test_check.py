"""ebt.check against `ebt check`: the same diagnostics, at the same places."""

from __future__ import annotations

import pytest

import ebt

BROKEN = """skill Sequence insert {
  children: [ approach, push ]
  post: [ ForceNorm > 5 N ]
}
skill MoveTo approach {
  params: { target: [0, 0, lift] }
}
"""


def test_a_shipped_skill_is_valid_with_its_warnings(cli_json):
    code, doc = cli_json("check", "skills/insert_c.skill")
    assert code == 0
    warnings = ebt.check("skills/insert_c.skill")
    assert [w.message for w in warnings] == [d["message"] for d in doc["diagnostics"]]
    assert all(w.severity == "warning" for w in warnings)


def test_every_shipped_skill_checks_as_the_cli_does(cli):
    from pathlib import Path

    for skill in sorted(Path("skills").glob("*.skill")):
        code, _, _ = cli("check", str(skill))
        if code == 0:
            ebt.check(skill)
        else:
            with pytest.raises(ebt.InputError):
                ebt.check(skill)


def test_source_text_gives_the_line_and_column_of_each_error(tmp_path, cli_json):
    path = tmp_path / "broken.skill"
    path.write_text(BROKEN)
    code, doc = cli_json("check", str(path))
    assert code == 2
    with pytest.raises(ebt.InputError) as e:
        ebt.check(BROKEN, name=str(path))
    got = [(d.file, d.line, d.column, d.code, d.message) for d in e.value.diagnostics]
    want = [(d["file"], d["line"], d["column"], d["code"], d["message"]) for d in doc["diagnostics"]]
    assert got == want
    assert got, "the broken skill has errors"


def test_the_exception_is_the_rustc_style_text_ebt_prints(tmp_path, cli):
    path = tmp_path / "broken.skill"
    path.write_text(BROKEN)
    code, _, err = cli("check", str(path))
    assert code == 2
    with pytest.raises(ebt.InputError) as e:
        ebt.check(path)
    assert str(e.value) == err.rstrip("\n")
    first = e.value.diagnostics[0]
    assert f"{path}:{first.line}:{first.column}" in str(e.value)


def test_a_world_grounds_the_skill(cli):
    code, _, err = cli("check", "skills/insert_c.skill", "--world", "worlds/block.yaml")
    if code == 0:
        ebt.check("skills/insert_c.skill", world="worlds/block.yaml")
    else:
        with pytest.raises(ebt.InputError) as e:
            ebt.check("skills/insert_c.skill", world="worlds/block.yaml")
        assert str(e.value) == err.rstrip("\n")


def test_a_broken_world_points_at_its_line(tmp_path):
    world = tmp_path / "w.yaml"
    world.write_text("robot:\n  mass: [1, 2\n")
    with pytest.raises(ebt.InputError) as e:
        ebt.check("skills/insert_c.skill", world=world)
    d = e.value.diagnostics[0]
    assert d.file == str(world) and d.line is not None and d.column is not None


def test_deep_nesting_is_a_diagnostic_not_a_crash():
    deep = "skill Sequence s {\n  children: [ " + "[" * 20000 + "]" * 20000 + " ]\n}\n"
    with pytest.raises(ebt.InputError) as e:
        ebt.check(deep)
    assert e.value.diagnostics and e.value.diagnostics[0].line is not None


def test_path_or_source_needs_one():
    with pytest.raises(TypeError):
        ebt._native.check()


def test_a_mistyped_path_is_a_missing_file_not_skill_text():
    with pytest.raises(ebt.InputError) as e:
        ebt.check("skills/typo")
    d = e.value.diagnostics[0]
    assert d.code == "ebt::unreadable" and "skills/typo" in d.message
