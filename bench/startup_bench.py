"""Benchmark: how long a one-line ``kr`` query takes from a cold process, against the bare imports.

Run by hand: ``python -m bench.startup_bench [--repeat N] [--no-cache]``.

Cases: the baseline ``python -c 'import numpy, networkx, yaml, click'`` (the libraries
every command needs), the interpreter alone, and ``kr dof``, ``kr check``, ``kr show``
on ``examples/fig05.yaml``, ``kr --help``. Each is a fresh ``python`` process, timed
wall to wall and by the CPU time it used (user and system: the other work on a shared
machine disturbs it less than the wall time), the best of ``--repeat`` runs, the cases
interleaved round by round. Each is printed with its ratio to the baseline measured in
the same run; the aim (issue 13) is ``kr dof`` within 1.3x. The bench's own
timer is not :func:`bench.timing.best_of`, which cannot see a child's CPU time.

By default our own modules' bytecode is cached in a temporary folder
(``PYTHONPYCACHEPREFIX``), warmed by one untimed run of each case, as an installed
package has it (the libraries in site-packages have theirs). ``--no-cache`` sets
``PYTHONDONTWRITEBYTECODE`` instead: the libraries' bytecode is read where it was
installed, and our modules, in a checkout that has never written any, are compiled at
every start.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = "examples/fig05.yaml"

#: The ``kr`` console script's entry, run in a fresh interpreter.
_KR = [sys.executable, "-c", "import sys; sys.argv[0] = 'kr'; from cli.main import run; run()"]
BASELINE = [sys.executable, "-c", "import numpy, networkx, yaml, click"]
BASELINE_NAME = "baseline: import numpy, networkx, yaml, click"
CASES: dict[str, list[str]] = {
    "python -c pass": [sys.executable, "-c", "pass"],
    f"kr dof {EXAMPLE} B2": [*_KR, "dof", EXAMPLE, "B2"],
    f"kr check {EXAMPLE}": [*_KR, "check", EXAMPLE],
    f"kr show {EXAMPLE} B2": [*_KR, "show", EXAMPLE, "B2"],
    "kr --help": [*_KR, "--help"],
}


def _environment(cache: str | None) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYTHONPYCACHEPREFIX", None)
    if cache is None:
        env["PYTHONDONTWRITEBYTECODE"] = "1"  # the libraries' own __pycache__ is still read
    else:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        env["PYTHONPYCACHEPREFIX"] = cache
    return env


def _run_once(command: list[str], env: dict[str, str]) -> tuple[float, float]:
    """One run of ``command``: (wall seconds, CPU seconds of the child, user and system)."""
    start = time.perf_counter()
    child = subprocess.Popen(command, cwd=ROOT, env=env, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        raise subprocess.CalledProcessError(child.returncode, command)
    return wall, usage.ru_utime + usage.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="Runs of each case; the best is kept.")
    parser.add_argument("--no-cache", action="store_true", help="Compile our modules at every start.")
    args = parser.parse_args()
    commands = {BASELINE_NAME: BASELINE, **CASES}
    wall = {name: float("inf") for name in commands}
    cpu = dict(wall)
    with tempfile.TemporaryDirectory(prefix="kr-pyc-") as cache:
        env = _environment(None if args.no_cache else cache)
        for command in commands.values():  # warm the caches: the disk's and the bytecode's
            _run_once(command, env)
        # Interleaved rounds, so that a burst of load elsewhere hits every case alike.
        for _ in range(max(1, args.repeat)):
            for name, command in commands.items():
                seconds, used = _run_once(command, env)
                wall[name], cpu[name] = min(wall[name], seconds), min(cpu[name], used)
    mode = "compiled at every start (no bytecode cache)" if args.no_cache else "bytecode cached"
    print(f"start-up, best of {args.repeat}, our modules {mode}; ratios to the baseline:")
    print(f"  {'':<44} {'wall':>8} {'ratio':>6} {'CPU':>8} {'ratio':>6}")
    for name in commands:
        print(f"  {name:<44} {wall[name] * 1000:5.0f} ms {wall[name] / wall[BASELINE_NAME]:5.2f}x "
              f"{cpu[name] * 1000:5.0f} ms {cpu[name] / cpu[BASELINE_NAME]:5.2f}x")
    dof = f"kr dof {EXAMPLE} B2"
    print(f"aim: kr dof within 1.30x of the baseline; measured {wall[dof] / wall[BASELINE_NAME]:.2f}x wall, "
          f"{cpu[dof] / cpu[BASELINE_NAME]:.2f}x CPU")


if __name__ == "__main__":
    main()
