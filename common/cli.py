"""Shared pieces of the command-line tools: one-line errors, JSON output, atomic writes,
PNG figures, progress bars."""

from __future__ import annotations

import argparse
import io
import json
import os
import sys
import tempfile
from pathlib import Path
from typing import NoReturn

from tqdm import tqdm

EXIT_BAD_INPUT = 2


class OneLineParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose usage errors are one line on stderr and exit code 2."""

    def error(self, message: str) -> NoReturn:
        fail(f"{self.prog}: {message} (see {self.prog} --help)")


def fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    """Print one line to stderr and exit with ``code``."""
    print(f"error: {message}" if not message.startswith("error") else message, file=sys.stderr)
    raise SystemExit(code)


def prepare_outputs(*, files=(), folders=()) -> None:
    """Create the parent folders of ``files`` and the ``folders`` (None entries skipped) and
    check that a file can be created in each, or fail with one line (exit code 2): before long
    work, so that its results are not lost at the end."""
    targets = [Path(p).parent for p in files if p is not None]
    targets += [Path(p) for p in folders if p is not None]
    try:
        for folder in targets:
            folder.mkdir(parents=True, exist_ok=True)
            fd, probe = tempfile.mkstemp(dir=folder, prefix=".write-check.", suffix=".tmp")
            os.close(fd)
            os.unlink(probe)
    except OSError as e:
        where = f" {e.filename}" if e.filename else ""
        fail(f"cannot write outputs{where}: {e.strerror or e}")


def bounded_int(minimum: int, maximum: int | None = None):
    """An argparse ``type`` for an integer in ``[minimum, maximum]`` (no upper bound if None);
    a bad value is a one-line usage error naming the bound."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
        if value < minimum or (maximum is not None and value > maximum):
            bound = f">= {minimum}" if maximum is None else f"in [{minimum}, {maximum}]"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {value}")
        return value

    return parse


def write_figure_png(
    figure,
    path: str | os.PathLike[str],
    *,
    dpi: int = 100,
    bbox_inches: str | None = None,
    tight_layout: bool = True,
) -> Path:
    """Write a matplotlib ``figure`` as a PNG, atomically; ``tight_layout`` first (leave it
    off for a figure with its own layout engine)."""
    if tight_layout:
        figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, bbox_inches=bbox_inches)
    return atomic_write_bytes(path, buffer.getvalue())


def simulated_time_bar(total_s: float, description: str) -> tqdm:
    """A progress bar over simulated time (s); update it with ``bar.update(t - bar.n)``."""
    return tqdm(total=total_s, desc=description, unit="sim s", disable=None, leave=False,
                bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s [{elapsed}]")  # fmt: skip


def print_json(data: object) -> None:
    """Print ``data`` as indented JSON on stdout."""
    print(json.dumps(data, indent=2, sort_keys=False))


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` so that readers never see a partial file.

    The bytes go to a temporary file beside the target (its folder is created if missing),
    are flushed to disk, and replace the target in one rename. The file gets the usual
    permissions (0666 less the umask), not the temporary file's 0600.

    Raises:
        OSError: the folder cannot be created or written.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically (see :func:`atomic_write_bytes`)."""
    return atomic_write_bytes(path, text.encode("utf-8"))
