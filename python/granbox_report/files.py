"""One bounded reader for every file the report reads: a regular file (a symlink to one is
followed) of at most a given size, read in bounded pieces. Anything else (a FIFO, a device, a
socket, a directory, a file larger than its limit) is refused with a BoundedReadError that
names the file and what it is, before a byte is read: a report never hangs on a FIFO nor
reads /dev/zero or a 30 GiB summary.json into memory. ``read_csv_columns`` reads a granbox
CSV file through it. Standard library only; imports nothing of the package, so that every
module of it can build on it."""

from __future__ import annotations

import csv
import io
import math
import os
import stat
from pathlib import Path

MiB = 1 << 20
GiB = 1 << 30

# summary.json, logs/<case>.json and other JSON: granbox writes a few kB; parsed whole in memory.
JSON_LIMIT = 64 * MiB
# sweep.json: one entry of a few hundred bytes per case; thousands of cases are a few MB.
SWEEP_JSON_LIMIT = 64 * MiB
# scene.toml: a resolved scene is a few kB of keys.
SCENE_LIMIT = 8 * MiB
# A CSV time series (intruders.csv, ...): long runs write many rows; streamed, never whole.
CSV_LIMIT = 2 * GiB
# One line of a CSV file: thousands of numeric columns fit; a file without newlines does not.
CSV_LINE_LIMIT = 16 * MiB
# A PNG movie frame: a 4K RGBA frame is 33 MB uncompressed.
FRAME_LIMIT = 64 * MiB
# The pieces a file is read in.
CHUNK = MiB

_KINDS = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISDIR, "a directory"), (stat.S_ISLNK, "a symbolic link"))


class BoundedReadError(ValueError):
    """A file the report refuses to read: not a regular file, or larger than its limit.
    ``str(e)`` is "PATH is a FIFO, not a regular file"; ``e.reason`` is the part after the
    path ("is a FIFO, not a regular file"), for messages that name the file themselves."""

    def __init__(self, path: str | os.PathLike, reason: str):
        self.path = Path(path)
        self.reason = reason
        super().__init__(f"{self.path} {reason}")


def human_size(size: int) -> str:
    """A size in bytes as people read it: "812 bytes", "64 MiB", "30 GiB", "1.5 KiB"."""
    if size < 1024:
        return f"{size} byte" + ("" if size == 1 else "s")
    value = float(size)
    for unit in ("KiB", "MiB", "GiB", "TiB", "PiB"):
        value /= 1024
        if value < 1024 or unit == "PiB":
            return f"{value:.0f} {unit}" if value >= 100 else f"{value:.3g} {unit}"
    raise AssertionError("unreachable")


def _sizes(size: int, limit: int) -> tuple[str, str]:
    """The two sizes in human units, in bytes where the human units would read the same."""
    a, b = human_size(size), human_size(limit)
    return (a, b) if a != b else (f"{size} bytes", f"{limit} bytes ({b})")


def _kind(mode: int) -> str:
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def refusal(st: os.stat_result, limit: int, what: str) -> str:
    """Why a file of this stat cannot be read as `what` (e.g. "a summary.json") of at most
    `limit` bytes ("is a FIFO, not a regular file", "is 30 GiB where a summary.json is at
    most 64 MiB"), or "" where it can."""
    if not stat.S_ISREG(st.st_mode):
        kind = _kind(st.st_mode)
        return (f"is {kind}, not a regular file" if kind != "not a regular file"
                else "is not a regular file")
    if st.st_size > limit:
        size, most = _sizes(st.st_size, limit)
        return f"is {size} where {what} is at most {most}"
    return ""


def check_path(path: str | os.PathLike, limit: int, what: str) -> str:
    """refusal() of the file at path (a symlink followed), without opening it; "" where it is
    absent (the reader says so when it opens it)."""
    try:
        st = os.stat(path)
    except OSError:
        return ""
    return refusal(st, limit, what)


def _grew(limit: int, what: str) -> str:
    return f"grew past {human_size(limit)} while read, where {what} is at most {human_size(limit)}"


def _open_checked(path: str | os.PathLike, limit: int, what: str) -> int:
    """A read-only descriptor of a regular file of at most `limit` bytes at path (a symlink
    followed); BoundedReadError otherwise, OSError (FileNotFoundError, PermissionError) where
    it cannot be opened. The file is stat'ed before it is opened, so that no device is ever
    opened (some act on open), and the descriptor after, so that what is read is what was
    checked. O_NONBLOCK: a FIFO that appears between the two does not block the open."""
    reason = refusal(os.stat(path), limit, what)
    if reason:
        raise BoundedReadError(path, reason)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC | os.O_NOCTTY)
    except OSError:
        # A socket cannot be opened at all (ENXIO): say what it is where it is not a file.
        reason = check_path(path, limit, what)
        if reason:
            raise BoundedReadError(path, reason) from None
        raise
    try:
        reason = refusal(os.fstat(fd), limit, what)
        if reason:
            raise BoundedReadError(path, reason)
    except BaseException:
        os.close(fd)
        raise
    return fd


