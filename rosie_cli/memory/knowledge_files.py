"""Knowledge files on disk: read only regular files, with a size cap; save safely.

Reading stats the path before opening it, so a FIFO, a device or a folder is refused without
blocking, and reads at most :data:`MAX_BYTES` (the largest knowledge the transcripts make is
about 70 kB). Saving follows a symbolic link to its target and writes that, keeps the target's
mode (a new file gets the mode the umask gives, as an editor's would), never creates folders,
refuses a read-only file, and is atomic: a temporary file ``.NAME.rosie-tmp-PID`` next to the
target, written, fsynced and renamed over it. A save removes temporary files earlier saves
left when they were killed: those whose process is gone, or older than
:data:`STALE_AFTER_S` (a save takes milliseconds, and a pid can be reused), and never
leaves its own behind on an error.
"""

from __future__ import annotations

import errno
import os
import re
import stat
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from rosie_cli.errors import KnowledgeFileError

#: The largest knowledge file read or written (4 MiB; ~60 times the largest real one)
MAX_BYTES = 4 * 1024 * 1024
#: ``.NAME.rosie-tmp-PID``: the temporary file of a save by process PID
TEMP_MARK = ".rosie-tmp-"
#: A temporary file older than this is stale even if its pid is alive (reused)
STALE_AFTER_S = 600.0
#: Saves in one process take turns, so a temporary file with our own pid is never in use
_SAVING = threading.Lock()


@dataclass(frozen=True)
class SaveTarget:
    """The regular file a save replaces or creates (symbolic links followed)."""

    path: Path
    #: permission bits of the file there now; None for a new file
    mode: int | None


def read_bounded(path: Path) -> str:
    """The text of a regular file of at most MAX_BYTES; KnowledgeFileError otherwise."""
    info = _stat(path, "cannot read the knowledge file")
    if info is None:
        raise KnowledgeFileError("no such knowledge file", path=str(path))
    _require_regular(info, path)
    _require_size(info.st_size, path)
    try:
        handle = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)
    except OSError as error:
        raise _os_problem("cannot read the knowledge file", error, path) from None
    try:
        _require_regular(os.fstat(handle), path)  # it may have been swapped since the stat
        data = _read_at_most(handle, MAX_BYTES + 1)
    except OSError as error:
        raise _os_problem("cannot read the knowledge file", error, path) from None
    finally:
        os.close(handle)
    _require_size(len(data), path)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise KnowledgeFileError(f"not UTF-8 text (byte {error.start})", path=str(path)) \
            from None


def _read_at_most(handle: int, limit: int) -> bytes:
    chunks: list[bytes] = []
    size = 0
    while size < limit:
        chunk = os.read(handle, min(1 << 20, limit - size))
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
    return b"".join(chunks)


def save_target(path: Path) -> SaveTarget:
    """Where a save to ``path`` writes, checked now: KnowledgeFileError if it cannot."""
    info = _stat(path, "cannot save the knowledge file")
    real = Path(os.path.realpath(path))
    if info is not None:
        _require_regular(info, path)
        if not info.st_mode & 0o222 or not os.access(real, os.W_OK):
            raise KnowledgeFileError("the knowledge file is read-only; nothing was saved "
                                     "(make it writable, or give another file)", path=str(path))
    _require_folder(real.parent, path)
    return SaveTarget(real, stat.S_IMODE(info.st_mode) if info is not None else None)


def write_atomically(path: Path, text: str) -> Path:
    """Replace the file at ``path`` (its symlink's target) by ``text``; readers see the old
    file or the new one, never half of one. Returns the file written."""
    data = text.encode("utf-8")
    if len(data) > MAX_BYTES:
        raise KnowledgeFileError(f"the knowledge is too large to save ({len(data)} bytes; "
                                 f"the limit is {MAX_BYTES})", path=str(path))
    with _SAVING:
        target = save_target(path)
        temp = temp_path(target.path, os.getpid())
        try:
            remove_stale(target.path)
            _write_temp(temp, data, target.mode)
            os.replace(temp, target.path)
        except OSError as error:
            raise _os_problem("cannot save the knowledge file", error, path) from None
        finally:
            temp.unlink(missing_ok=True)
    return target.path


