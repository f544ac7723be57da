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
- :func:`test_code_table_says_what_kr_dof_says` -- rule-language.md's table of codes.
- :func:`test_links` -- every relative link names a file in the repository (and a
  heading there, for an anchor); :func:`test_no_path_outside_the_repository`,
  :func:`test_no_file_names_the_shared_notes`.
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

from kr.dof.constraints import CODE_MEANINGS, NAMED_DOF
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


def shown_commands(page: str, lines: list[str] | None = None) -> list[ShownCommand]:
    """The ``$`` commands of a page, each with the indented lines after it up to the next one.

    The shown output ends at the next command or at the first line indented less than the
    block; blank lines inside it are kept, blank lines at its end are not.
    """
    lines = page_lines(page) if lines is None else lines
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


def marked_files(page: str, lines: list[str] | None = None) -> dict[str, str]:
    """The files a page shows in fenced blocks marked ``<!-- file: NAME -->``, by name."""
    lines = page_lines(page) if lines is None else lines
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


#: The ``kr`` on the pages' PATH: the repository's CLI under the Python running the tests,
#: so that the pages run whether or not ``kr`` is installed.
SHIM = """\
import os, sys
os.execv(sys.executable, [sys.executable, "-c", "from cli.main import run; run()", *sys.argv[1:]])
"""


