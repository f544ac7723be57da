"""Files written whole or not at all: the old file intact and the target named when a write fails."""

from __future__ import annotations

import errno
import os
import stat
import subprocess
import sys
import textwrap

import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.model import files
from kr.model.files import write_bytes_atomically, write_text_atomically
from tests.conftest import ROOT

OLD = "old: file\n"


def leftovers(folder) -> list[str]:
    """Files in ``folder`` other than the ones a test made on purpose: temporary files."""
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


def current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


class TestWrites:
    """What a write that succeeds leaves: the new content, the permissions, no temporary file."""

    def test_a_new_file_gets_the_permissions_open_would_give(self, tmp_path):
        """A new file: its text, and mode 0o666 less the umask, as ``open(path, "w")`` makes it."""
        target = tmp_path / "new.yaml"
        write_text_atomically(target, "a: 1\n")
        assert target.read_text(encoding="utf-8") == "a: 1\n"
        assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~current_umask()
        assert leftovers(tmp_path) == []

    @pytest.mark.parametrize("mode", [0o600, 0o640, 0o755], ids=oct)
    def test_an_existing_file_keeps_its_permission_bits(self, tmp_path, mode):
        """Replacing a file keeps its mode, where a bare rename would give the temporary file's."""
        target = tmp_path / "old.yaml"
        target.write_text(OLD)
        target.chmod(mode)
        write_text_atomically(target, "new: file\n")
        assert target.read_text() == "new: file\n"
        assert stat.S_IMODE(target.stat().st_mode) == mode

    def test_a_symbolic_link_is_followed_and_kept(self, tmp_path):
        """Writing through a link replaces the file it points to; the link stays a link."""
        real = tmp_path / "real.yaml"
        real.write_text(OLD)
        link = tmp_path / "link.yaml"
        link.symlink_to(real)
        write_text_atomically(link, "new: file\n")
        assert link.is_symlink() and real.read_text() == "new: file\n"

    def test_text_is_utf_8(self, tmp_path):
        """Text is written as UTF-8 whatever the locale says."""
        target = tmp_path / "t.yaml"
        write_text_atomically(target, "name: Ünïcode ✓\n")
        assert target.read_bytes() == "name: Ünïcode ✓\n".encode()

    @given(data=st.binary(max_size=4096))
    def test_what_is_written_reads_back(self, tmp_path_factory, data):
        """Any bytes written are the bytes read back."""
        target = tmp_path_factory.mktemp("w") / "out.bin"
        write_bytes_atomically(target, data)
        assert target.read_bytes() == data


def fail_with(monkeypatch, name: str, error: BaseException) -> None:
    """Make ``os.NAME`` raise ``error`` inside :mod:`kr.model.files`."""
    def failing(*args, **kwargs):
        raise error
    monkeypatch.setattr(files.os, name, failing)


class TestFailures:
    """A write that fails leaves the old file byte for byte, no temporary file, and names the file."""

    def test_a_file_size_limit_leaves_the_old_file(self, tmp_path):
        """Past RLIMIT_FSIZE (SIGXFSZ ignored, so the write fails with EFBIG): old bytes kept, file named."""
        target = tmp_path / "out.yaml"
        target.write_text(OLD)
        script = textwrap.dedent(f"""
            import resource, signal, sys
            from kr.model.files import write_text_atomically
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (64, 64))
            try:
                write_text_atomically({str(target)!r}, "x" * 10_000)
            except OSError as err:
                print(err.errno, err.filename, err.strerror, sep="\\n")
        """)
        done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True,
                              env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}, check=True)
        code, filename, reason = done.stdout.splitlines()
        assert int(code) == errno.EFBIG and filename == str(target)
        assert reason == "not written: File too large (the file was left as it was)"
        assert target.read_text() == OLD
        assert leftovers(tmp_path) == []

    def test_a_folder_that_is_a_file_makes_nothing(self, tmp_path):
        """A target whose parent is a file (so no temporary file can be made): the target named."""
        blocker = tmp_path / "blocker"
        blocker.write_text(OLD)
        target = blocker / "out.yaml"
        with pytest.raises(NotADirectoryError) as caught:
            write_text_atomically(target, "new: file\n")
        assert caught.value.filename == str(target)
        assert caught.value.strerror == "not written: Not a directory (no file was made)"
        assert blocker.read_text() == OLD

    @pytest.mark.parametrize("name", ["fsync", "replace"], ids=["the sync fails", "the rename fails"])
    def test_a_late_failure_leaves_the_old_file(self, tmp_path, monkeypatch, name):
        """Failing after the content was written (the sync, the rename): the old file and no temporary."""
        target = tmp_path / "out.yaml"
        target.write_text(OLD)
        fail_with(monkeypatch, name, OSError(errno.EIO, "Input/output error"))
        with pytest.raises(OSError, match="not written: Input/output error") as caught:
            write_text_atomically(target, "new: file\n")
        assert caught.value.filename == str(target) and caught.value.errno == errno.EIO
        assert target.read_text() == OLD
        assert leftovers(tmp_path) == []

    def test_an_interrupt_removes_the_temporary_file(self, tmp_path, monkeypatch):
        """Ctrl-C in the middle: the interrupt goes on as it was, the old file stays, no temporary file."""
        target = tmp_path / "out.yaml"
        target.write_text(OLD)
        fail_with(monkeypatch, "fsync", KeyboardInterrupt())
        with pytest.raises(KeyboardInterrupt):
            write_text_atomically(target, "new: file\n")
        assert target.read_text() == OLD
        assert leftovers(tmp_path) == []