def read_bytes_bounded(path: str | os.PathLike, limit: int, what: str) -> bytes:
    """The bytes of a regular file of at most `limit` bytes (`what` names it in a refusal: "a
    summary.json"), read in pieces of CHUNK; never more than limit + 1 bytes, even from a file
    that grows while read (BoundedReadError then). BoundedReadError where the file is not a
    regular file or is larger; OSError where it cannot be opened (FileNotFoundError, ...)."""
    fd = _open_checked(path, limit, what)
    try:
        pieces: list[bytes] = []
        total = 0
        while True:
            piece = os.read(fd, min(CHUNK, limit + 1 - total))
            if not piece:
                return b"".join(pieces)
            pieces.append(piece)
            total += len(piece)
            if total > limit:
                raise BoundedReadError(path, _grew(limit, what))
    finally:
        os.close(fd)


def read_text_bounded(path: str | os.PathLike, limit: int, what: str,
                      encoding: str = "utf-8") -> str:
    """read_bytes_bounded decoded as Path.read_text reads a file: UTF-8 (UnicodeDecodeError
    where it is not), universal newlines ("\\r\\n" and "\\r" read as "\\n")."""
    text = read_bytes_bounded(path, limit, what).decode(encoding)
    return text.replace("\r\n", "\n").replace("\r", "\n") if "\r" in text else text


class _BoundedRaw(io.RawIOBase):
    """The descriptor of a checked file, read in pieces of at most CHUNK; BoundedReadError
    once more than `limit` bytes came (the file grew while read)."""

    def __init__(self, fd: int, path: str | os.PathLike, limit: int, what: str):
        super().__init__()
        self._fd, self._path, self._limit, self._what = fd, path, limit, what
        self._count = 0

    def readable(self) -> bool:
        return True

    def fileno(self) -> int:
        return self._fd

    def readinto(self, buffer) -> int:
        room = self._limit + 1 - self._count
        piece = os.read(self._fd, max(1, min(len(buffer), CHUNK, room)))
        buffer[:len(piece)] = piece
        self._count += len(piece)
        if self._count > self._limit:
            raise BoundedReadError(self._path, _grew(self._limit, self._what))
        return len(piece)

    def close(self) -> None:
        if not self.closed:
            try:
                os.close(self._fd)
            finally:
                super().close()


def open_bounded(path: str | os.PathLike, limit: int, what: str, encoding: str = "utf-8",
                 newline: str | None = None) -> io.TextIOWrapper:
    """A regular file of at most `limit` bytes open for reading as text, to stream (a CSV
    line by line): refused as read_bytes_bounded refuses it, and BoundedReadError while read
    once more than `limit` bytes came. Use it in a with statement."""
    fd = _open_checked(path, limit, what)
    try:
        raw = _BoundedRaw(fd, path, limit, what)
    except BaseException:
        os.close(fd)
        raise
    return io.TextIOWrapper(io.BufferedReader(raw, buffer_size=CHUNK), encoding=encoding,
                            newline=newline)


def bounded_lines(f: io.TextIOBase, path: str | os.PathLike, limit: int = CSV_LINE_LIMIT,
                  what: str = "a CSV file"):
    """The lines of an open text file, each of at most `limit` characters (its newline
    included); BoundedReadError at a longer one (a file without newlines is not read whole)."""
    while True:
        line = f.readline(limit + 1)
        if not line:
            return
        if len(line) > limit:
            raise BoundedReadError(path, f"has a line longer than {human_size(limit)}, where "
                                         f"{what} has lines of at most {human_size(limit)}")
        yield line


def read_csv_columns(path: str | os.PathLike) -> dict[str, list[float]]:
    """The columns of a granbox CSV file (numbers only; a cell that is not one is NaN), name
    -> values; {} where the file is absent. A row cut short (an interrupted run) is left out.
    Read line by line (open_bounded): a BoundedReadError (a ValueError) where it is not a
    regular file, is larger than CSV_LIMIT or has a line longer than CSV_LINE_LIMIT."""
    path = Path(path)
    if not path.exists():
        return {}
    with open_bounded(path, CSV_LIMIT, "a CSV file", newline="") as f:
        reader = csv.reader(bounded_lines(f, path))
        header = next(reader, [])
        columns: dict[str, list[float]] = {name: [] for name in header}
        for row in reader:
            if len(row) != len(header):
                continue  # a row cut short by an interrupted run
            for name, value in zip(header, row):
                try:
                    columns[name].append(float(value))
                except ValueError:
                    columns[name].append(math.nan)
    return columns
