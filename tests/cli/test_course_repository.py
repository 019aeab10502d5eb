"""Issue 19: the CI recipes work when copied. A sample problem-set repository
(tests/course: keys under problems/, a GitHub workflow and a pre-commit configuration
beside them, as docs/ci.md writes them) runs this repository's pre-commit hooks with
``pre-commit try-repo``: both pass on it — the workflow and the configuration are YAML
but no problems, and are left alone — and a broken key fails with a located message.

pre-commit installs the hooks as a user's machine would: a virtual environment with
this project installed from a git repository of its files (``pip install .``).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import zipfile

import pytest
import yaml

from tests.support import ROOT

COURSE = ROOT / "tests" / "course"
SHIPPED = ["src", "pyproject.toml", "README.md", "LICENSE", ".pre-commit-hooks.yaml"]
GIT = ["git", "-c", "user.name=fbdcheck tests", "-c", "user.email=tests@fbdcheck.invalid"]


def git(folder, *args):
    subprocess.run([*GIT, *args], cwd=folder, check=True, capture_output=True)


def shipped_copy(folder):
    """The files a user installs from, copied to ``folder`` (builds never touch ROOT)."""
    folder.mkdir()
    for name in SHIPPED:
        source = ROOT / name
        if source.is_dir():
            ignore = shutil.ignore_patterns("__pycache__", "*.egg-info")
            shutil.copytree(source, folder / name, ignore=ignore)
        else:
            shutil.copy2(source, folder / name)
    return folder


@pytest.fixture(scope="module")
def repositories(tmp_path_factory):
    """A git repository of this project's files (what a course's ``repo:`` points at)
    and a copy of the sample course repository, with the hooks' cache beside them."""
    base = tmp_path_factory.mktemp("pre-commit")
    tool = shipped_copy(base / "fbdcheck")
    git(tool, "init", "-q")
    git(tool, "add", "-A")
    git(tool, "commit", "-q", "-m", "fbdcheck")
    course = base / "course"
    shutil.copytree(COURSE, course)
    subprocess.run(
        [
            sys.executable,
            "-m",
            "fbdcheck",
            "schema",
            "-o",
            str(course / "problems" / "fbd.schema.json"),
        ],
        check=True,
    )
    git(course, "init", "-q")
    git(course, "add", "-A")
    return tool, course, base / "cache"


def try_repo(tool, course, cache, *hooks):
    env = {**os.environ, "PRE_COMMIT_HOME": str(cache), "NO_COLOR": "1"}
    return subprocess.run(
        [sys.executable, "-m", "pre_commit", "try-repo", str(tool), *hooks, "--all-files"],
        cwd=course,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_both_hooks_pass_on_the_course_and_leave_its_other_yaml_alone(repositories):
    tool, course, cache = repositories
    run = try_repo(tool, course, cache)
    assert run.returncode == 0, run.stdout + run.stderr
    assert re.search(r"fbdcheck lint .*Passed", run.stdout)
    assert re.search(r"fbdcheck check .*Passed", run.stdout)
    assert "unknown key" not in run.stdout  # `on:` of the workflow is not read as a problem


def test_a_broken_key_fails_the_lint_hook_at_its_line(repositories):
    tool, course, cache = repositories
    key = course / "problems" / "hw1-incline.yaml"
    text = key.read_text()
    lines = text.splitlines()
    wrong = lines.index("  - N = m*g*cos(beta)") + 1
    key.write_text(text.replace("N = m*g*cos(beta)", "N = m*g*sin(beta)"))
    git(course, "add", "-A")
    try:
        run = try_repo(tool, course, cache, "fbdcheck-lint")
    finally:
        key.write_text(text)
        git(course, "add", "-A")
    assert run.returncode == 1, run.stdout + run.stderr
    assert f"problems/hw1-incline.yaml:{wrong}:1: [error] equation 2 (N = m*g*sin(beta))" in (
        run.stdout
    )
    assert "hw2-rod.yaml" not in run.stdout.replace("hw2-rod.yaml:1:1", "")  # the other passes


def test_the_hooks_look_only_at_problem_folders():
    hooks = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    for hook in hooks:
        files, exclude = re.compile(hook["files"]), re.compile(hook["exclude"])

        def looked_at(path, files=files, exclude=exclude):
            return bool(files.search(path)) and not exclude.search(path)

        assert looked_at("problems/hw1.yaml") and looked_at("keys/week3/rolling.yml")
        assert not looked_at(".pre-commit-config.yaml")
        assert not looked_at(".github/workflows/problems.yml")
        assert not looked_at("problems/.hidden.yaml") and not looked_at("mkdocs.yml")


def test_docs_recipes_match_the_sample_and_the_version():
    """The recipes in docs/ci.md are the sample's files, and their tag is this version's."""
    docs = (ROOT / "docs" / "ci.md").read_text()
    version = re.search(r'^version = "(.+)"', (ROOT / "pyproject.toml").read_text(), re.M)
    assert version is not None
    tag = f"v{version[1]}"
    config = yaml.safe_load((COURSE / ".pre-commit-config.yaml").read_text())
    assert config["repos"][0]["rev"] == tag and f"rev: {tag}" in docs
    workflow = (COURSE / ".github" / "workflows" / "problems.yml").read_text()
    install = next(line.strip() for line in workflow.splitlines() if "pip install" in line)
    assert install in docs and f"@{tag}" in install


def test_the_wheel_a_workflow_can_build_carries_the_templates_and_schema(tmp_path):
    """The other recipe of docs/ci.md: a wheel built from this repository (no URL)."""
    source = shipped_copy(tmp_path / "fbdcheck")
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(source)],
        check=True,
        capture_output=True,
    )
    (wheel,) = wheels.glob("fbdcheck-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "fbdcheck/fbd.schema.json" in names
    assert {f"fbdcheck/templates/{k}.yaml" for k in ("particle", "beam", "impact")} <= names
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    assert "fbdcheck = fbdcheck.cli:run" in zipfile.ZipFile(wheel).read(entry).decode()
