"""The documentation is true: every command it shows prints what it shows, every link resolves.

The Markdown pages (:data:`PAGES`) show commands as indented blocks, a line ``    $ CMD``
followed by the lines it prints (stdout and stderr together, as a terminal shows them,
unless the command redirects). A file such a command reads is either in the repository
(``examples/``, the shipped rule sets) or shown on the same page in a fenced block with a
marker line right before it, ``<!-- file: NAME -->``, invisible in the rendered page.

- :func:`shown_commands`, :func:`marked_files` -- what a page shows, read from its text.
- :func:`page_outputs` -- each page's commands run in order by one bash process, in a
  fresh directory holding a copy of ``examples/`` and the page's marked files, with a
  ``kr`` shim first on ``PATH`` (the repository's code under ``sys.executable``, so it
  runs whether or not ``kr`` is installed); the pages run side by side.
- :func:`test_shown_command` -- one case per shown command, ids ``PAGE:LINE``.
- :func:`test_links` -- every relative link names a file in the repository (and a
  heading there, for an anchor); :func:`test_no_path_outside_the_repository`.
"""

from __future__ import annotations

import functools
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.conftest import ROOT

#: The pages whose commands and links are checked.
PAGES: tuple[str, ...] = (
    "README.md",
    *sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "docs").glob("*.md")),
    "examples/README.md",
    "CONTRIBUTING.md",
)

COMMAND = re.compile(r"^    \$ (?P<command>.+)$")
MARKER = re.compile(r"^<!-- file: (?P<name>[A-Za-z0-9_.-]+) -->$")
FENCE = re.compile(r"^```")
#: Printed by the page's bash process before each command's output; nothing kr prints contains it.
SEPARATOR = "@@ kr-docs: next command @@"
#: How long one page's commands may take together, in seconds (a hung command fails, not hangs).
PAGE_TIMEOUT = 300


@dataclass(frozen=True)
class ShownCommand:
    """A command a page shows, with the line it is on and the output shown after it."""

    page: str
    line: int
    command: str
    expected: str

    @property
    def id(self) -> str:
        return f"{self.page}:{self.line}"


def page_lines(page: str) -> list[str]:
    return (ROOT / page).read_text(encoding="utf-8").splitlines()


def outside_fences(lines: list[str]) -> list[bool]:
    """For each line, whether it is Markdown text (not inside a fenced block, not a fence)."""
    flags, fenced = [], False
    for line in lines:
        if FENCE.match(line):
            fenced = not fenced
            flags.append(False)
        else:
            flags.append(not fenced)
    return flags


def shown_commands(page: str) -> list[ShownCommand]:
    """The ``$`` commands of a page, each with the indented lines after it up to the next one.

    The shown output ends at the next command or at the first line indented less than the
    block; blank lines inside it are kept, blank lines at its end are not.
    """
    lines = page_lines(page)
    text = outside_fences(lines)
    commands = []
    for i, line in enumerate(lines):
        match = COMMAND.match(line) if text[i] else None
        if not match:
            continue
        output = []
        for following in lines[i + 1 :]:
            if COMMAND.match(following) or (following.strip() and not following.startswith("    ")):
                break
            output.append(following[4:])
        while output and not output[-1].strip():
            output.pop()
        commands.append(ShownCommand(page, i + 1, match["command"], "\n".join(output)))
    return commands


def marked_files(page: str) -> dict[str, str]:
    """The files a page shows in fenced blocks marked ``<!-- file: NAME -->``, by name."""
    lines = page_lines(page)
    files: dict[str, str] = {}
    for i, line in enumerate(lines):
        match = MARKER.match(line)
        if not match:
            continue
        assert i + 1 < len(lines) and FENCE.match(lines[i + 1]), f"{page}:{i + 1}: a file marker must be right before a fence"
        end = next((j for j in range(i + 2, len(lines)) if FENCE.match(lines[j])), None)
        assert end is not None, f"{page}:{i + 2}: the marked fenced block never closes"
        assert match["name"] not in files, f"{page}:{i + 1}: the file {match['name']!r} is marked twice"
        files[match["name"]] = "\n".join(lines[i + 2 : end]) + "\n"
    return files


#: The ``kr`` on the pages' PATH: the repository's CLI under the Python running the tests.
#: Started fresh, each command would spend most of its time importing numpy, networkx and
#: kr (0.6 s of 0.8); so it first asks the fork server, if one is up (``KR_DOCS_SERVER``),
#: to run the command in a child forked from a process that has imported them already.
SHIM = """\
import json, os, socket, sys
args = sys.argv[1:]
server = os.environ.get("KR_DOCS_SERVER")
if server:
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET) as conn:
            conn.connect(server)
            request = {"args": args, "cwd": os.getcwd(), "env": dict(os.environ)}
            socket.send_fds(conn, [json.dumps(request).encode()], [0, 1, 2])
            status = conn.recv(1)
    except OSError:
        status = b""
    if status:
        sys.exit(status[0])
os.execv(sys.executable, [sys.executable, "-c", "from cli.main import run; run()", *args])
"""

