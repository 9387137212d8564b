"""The type stubs and annotations agree: mypy --strict over the package and a user's script."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT

USER = '''
import ebt

warnings: list[ebt.Diagnostic] = ebt.check("skills/insert_c.skill")
r: ebt.RunResult = ebt.run("skills/insert_c.skill", "worlds/piston.yaml", set={"misalignment": "1.5mm"})
z = r.trace.position[:, 2]
s: ebt.SweepResult = ebt.sweep("a.skill", "w.yaml", vary={"misalignment": (0, 0.005)}, bins=[0, "1mm"])
rate: float = s.bins[0].rate
line: int | None = warnings[0].line if warnings else None
'''

WRONG = '''
import ebt

ebt.run("skills/insert_c.skill")  # no world
ebt.sweep("a.skill", "w.yaml", vary={"misalignment": "0..5mm"}, trials="many")
'''


def mypy(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "mypy", "--strict", "--ignore-missing-imports", *args],
                          cwd=ROOT / "python", capture_output=True, text=True)  # fmt: skip


def test_the_package_checks_strictly():
    p = mypy("ebt")
    assert p.returncode == 0, p.stdout + p.stderr


def test_a_users_script_checks_and_a_wrong_call_does_not(tmp_path):
    good, bad = tmp_path / "good.py", tmp_path / "bad.py"
    good.write_text(USER)
    bad.write_text(WRONG)
    p = mypy(str(good))
    assert p.returncode == 0, p.stdout + p.stderr
    p = mypy(str(bad))
    assert p.returncode == 1 and 'Missing positional argument "world"' in p.stdout, p.stdout
    assert 'incompatible type "str"; expected "int"' in p.stdout, p.stdout
