"""Every file a command writes (``run --save``/``--program``, ``export -o``, ``plot -o``, the
shell's ``save``, ``solve -o``, ``plan -o``/``--exploded``) is written whole or not at all: a
write that fails leaves the old file byte for byte, exits 2 and names the file, without a
traceback."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES, ROOT

HINGE = str(EXAMPLES / "hinge.yaml")
HOOKS = str(EXAMPLES / "plan" / "hooks.yaml")
PIN_PLATE = str(EXAMPLES / "solve" / "pin-plate.yaml")
FIG05 = str(EXAMPLES / "fig05.yaml")
OLD = b"old: file, shorter than the limit\n"
#: A file-size limit above the old file and below anything a command writes.
LIMIT = 64

#: (arguments with {out} for the file written, the file's name, what the shell is fed).
WRITERS = {
    "run --save": (["run", HINGE, "--save", "{out}"], "out.yaml", None),
    "run --program": (["run", HINGE, "--program", "{out}"], "out.yaml", None),
    "export -o": (["export", FIG05, "--format", "json", "-o", "{out}"], "out.json", None),
    "plot -o PNG": (["plot", FIG05, "-o", "{out}"], "out.png", None),
    "plot -o SVG": (["plot", FIG05, "-o", "{out}"], "out.svg", None),
    "shell save": (["shell", FIG05], "out.yaml", "save {out}\n"),
    "solve -o": (["solve", PIN_PLATE, "-o", "{out}"], "out.yaml", None),
    "plan -o": (["plan", HOOKS, "-o", "{out}"], "out.yaml", None),
    "plan --exploded": (["plan", HOOKS, "--exploded", "{out}"], "out.yaml", None),
}

# The CLI under a file-size limit set once it is imported (so that only the command's own
# writes meet it), with SIGXFSZ ignored so that a write past it fails with EFBIG.
_LIMITED = textwrap.dedent(f"""
    import resource, signal, sys
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    from cli.main import main
    resource.setrlimit(resource.RLIMIT_FSIZE, ({LIMIT}, {LIMIT}))
    main(sys.argv[1:], prog_name="kr")
""")


def run_limited(args: list[str], stdin: str | None) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run([sys.executable, "-c", _LIMITED, *args], cwd=ROOT, env=env, input=stdin or "",
                          capture_output=True, text=True)


def arguments(case: str, out: str) -> tuple[list[str], str | None]:
    args, _, stdin = WRITERS[case]
    return [a.format(out=out) for a in args], stdin.format(out=out) if stdin else None


def temporaries(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@pytest.mark.parametrize("case", list(WRITERS))
def test_a_write_past_a_file_size_limit_keeps_the_old_file(tmp_path, case):
    """The write fails for real (RLIMIT_FSIZE): exit 2, the file named with the reason, its old bytes kept."""
    out = tmp_path / WRITERS[case][1]
    out.write_bytes(OLD)
    args, stdin = arguments(case, str(out))
    done = run_limited(args, stdin)
    assert done.returncode == 2, done.stderr
    assert f"error: {out}: not written: File too large (the file was left as it was)" in done.stderr.splitlines()
    assert "Traceback" not in done.stderr + done.stdout
    assert out.read_bytes() == OLD
    assert temporaries(tmp_path) == []


@pytest.mark.parametrize("case", list(WRITERS))
def test_a_folder_that_is_a_file_makes_nothing(tmp_path, case):
    """The file's folder is a file, so nothing can be made there: exit 2, the file named, nothing written."""
    blocker = tmp_path / "blocker"
    blocker.write_bytes(OLD)
    out = blocker / WRITERS[case][1]
    args, stdin = arguments(case, str(out))
    result = run(*args, input=stdin)
    assert result.exit_code == 2, result.output
    assert f"error: {out}: not written: Not a directory (no file was made)" in result.output.splitlines()
    assert "Traceback" not in result.output
    assert blocker.read_bytes() == OLD and temporaries(tmp_path) == []


def test_the_json_error_document_names_the_file(tmp_path):
    """``kr run --save OUT --json`` refused by the file system: the error document's place is OUT."""
    out = tmp_path / "blocker" / "out.yaml"
    (tmp_path / "blocker").write_bytes(OLD)
    result = run("run", HINGE, "--save", str(out), "--json")
    assert result.exit_code == 2
    error = json.loads(result.stdout)["error"]
    assert error["file"] == str(out) and error["type"] == "NotADirectoryError"
    assert error["message"] == "not written: Not a directory (no file was made)"


def test_a_write_that_succeeds_replaces_the_old_file(tmp_path):
    """The old file replaced by the new one, whole, with its permission bits, no temporary file left."""
    out = tmp_path / "out.yaml"
    out.write_bytes(OLD)
    out.chmod(0o640)
    result = run("run", HINGE, "--save", str(out))
    assert result.exit_code == 0, result.output
    assert out.read_text(encoding="utf-8").startswith("format: ")
    assert out.stat().st_mode & 0o777 == 0o640
    assert temporaries(tmp_path) == []
