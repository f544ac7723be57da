"""Files written whole or not at all: the one way ``kr`` writes a file.

A file written in place and cut short (a full disk, a file-size limit, a signal) is
neither the old file nor the new one, and no longer loads. Here the new content goes to
a temporary file in the target's folder, is flushed and synced to the disk, and only
then renamed over the target (``os.replace``, atomic within one file system), so that a
reader sees the old file or the new one, never a mix.

- :func:`write_text_atomically` -- text (UTF-8 unless told) to a file.
- :func:`write_bytes_atomically` -- bytes to a file (a PNG).

On failure the target is as it was (or still absent), the temporary file is removed,
and the error is an :class:`OSError` whose ``filename`` is the target and whose
``strerror`` gives the system's reason and says so.

A target that exists keeps its permission bits; a new one gets the permissions a plain
``open(path, "w")`` would give it (0o666 less the umask). A symbolic link is followed:
the file it points to is replaced and the link stays.
"""

from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

__all__ = ["write_text_atomically", "write_bytes_atomically"]

# A new file's permissions before the umask, as open(path, "w") creates it.
_NEW_FILE_MODE = 0o666
# How many temporary names to try should one already exist (another writer's, left over).
_NAME_TRIES = 16


def write_text_atomically(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` whole or not at all (see the module's docstring).

    Raises
    ------
    OSError
        The file could not be written (its folder missing or read-only, the disk full, a
        file-size limit); ``filename`` is ``path``, the old file is intact.
    """
    write_bytes_atomically(path, text.encode(encoding))


def write_bytes_atomically(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` whole or not at all (see the module's docstring).

    Raises
    ------
    OSError
        As :func:`write_text_atomically`.
    """
    target = Path(os.path.realpath(path))
    existed = target.exists()
    temporary: Path | None = None
    try:
        mode = stat.S_IMODE(target.stat().st_mode) if existed else None
        temporary, fd = _open_temporary(target)
        with os.fdopen(fd, "wb") as out:
            if mode is not None:
                os.chmod(temporary, mode)
            out.write(data)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, target)
        temporary = None
    except BaseException as err:  # an interrupt too: no temporary file is left behind
        if temporary is not None:
            _remove(temporary)
        if not isinstance(err, OSError):
            raise
        after = "the file was left as it was" if existed else "no file was made"
        raise OSError(err.errno, f"not written: {err.strerror or err} ({after})", str(path)) from err
    _sync_folder(target.parent)


def _open_temporary(target: Path) -> tuple[Path, int]:
    """A new file beside ``target`` (same folder, so the rename stays on one file system)."""
    tries = 0
    while True:
        candidate = target.with_name(f".{target.name}.{secrets.token_hex(4)}.tmp")
        try:
            return candidate, os.open(candidate, os.O_WRONLY | os.O_CREAT | os.O_EXCL, _NEW_FILE_MODE)
        except FileExistsError:
            tries += 1
            if tries == _NAME_TRIES:
                raise


def _remove(path: Path) -> None:
    try:
        path.unlink()
    except OSError:
        pass  # the error being reported is the one that matters


def _sync_folder(folder: Path) -> None:
    """Make the rename itself durable; a folder that cannot be synced (some systems) is left."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
