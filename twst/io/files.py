"""Writing outputs the way a careful command-line tool does.

* Every output name is checked before the computation starts
  (:func:`file_target`, :func:`dir_target`): a missing folder, a folder that
  cannot be written (read-only, immutable, or not a folder), a path that is a
  directory is one :class:`OutputError` line, and nothing is computed.
* ``-`` is standard output, and so is ``/dev/stdout`` (or ``/dev/fd/1``),
  whatever the shell connected it to.  A symlink is followed and its target
  written, as ``cp`` and shells do.  A FIFO, a character device or another
  open descriptor (``/dev/fd/N``) is written in place (appended to, never
  truncated or replaced).
* A regular file is written to a temporary name beside it and renamed into
  place, so an interrupted run never leaves half a file.  A new file gets the
  user's umask (0644 under umask 022); an overwritten file keeps its mode.
* A folder of outputs (``--out``, ``--plot DIR``) is filled in a staging
  folder and moved in at the end; files that an earlier run wrote there and
  this run did not (listed in the folder's ``.twst-manifest``) are removed, so
  that no stale figure sits beside the new page.
* Writing itself can still fail (a full disk, ``/dev/full``, a descriptor
  closed under us): every ``OSError`` while writing is one
  :class:`OutputError` naming the output and the reason; a regular file is
  then untouched (the temporary is removed), a folder keeps what it had.
  A closed pipe (``BrokenPipeError``) is not an error of the output: it is
  passed on, for the command to end quietly as ``head`` expects.
"""
from __future__ import annotations

import contextlib
import os
import re
import shutil
import stat
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

MANIFEST = ".twst-manifest"


class OutputError(ValueError):
    """An output that cannot be written: one line naming it and the reason."""


@contextlib.contextmanager
def _writing(arg: str):
    """Turn an OSError while writing output ``arg`` into an OutputError."""
    try:
        yield
    except BrokenPipeError:
        raise
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise OutputError(f"{arg}: cannot write: {reason}") from None


@dataclass(frozen=True)
class FileTarget:
    arg: str  # as the user wrote it
    path: Path | None  # the file to write (symlinks resolved); None for standard output
    kind: str  # "stdout" | "special" (FIFO, character device) | "regular" | "new"

    def __str__(self):
        return self.arg


@dataclass(frozen=True)
class DirTarget:
    arg: str
    path: Path  # the folder (symlinks resolved)

    def __str__(self):
        return self.arg