def _environment(bindir: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{bindir}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    env["PYTHONUNBUFFERED"] = "1"  # stdout and stderr interleaved as a terminal shows them
    env["PYTHONIOENCODING"] = "utf-8"
    return env


def _install_shim(bindir: Path) -> None:
    script = bindir / "kr"
    script.write_text(f"#!{sys.executable} -S\n{SHIM}", encoding="utf-8")
    script.chmod(0o755)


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
        env = _environment(bindir)
        running: dict[str, subprocess.Popen[bytes]] = {}
        try:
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
            for process in running.values():
                if process.poll() is None:
                    process.kill()
                    process.wait()
    return outputs


SAMPLE_PAGE = """\
Text.

<!-- file: a.yaml -->
```yaml
assembly: a
```

```
    $ not a command: in a fence
```

    $ kr check a.yaml
    first line

    after a blank line
    $ echo $?
    0

      indented deeper: still the output
    $ kr two
- a list item ends the output
""".splitlines()


def test_reader() -> None:
    """Commands, their shown output and marked files are read as the tests above rely on."""
    shown = shown_commands("p.md", SAMPLE_PAGE)
    assert [(s.line, s.command, s.expected) for s in shown] == [
        (12, "kr check a.yaml", "first line\n\nafter a blank line"),
        (16, "echo $?", "0\n\n  indented deeper: still the output"),
        (20, "kr two", ""),
    ]
    assert shown[0].id == "p.md:12"
    assert marked_files("p.md", SAMPLE_PAGE) == {"a.yaml": "assembly: a\n"}
    with pytest.raises(AssertionError, match="right before a fence"):
        marked_files("p.md", ["<!-- file: b.yaml -->", "", "```yaml", "```"])


ALL_COMMANDS = [shown for page in PAGES for shown in shown_commands(page)]


@pytest.mark.parametrize("shown", ALL_COMMANDS, ids=[shown.id for shown in ALL_COMMANDS])
def test_shown_command(shown: ShownCommand) -> None:
    """The command prints exactly the lines the page shows after it."""
    outputs = page_outputs()[shown.page]
    index = shown_commands(shown.page).index(shown)
    assert len(outputs) > index, f"the page's bash process stopped before {shown.command!r}"
    assert outputs[index] == shown.expected, f"$ {shown.command}"



def test_code_table_says_what_kr_dof_says() -> None:
    """rule-language.md's table of codes glosses each code as kr dof does, with its DOF."""
    lines = page_lines("docs/rule-language.md")
    start = lines.index("| code | what it lets a body do | DOF |")
    rows = {}
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        code, meaning, dof = (cell.strip() for cell in line.strip("|").split("|"))
        rows[code] = (meaning, int(dof))
    assert rows == {code: (CODE_MEANINGS[code], dof) for code, dof in NAMED_DOF.items()}

LINK = re.compile(r"(?<!\!)\[[^\]]*\]\((?P<target>[^)\s]+)\)")
CODE_SPAN = re.compile(r"`[^`]*`")
HEADING = re.compile(r"^#{1,6} (?P<title>.+?)\s*#*$")
#: A relative path in text: one or more ``../`` and what follows.
UP_PATH = re.compile(r"(?:\.\./)+[\w.-][\w./-]*")
#: Absolute paths of this machine that a reader's clone does not have.
MACHINE_PATH = re.compile(r"(?<![\w.])/(?:work|root|home|tmp)/[\w./-]+")


def markdown_text(page: str) -> list[tuple[int, str]]:
    """The page's prose lines (line number, text), without fenced or indented code and code spans."""
    lines = page_lines(page)
    text = outside_fences(lines)
    return [(n + 1, CODE_SPAN.sub("", line)) for n, line in enumerate(lines) if text[n] and not line.startswith("    ")]


def slug(title: str) -> str:
    """The anchor GitHub gives a heading: lower case, punctuation dropped, blanks as hyphens."""
    title = title.replace("`", "").strip().lower()
    return re.sub(r"[^\w\- ]", "", title).replace(" ", "-")


@functools.cache
def anchors(path: Path) -> frozenset[str]:
    """The anchors of a Markdown file's headings (a repeated one gets ``-1``, ``-2``, ...)."""
    lines = path.read_text(encoding="utf-8").splitlines()
    text = outside_fences(lines)
    seen: dict[str, int] = {}
    found = set()
    for line, is_text in zip(lines, text, strict=True):
        match = HEADING.match(line) if is_text else None
        if match:
            base = slug(match["title"])
            count = seen.get(base, 0)
            seen[base] = count + 1
            found.add(base if count == 0 else f"{base}-{count}")
    return frozenset(found)


def links(page: str) -> list[tuple[int, str]]:
    return [(n, m["target"]) for n, line in markdown_text(page) for m in LINK.finditer(line)]


@pytest.mark.parametrize("page", PAGES)
def test_links(page: str) -> None:
    """Every relative link names a file in the repository, and a heading of it for an anchor."""
    broken = []
    for n, target in links(page):
        if re.match(r"[a-z]+:", target):  # https:, mailto:
            continue
        path_part, _, anchor = target.partition("#")
        path = ((ROOT / page).parent / path_part).resolve() if path_part else ROOT / page
        if not path.is_relative_to(ROOT) or not path.exists():
            broken.append(f"{page}:{n}: {target} (no such file in the repository)")
        elif anchor and path.suffix == ".md" and anchor not in anchors(path):
            broken.append(f"{page}:{n}: {target} (no heading #{anchor} there)")
    assert not broken, "\n".join(broken)


def test_links_are_found() -> None:
    """The link reader sees links, anchors included, and not those in code."""
    assert ("README.md", "docs/format.md") in [(p, t) for p in PAGES for _, t in links(p)]
    assert any("#" in t for p in PAGES for _, t in links(p))
    assert "format.md#a-first-file" not in [t for _, t in links("docs/format.md")]
    assert slug("The cooperative order (paper 8.2, Fig. 17)") == "the-cooperative-order-paper-82-fig-17"
    assert slug("`kr check FILE [--json]`") == "kr-check-file---json"


@pytest.mark.parametrize("page", PAGES)
def test_no_path_outside_the_repository(page: str) -> None:
    """A page names no path outside the repository: no ``../`` past its root, no path of this machine."""
    lines = page_lines(page)
    outside = [
        f"{page}:{n}: {found}"
        for n, line in enumerate(lines, 1)
        for found in UP_PATH.findall(line)
        if not ((ROOT / page).parent / found).resolve().is_relative_to(ROOT)
    ]
    outside += [f"{page}:{n}: {found}" for n, line in enumerate(lines, 1) for found in MACHINE_PATH.findall(line)]
    assert not outside, "\n".join(outside)


def test_no_file_names_the_shared_notes() -> None:
    """No text file of the repository refers to the notes kept beside it (a clone does not have them)."""
    needle = re.compile(r"\.\./shared\b|/work/share[d]\b")
    suffixes = {".py", ".md", ".yaml", ".yml", ".toml", ".cfg", ".txt", ".sh", ""}
    found = []
    for folder, subfolders, files in os.walk(ROOT):
        subfolders[:] = [
            s for s in subfolders if (s == ".ci" or not s.startswith(".")) and s != "__pycache__" and not s.endswith(".egg-info")
        ]
        for name in files:
            path = Path(folder, name)
            if path.suffix in suffixes:
                text = path.read_text(encoding="utf-8", errors="replace")
                found += [f"{path.relative_to(ROOT)}: {m[0]}" for m in needle.finditer(text)]
    assert not found, "\n".join(found)