def _write_temp(temp: Path, data: bytes, mode: int | None) -> None:
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW
    handle = os.open(temp, flags, 0o666 if mode is None else mode)
    try:
        if mode is not None:
            os.fchmod(handle, mode)  # exactly the old file's mode, whatever the umask
        view = memoryview(data)
        while view:
            view = view[os.write(handle, view):]
        os.fsync(handle)
    finally:
        os.close(handle)


def temp_path(target: Path, pid: int) -> Path:
    return target.parent / f".{target.name}{TEMP_MARK}{pid}"


#: The temporary files of saves before rosie_cli named them (tempfile.mkstemp's)
_OLD_TEMP = re.compile(r"\.(?P<name>.+)\.[a-z0-9_]{8}\.tmp")


def remove_stale(target: Path) -> list[Path]:
    """Remove the temporary files killed saves to ``target`` left; the ones removed. Ours
    (``.NAME.rosie-tmp-PID``) go when their process is gone; those of older versions, and
    any whose pid was reused, once they are older than STALE_AFTER_S."""
    prefix = f".{target.name}{TEMP_MARK}"
    removed = []
    with os.scandir(target.parent) as entries:
        for entry in entries:
            if entry.name.startswith(prefix):
                pid = entry.name[len(prefix):]
                gone = not pid.isascii() or not pid.isdigit() or not _in_use(int(pid))
            else:
                old = _OLD_TEMP.fullmatch(entry.name)
                if old is None or old["name"] != target.name:
                    continue
                gone = False
            if gone or _age_s(entry) > STALE_AFTER_S:
                Path(entry.path).unlink(missing_ok=True)
                removed.append(Path(entry.path))
    return removed


def _age_s(entry: os.DirEntry[str]) -> float:
    try:
        return time.time() - entry.stat(follow_symlinks=False).st_mtime
    except FileNotFoundError:
        return 0.0


def _in_use(pid: int) -> bool:
    """Whether a save by process ``pid`` may be writing now (ours never is: _SAVING)."""
    if pid <= 0 or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


# ---- checks ---------------------------------------------------------------------------
def _stat(path: Path, doing: str) -> os.stat_result | None:
    """The file's status (following links); None if nothing is there (or a link dangles)."""
    try:
        return os.stat(path)
    except FileNotFoundError:
        return None
    except OSError as error:
        raise _os_problem(doing, error, path) from None


def _require_regular(info: os.stat_result, path: Path) -> None:
    if stat.S_ISREG(info.st_mode):
        return
    kinds = [(stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
             (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
             (stat.S_ISSOCK, "a socket")]
    kind = next((name for test, name in kinds if test(info.st_mode)), "not a file")
    raise KnowledgeFileError(f"not a regular file but {kind}; a knowledge file is a "
                             "regular file", path=str(path))


def _require_size(size: int, path: Path) -> None:
    if size > MAX_BYTES:
        raise KnowledgeFileError(f"too large for a knowledge file (over {MAX_BYTES} bytes)",
                                 path=str(path))


def _require_folder(folder: Path, path: Path) -> None:
    try:
        info = os.stat(folder)
    except FileNotFoundError:
        raise KnowledgeFileError(f"the folder {folder} does not exist (rosie_cli does not "
                                 "create folders)", path=str(path)) from None
    except OSError as error:
        raise _os_problem(f"cannot use the folder {folder}", error, path) from None
    if not stat.S_ISDIR(info.st_mode):
        raise KnowledgeFileError(f"{folder} is not a folder", path=str(path))
    if not os.access(folder, os.W_OK | os.X_OK):
        raise KnowledgeFileError(f"cannot write in the folder {folder} (permission denied)",
                                 path=str(path))


def _os_problem(doing: str, error: OSError, path: Path) -> KnowledgeFileError:
    if error.errno == errno.ELOOP:
        reason = "the symbolic links loop"
    else:
        reason = error.strerror or str(error)
    return KnowledgeFileError(f"{doing}: {reason}", path=str(path))
