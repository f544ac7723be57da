"""The console entry point: the :data:`cli.app.main` group with every command added.

Each command module imports :data:`cli.app.main` and adds its commands; importing them
here is what makes ``kr --help`` list them all.
"""

from __future__ import annotations

import cli.demo_cmd  # noqa: F401
import cli.dof_cmds  # noqa: F401
import cli.export_cmd  # noqa: F401
import cli.kb_cmds  # noqa: F401
import cli.plot_cmd  # noqa: F401
import cli.rules_cmd  # noqa: F401
import cli.run_cmd  # noqa: F401
import cli.shell_cmd  # noqa: F401
from cli.app import main

__all__ = ["main", "run"]


def run() -> None:
    """Run ``kr`` on ``sys.argv`` (the console script)."""
    main(prog_name="kr")


if __name__ == "__main__":
    run()
