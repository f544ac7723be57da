"""The ``kr`` entry point: each command's module imported only when it runs, every command still listed."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import click
import pytest

from cli.app import COMMANDS, main
from tests.cli.conftest import run
from tests.conftest import EXAMPLES, ROOT

FIG05 = str(EXAMPLES / "fig05.yaml")

#: What a query on a file never needs: drawing, export, the drivers, the demo, the shell,
#: other commands' modules, and the network stack xml.sax pulled in for plotting.
NOT_FOR_QUERIES = ("kr.io", "kr.motion", "cli.demo_story", "cli.demo_cmd", "cli.plot_cmd", "cli.export_cmd",
                   "cli.run_cmd", "cli.shell_cmd", "cli.rules_cmd", "kr.dof.rule_check", "xml.sax",
                   "urllib.request", "http", "ssl")

# Runs kr in a fresh interpreter and prints, after it, the modules it imported as JSON.
_IMPORTS = textwrap.dedent("""
    import json, sys
    from cli.main import main
    try:
        main(sys.argv[1:], prog_name="kr")
    except SystemExit as done:
        code = done.code
    print("\\n" + json.dumps({"code": code, "modules": sorted(sys.modules)}))
""")


def imported_by(*args: str) -> list[str]:
    """The modules ``kr ARGS...`` has imported when it ends (it must end with status 0)."""
    done = subprocess.run([sys.executable, "-c", _IMPORTS, *args], cwd=ROOT, capture_output=True, text=True,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}, check=True)
    report = json.loads(done.stdout.splitlines()[-1])
    assert report["code"] in (0, None), done.stdout + done.stderr
    return report["modules"]


def within(modules: list[str], prefixes: tuple[str, ...]) -> list[str]:
    return [m for m in modules if any(m == p or m.startswith(p + ".") for p in prefixes)]


@pytest.mark.parametrize("args", [["dof", FIG05, "B2"], ["check", FIG05], ["show", FIG05, "B2"],
                                  ["show", FIG05], ["query", FIG05, "B2", "dof"]],
                         ids=["dof", "check", "show FRAME", "show", "query"])
def test_a_query_imports_only_what_it_uses(args):
    """``kr dof``, ``check``, ``show``, ``query``: no plot, export, drivers, demo, urllib.request, http or ssl."""
    assert within(imported_by(*args), NOT_FOR_QUERIES) == []


def test_rules_list_needs_no_knowledge_base():
    """``kr rules list`` reads the rule-set catalogue only: no knowledge base, no assembly model."""
    assert within(imported_by("rules", "list"), ("kr.kb", "kr.model", "kr.io", "kr.motion")) == []


def test_the_table_names_each_command_as_it_calls_itself():
    """Each entry of COMMANDS leads to a click command of that name (a typo would hide a command)."""
    ctx = click.Context(main)
    for name in COMMANDS:
        command = main.get_command(ctx, name)
        assert isinstance(command, click.Command) and command.name == name


def test_help_lists_every_command_with_its_one_line_help():
    """``kr --help`` lists every command of the table with the first line of its docstring."""
    result = run("--help")
    assert result.exit_code == 0, result.output
    listed = result.output.split("Commands:\n", 1)[1].splitlines()
    ctx = click.Context(main)
    assert [line.split()[0] for line in listed] == sorted(COMMANDS)
    for line in listed:
        name, shown = line.split(None, 1)
        command = main.get_command(ctx, name)
        assert command is not None and command.help is not None
        first = " ".join(command.help.split("\n\n")[0].split())
        assert shown.removesuffix("...") and first.startswith(shown.removesuffix("..."))


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_each_command_has_its_own_help(name):
    """``kr COMMAND --help`` shows the command's usage line."""
    result = run(name, "--help")
    assert result.exit_code == 0, result.output
    assert result.output.startswith(f"Usage: kr {name} ")


def test_the_console_script_freezes_what_start_up_loaded():
    """``run`` (the ``kr`` script) freezes the start-up objects before the command, so no full
    collection walks them; what the command makes is still collected."""
    script = textwrap.dedent("""
        import gc, sys
        from cli.main import run
        sys.argv = ["kr", "--version"]
        try:
            run()
        except SystemExit:
            pass
        print(gc.get_freeze_count() > 10_000, gc.isenabled())
    """)
    done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, check=True)
    assert done.stdout.splitlines()[-1] == "True True"


def test_an_unknown_command_is_still_a_usage_error():
    """A name not in the table: click's usage error, exit 2, naming the name."""
    result = run("plto", FIG05)
    assert result.exit_code == 2 and "No such command 'plto'" in result.output
