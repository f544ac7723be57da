"""The one place errors become exit statuses: usage errors and library errors."""

from __future__ import annotations

from tests.cli.conftest import run


def test_missing_option_keeps_its_message():
    result = run("export", "examples/fig05.yaml")
    assert result.exit_code == 2
    assert result.output.strip().startswith("error: ") and "--format" in result.output
    assert "(see 'kr export --help')" in result.output


def test_bad_option_value_names_the_option():
    result = run("groups", "examples/fig05.yaml", "B2", "--limit", "-3")
    assert result.exit_code == 2 and "--limit" in result.output and "-3" in result.output


def test_unknown_command():
    result = run("frobnicate")
    assert result.exit_code == 2 and "No such command 'frobnicate'" in result.output


def test_library_error_is_one_line_per_problem_without_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("assembly: x\nobjects:\n  B1: {shape: block}\n  B2: {shape: block, size: [0, 1, 1]}\n")
    result = run("check", str(path))
    assert result.exit_code == 2 and "Traceback" not in result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 2 and all(line.startswith(f"error: {path}:") for line in lines)