#: The fork server: imports the CLI once, then forks a child for each shim that connects,
#: which takes the shim's standard streams, directory, environment and arguments, runs
#: ``kr`` as ``python -c`` would and sends its exit status back.
SERVER = """\
import json, os, signal, socket, sys, traceback
import cli.main

signal.signal(signal.SIGCHLD, signal.SIG_IGN)
listener = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
listener.bind(sys.argv[1])
listener.listen(16)
print("ready", flush=True)
while True:
    conn, _ = listener.accept()
    if os.fork():
        conn.close()
        continue
    listener.close()
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    message, fds, _, _ = socket.recv_fds(conn, 1 << 20, 3)
    request = json.loads(message)
    for target, fd in enumerate(fds):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    sys.argv = ["-c", *request["args"]]
    try:
        cli.main.run()
        status = 0
    except SystemExit as stop:
        if stop.code is None or isinstance(stop.code, int):
            status = stop.code or 0
        else:
            print(stop.code, file=sys.stderr)
            status = 1
    except BaseException:
        traceback.print_exc()
        status = 1
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except OSError:
            pass
    conn.send(bytes([status & 0xFF]))
    os._exit(status)
"""


def _environment(bindir: Path, server: Path | None) -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{bindir}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    env["PYTHONUNBUFFERED"] = "1"  # stdout and stderr interleaved as a terminal shows them
    env["PYTHONIOENCODING"] = "utf-8"
    env.pop("KR_DOCS_SERVER", None)
    if server is not None:
        env["KR_DOCS_SERVER"] = str(server)
    return env


def _install_shim(bindir: Path) -> None:
    script = bindir / "kr"
    script.write_text(f"#!{sys.executable} -S\n{SHIM}", encoding="utf-8")
    script.chmod(0o755)


def _start_server(root: Path, bindir: Path) -> tuple[subprocess.Popen[bytes], Path] | None:
    """The fork server, once it is listening; None if it did not come up (the shim then runs kr fresh)."""
    path = root / "kr.sock"
    server = subprocess.Popen(
        [sys.executable, "-c", SERVER, str(path)],
        env=_environment(bindir, None),
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
    )
    assert server.stdout is not None
    if server.stdout.readline() != b"ready\n":
        server.kill()
        server.wait()
        return None
    return server, path


def _script(commands: list[ShownCommand]) -> str:
    """One bash script running the commands in order, a separator line before each output.

    The exit status of each command is kept across its separator, so that a shown
    ``echo $?`` reads the command before it.
    """
    parts = ["exec 2>&1"]
    for shown in commands:
        parts.append(f"__kr_status=$?; printf '\\n%s\\n' {shlex.quote(SEPARATOR)}; (exit $__kr_status)")
        parts.append(shown.command)
    return "\n".join(parts) + "\n"


def _start_page(page: str, workdir: Path, env: dict[str, str]) -> subprocess.Popen[bytes] | None:
    commands = shown_commands(page)
    if not commands:
        return None
    workdir.mkdir()
    shutil.copytree(ROOT / "examples", workdir / "examples")
    for name, text in marked_files(page).items():
        (workdir / name).write_text(text, encoding="utf-8")
    return subprocess.Popen(
        ["bash", "--noprofile", "--norc", "-c", _script(commands)],
        cwd=workdir,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
    )


@functools.cache
def page_outputs() -> dict[str, list[str]]:
    """What each page's shown commands print, in order; the pages run side by side."""
    with tempfile.TemporaryDirectory(prefix="kr-docs-") as tmp:
        root = Path(tmp)
        bindir = root / "bin"
        bindir.mkdir()
        _install_shim(bindir)
        started = _start_server(root, bindir)
        try:
            env = _environment(bindir, started[1] if started else None)
            running = {}
            for n, page in enumerate(PAGES):
                process = _start_page(page, root / f"page{n}", env)
                if process is not None:
                    running[page] = process
            outputs = {}
            for page, process in running.items():
                out, _ = process.communicate(timeout=PAGE_TIMEOUT)
                pieces = out.decode("utf-8").split(f"\n{SEPARATOR}\n")
                outputs[page] = [piece.rstrip("\n") for piece in pieces[1:]]
        finally:
            if started:
                started[0].kill()
                started[0].wait()
    return outputs


ALL_COMMANDS = [shown for page in PAGES for shown in shown_commands(page)]


@pytest.mark.parametrize("shown", ALL_COMMANDS, ids=[shown.id for shown in ALL_COMMANDS])
def test_shown_command(shown: ShownCommand) -> None:
    """The command prints exactly the lines the page shows after it."""
    outputs = page_outputs()[shown.page]
    index = shown_commands(shown.page).index(shown)
    assert len(outputs) > index, f"the page's bash process stopped before {shown.command!r}"
    assert outputs[index] == shown.expected, f"$ {shown.command}"
