"""Writing outputs so that a failure never leaves a half-written file: each
file goes to a temporary name beside its target and is renamed into place;
a folder of outputs is filled in a staging folder and moved in at the end."""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from pathlib import Path


class OutputError(ValueError):
    pass


def check_file_target(path: str) -> Path:
    p = Path(path)
    if p.is_dir():
        raise OutputError(f"{path}: is a directory, expected a file name")
    if not p.parent.exists():
        raise OutputError(f"{path}: directory {p.parent} does not exist")
    return p


def check_dir_target(path: str) -> Path:
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise OutputError(f"{path}: exists and is not a directory")
    if not p.parent.exists():
        raise OutputError(f"{path}: directory {p.parent} does not exist")
    return p


def write_text(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix="." + path.name + ".", dir=path.parent or ".")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def staged_dir(target: Path):
    """Yield an empty staging folder; on success move its files into target."""
    stage = Path(tempfile.mkdtemp(prefix="." + target.name + ".", dir=target.parent))
    try:
        yield stage
        target.mkdir(exist_ok=True)
        for f in sorted(stage.iterdir()):
            os.replace(f, target / f.name)
    finally:
        shutil.rmtree(stage, ignore_errors=True)