def umask() -> int:
    """The process umask, read without changing it where Linux allows."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except OSError:
        pass
    old = os.umask(0o022)
    os.umask(old)
    return old


def _probe_folder(folder: Path, arg: str) -> None:
    """Can a file be created in folder?  Tried, not inferred from permission
    bits: root ignores them, and an immutable folder refuses even root."""
    try:
        fd, name = tempfile.mkstemp(prefix=".twst-probe-", dir=folder)
    except OSError as exc:
        raise OutputError(f"{arg}: cannot write in folder {folder}: {exc.strerror}") from None
    os.close(fd)
    os.unlink(name)


_DESCRIPTOR = re.compile(r"^/(?:dev|proc/(?:self|\d+))/fd/(\d+)$")


def _descriptor(arg: str):
    """The descriptor number that /dev/stdout, /dev/stderr, /dev/fd/N or
    /proc/self/fd/N names, or None.  Such a name is a file this process has
    open (a terminal, a pipe, a file the shell redirected to): it is written
    in place, never replaced -- renaming a new file over what it resolves to
    would detach the data from the descriptor."""
    if arg in ("/dev/stdout", "/dev/stderr"):
        return 1 if arg == "/dev/stdout" else 2
    m = _DESCRIPTOR.match(arg)
    if m and (arg.startswith("/dev/") or arg.split("/")[2] in ("self", str(os.getpid()))):
        return int(m.group(1))
    return None


def file_target(arg: str) -> FileTarget:
    """Check an output file name before any work; see the module docs."""
    if arg == "-":
        return FileTarget(arg, None, "stdout")
    if not arg:
        raise OutputError("an output file name is empty")
    fd = _descriptor(arg)
    if fd == 1:
        return FileTarget(arg, None, "stdout")  # the same stream as '-'
    if fd is not None:
        if not os.path.exists(arg):
            raise OutputError(f"{arg}: no such open file descriptor")
        if not os.access(arg, os.W_OK):
            raise OutputError(f"{arg}: cannot be written (permission denied)")
        return FileTarget(arg, Path(arg), "special")
    if os.path.basename(arg) in ("", ".", ".."):  # 'out/', 'out/.': a folder, even one that does not exist yet
        raise OutputError(f"{arg}: names a folder, expected a file name")
    real = Path(os.path.realpath(arg))
    if real.is_dir():
        raise OutputError(f"{arg}: is a directory, expected a file name")
    if real.exists():
        mode = os.stat(real).st_mode
        if stat.S_ISFIFO(mode) or stat.S_ISCHR(mode):
            if not os.access(real, os.W_OK):
                raise OutputError(f"{arg}: cannot be written (permission denied)")
            return FileTarget(arg, real, "special")
        if not stat.S_ISREG(mode):
            raise OutputError(f"{arg}: not a regular file, FIFO or character device")
        try:
            with open(real, "ab"):
                pass
        except OSError as exc:
            raise OutputError(f"{arg}: cannot be written: {exc.strerror}") from None
        _probe_folder(real.parent, arg)
        return FileTarget(arg, real, "regular")
    if not real.parent.exists():
        raise OutputError(f"{arg}: directory {real.parent} does not exist")
    if not real.parent.is_dir():
        raise OutputError(f"{arg}: {real.parent} is not a directory")
    _probe_folder(real.parent, arg)
    return FileTarget(arg, real, "new")


def dir_target(arg: str) -> DirTarget:
    """Check an output folder name before any work: it is an existing folder
    that can be written, or a new folder inside one that can."""
    if not arg:
        raise OutputError("an output folder name is empty")
    real = Path(os.path.realpath(arg))
    if real.exists():
        if not real.is_dir():
            raise OutputError(f"{arg}: exists and is not a directory")
        _probe_folder(real, arg)
        _probe_folder(real.parent, arg)  # the staging folder goes beside it
    else:
        if not real.parent.is_dir():
            raise OutputError(f"{arg}: directory {real.parent} does not exist")
        _probe_folder(real.parent, arg)
    return DirTarget(arg, real)


def _finish(tmp: Path, target: Path, existed: bool) -> None:
    """Give tmp the mode the file should have, then rename it over target."""
    mode = stat.S_IMODE(os.stat(target).st_mode) if existed else 0o666 & ~umask()
    os.chmod(tmp, mode)
    os.replace(tmp, target)


def write_bytes_with(target: FileTarget, write) -> None:
    """Produce a file with ``write(path)`` and put it at target, whole or not at
    all; an OSError on the way is an OutputError naming the target."""
    if target.kind == "stdout":
        raise OutputError(f"{target.arg}: standard output is only for text")
    with _writing(target.arg):
        if target.kind == "special":
            with tempfile.TemporaryDirectory() as tmpdir:
                tmp = Path(tmpdir) / "out"
                write(tmp)
                with open(target.path, "ab") as out, open(tmp, "rb") as src:
                    shutil.copyfileobj(src, out)
            return
        fd, name = tempfile.mkstemp(prefix="." + target.path.name + ".", suffix=target.path.suffix,
                                    dir=target.path.parent)
        os.close(fd)
        tmp = Path(name)
        try:
            write(tmp)
            _finish(tmp, target.path, target.kind == "regular" and target.path.exists())
        except BaseException:
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
            raise


def write_text(target, text: str) -> None:
    """Write text to a FileTarget (or a plain path inside a staging folder);
    an OSError is an OutputError naming the target."""
    if isinstance(target, (str, Path)):
        with _writing(str(target)):
            Path(target).write_text(text, encoding="utf-8", newline="")  # inside a staging folder
        return
    if target.kind == "stdout":
        with _writing("standard output" if target.arg == "-" else target.arg):
            sys.stdout.write(text)
            sys.stdout.flush()
        return
    if target.kind == "special":
        with _writing(target.arg), open(target.path, "a", encoding="utf-8", newline="") as f:
            f.write(text)
        return
    write_bytes_with(target, lambda path: path.write_text(text, encoding="utf-8", newline=""))


@contextlib.contextmanager
def staged_dir(target: DirTarget):
    """Yield an empty staging folder; on success move its files into the
    target folder, drop what an earlier run left there, and record the new
    files in the folder's manifest.  An OSError while the stage is filled or
    moved in is an OutputError naming the folder."""
    real = target.path
    with _writing(target.arg):
        stage = Path(tempfile.mkdtemp(prefix="." + real.name + ".", dir=real.parent))
    try:
        with _writing(target.arg):
            yield stage
        with _writing(target.arg):
            _move_in(stage, real)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _move_in(stage: Path, real: Path) -> None:
    real.mkdir(mode=0o777, exist_ok=True)  # the umask applies
    old = set()
    manifest = real / MANIFEST
    if manifest.is_file():
        old = {n for n in manifest.read_text(encoding="utf-8").splitlines() if n and "/" not in n}
    new = sorted(f.name for f in stage.iterdir())
    mask = umask()
    for name in new:
        os.chmod(stage / name, 0o666 & ~mask)
        os.replace(stage / name, real / name)
    for name in sorted(old - set(new)):
        with contextlib.suppress(FileNotFoundError, IsADirectoryError):
            (real / name).unlink()
    tmp = stage / MANIFEST
    tmp.write_text("".join(n + "\n" for n in new), encoding="utf-8")
    os.chmod(tmp, 0o666 & ~mask)
    os.replace(tmp, manifest)
