"""Writing outputs without losing data: every file is written to a temporary file in the target's folder and
renamed over the target (``os.replace``, atomic on POSIX and Windows), so a writer killed or failing midway
leaves the old file whole and no half-written one. Recordings are also fsync-ed (file and folder) before and
after the rename, so a power loss cannot leave a renamed but empty file either.

An output that is one of the command's inputs is refused: writing it would destroy what is being read.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from typing import IO, Iterable, Iterator, Optional


class SameFileError(ValueError):
    """An output path names one of the inputs."""


def _same(a: str, b: str) -> bool:
    if os.path.exists(a) and os.path.exists(b):
        return os.path.samefile(a, b)
    return os.path.realpath(a) == os.path.realpath(b)


def refuse_input_as_output(output: str, inputs: Iterable[Optional[str]], what: str = "output") -> None:
    """Raises SameFileError when ``output`` is (or is a link to) one of ``inputs`` (None entries are ignored)."""
    for i in inputs:
        if i and _same(output, i):
            raise SameFileError(f"{what} {output} is also an input ({i}): refusing to overwrite what is being read")


def _fsync_dir(directory: str) -> None:
    if os.name != "posix":
        return  # Windows cannot open a folder for fsync; its rename is durable with the file's own flush
    fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(path: str, fsync: bool = False, inputs: Iterable[Optional[str]] = ()) -> Iterator[str]:
    """A temporary path beside ``path`` for a writer that wants a file name (torch.save, np.savez, onnx.save);
    renamed over ``path`` when the block ends without an exception, removed otherwise."""
    refuse_input_as_output(path, inputs)
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=directory)
    os.close(fd)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; the target gets what a plain open would give it
        yield tmp
        if fsync:
            with open(tmp, "rb+") as f:
                os.fsync(f.fileno())
        os.replace(tmp, path)
        if fsync:
            _fsync_dir(directory)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_open(path: str, mode: str = "wb", fsync: bool = False, inputs: Iterable[Optional[str]] = (),
                **open_kwargs) -> Iterator[IO]:
    """``open(path, mode)`` for writing, through a temporary file renamed over ``path`` at the end."""
    if not mode.startswith("w"):
        raise ValueError("atomic_open writes whole files: mode 'w' or 'wb'")
    with atomic_path(path, fsync, inputs) as tmp:
        with open(tmp, mode, **open_kwargs) as f:
            yield f
            f.flush()


def write_bytes_atomic(path: str, data: bytes, fsync: bool = False, inputs: Iterable[Optional[str]] = ()) -> None:
    with atomic_open(path, "wb", fsync, inputs) as f:
        f.write(data)


def write_text_atomic(path: str, text: str, fsync: bool = False, inputs: Iterable[Optional[str]] = ()) -> None:
    with atomic_open(path, "w", fsync, inputs, encoding="utf-8", newline="\n") as f:
        f.write(text)
