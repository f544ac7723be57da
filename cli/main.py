"""The console entry point: :data:`cli.app.main`, the group that finds each command in
:data:`cli.app.COMMANDS` and imports its module only when it runs."""

from __future__ import annotations

import gc

from cli.app import main

__all__ = ["main", "run"]


def run() -> None:
    """Run ``kr`` on ``sys.argv`` (the console script)."""
    # What is loaded by now (click, numpy, networkx, the rule engine) lives as long as the
    # process. Frozen, it is left out of the collector's full passes: one such pass, over
    # every imported module's objects, cost ~20 ms of a ~0.4 s ``kr dof``. Only here, not
    # in ``main``, which tests call again and again in one process.
    gc.freeze()
    main(prog_name="kr")


if __name__ == "__main__":
    run()
