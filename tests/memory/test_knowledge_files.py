"""Knowledge files on disk: only regular files are read, with a size cap and without blocking;
a save writes through a symlink, keeps the mode, creates no folders, refuses a read-only file,
and leaves no temporary files (removing those killed saves left).

Each test is a defect measured in issue 9 (reading a FIFO blocked forever, /dev/zero was read
without limit, saves set mode 0600, replaced symlinks and read-only files, created a dangling
link's folder, and left orphan temporary files).
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from rosie_cli.errors import KnowledgeFileError
from rosie_cli.memory.knowledge_files import MAX_BYTES, STALE_AFTER_S, temp_path
from rosie_cli.memory.persistence import Knowledge, load_knowledge, save_knowledge

EMPTY = Knowledge()


def saved(path: Path, knowledge: Knowledge = EMPTY) -> Path:
    save_knowledge(knowledge, path)
    return path


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if "tmp" in p.name)


# ---- reading --------------------------------------------------------------------------
def test_a_symlink_loop_is_a_clear_error_on_reading(tmp_path: Path) -> None:
    loop = tmp_path / "k.json"
    loop.symlink_to(tmp_path / "other.json")
    (tmp_path / "other.json").symlink_to(loop)
    with pytest.raises(KnowledgeFileError, match="the symbolic links loop"):
        load_knowledge(loop)


def test_a_device_is_refused_without_reading_it(tmp_path: Path) -> None:
    link = tmp_path / "k.json"
    link.symlink_to("/dev/zero")
    began = time.perf_counter()
    with pytest.raises(KnowledgeFileError, match="not a regular file but a character device"):
        load_knowledge(link)
    assert time.perf_counter() - began < 1.0


def test_a_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "k.json"
    os.mkfifo(fifo)
    outcome: list[BaseException | None] = []

    def read() -> None:
        try:
            load_knowledge(fifo)
            outcome.append(None)
        except KnowledgeFileError as error:
            outcome.append(error)
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    reader.join(timeout=5)
    if reader.is_alive():  # blocked in open(): let it go, then fail
        with open(fifo, "w", encoding="utf-8"):
            pass
        reader.join(timeout=5)
    assert outcome and isinstance(outcome[0], KnowledgeFileError), "reading a FIFO blocked"
    assert "a FIFO" in outcome[0].message


def test_a_folder_is_refused(tmp_path: Path) -> None:
    with pytest.raises(KnowledgeFileError, match="not a regular file but a folder"):
        load_knowledge(tmp_path)


def test_a_file_over_the_size_limit_is_refused(tmp_path: Path) -> None:
    big = tmp_path / "k.json"
    with open(big, "wb") as out:
        out.truncate(MAX_BYTES + 1)  # sparse: no time spent writing it
    with pytest.raises(KnowledgeFileError, match="too large for a knowledge file"):
        load_knowledge(big)


def test_not_utf8_is_a_clear_error(tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    path.write_bytes(b'{"format": "\xff"}')
    with pytest.raises(KnowledgeFileError, match="not UTF-8"):
        load_knowledge(path)


# ---- saving ---------------------------------------------------------------------------
@pytest.mark.parametrize("mode", [0o644, 0o640, 0o664, 0o600])
def test_a_save_keeps_the_files_mode(tmp_path: Path, mode: int) -> None:
    path = saved(tmp_path / "k.json")
    path.chmod(mode)
    saved(path)
    assert stat.S_IMODE(path.stat().st_mode) == mode


def test_a_new_file_gets_the_umasks_mode(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        path = saved(tmp_path / "k.json")
    finally:
        os.umask(old)
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


def test_a_save_writes_through_a_symlink(tmp_path: Path) -> None:
    (tmp_path / "real").mkdir()
    target = saved(tmp_path / "real" / "k.json")
    target.chmod(0o640)
    link = tmp_path / "k.json"
    link.symlink_to(Path("real") / "k.json")
    knowledge = Knowledge(agent="strict")
    save_knowledge(knowledge, link)
    assert link.is_symlink() and os.readlink(link) == str(Path("real") / "k.json")
    assert target.read_text(encoding="utf-8") == knowledge.to_json()
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    assert leftovers(tmp_path) == [] and leftovers(tmp_path / "real") == []


def test_a_dangling_link_into_an_existing_folder_creates_its_target(tmp_path: Path) -> None:
    link = tmp_path / "k.json"
    link.symlink_to(tmp_path / "target.json")
    saved(link)
    assert link.is_symlink() and (tmp_path / "target.json").is_file()


def test_a_dangling_links_missing_folder_is_not_created(tmp_path: Path) -> None:
    link = tmp_path / "k.json"
    link.symlink_to(tmp_path / "nowhere" / "k.json")
    with pytest.raises(KnowledgeFileError, match=r"the folder .*nowhere does not exist"):
        saved(link)
    assert not (tmp_path / "nowhere").exists()


def test_a_missing_folder_is_not_created(tmp_path: Path) -> None:
    with pytest.raises(KnowledgeFileError, match="does not create folders"):
        saved(tmp_path / "a" / "b" / "k.json")
    assert not (tmp_path / "a").exists()


def test_a_read_only_file_is_refused_and_kept(tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    path.write_text("what was there", encoding="utf-8")
    path.chmod(0o444)
    with pytest.raises(KnowledgeFileError, match="read-only; nothing was saved"):
        saved(path)
    assert path.read_text(encoding="utf-8") == "what was there"
    assert stat.S_IMODE(path.stat().st_mode) == 0o444
    assert leftovers(tmp_path) == []


def test_a_symlink_loop_is_a_clear_error_on_saving(tmp_path: Path) -> None:
    loop = tmp_path / "k.json"
    loop.symlink_to(loop)
    with pytest.raises(KnowledgeFileError, match="the symbolic links loop"):
        saved(loop)


def test_a_failed_write_leaves_no_temporary_file(tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    path = saved(tmp_path / "k.json")
    before = path.read_text(encoding="utf-8")

    def disk_error(handle: int) -> None:
        raise OSError(5, "Input/output error")
    monkeypatch.setattr(os, "fsync", disk_error)  # the disk failing, not one of our layers
    with pytest.raises(KnowledgeFileError, match="Input/output error"):
        saved(path, Knowledge(agent="strict"))
    assert path.read_text(encoding="utf-8") == before
    assert leftovers(tmp_path) == []


def _dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_a_save_removes_the_temporary_files_killed_saves_left(tmp_path: Path) -> None:
    path = saved(tmp_path / "k.json")
    dead = temp_path(path, _dead_pid())
    legacy = tmp_path / ".k.json.ab3_x9zq.tmp"  # tempfile.mkstemp's, from older versions
    other = tmp_path / ".other.json.rosie-tmp-1"  # another file's: not ours to remove
    for orphan in (dead, legacy, other):
        orphan.write_text("half a file", encoding="utf-8")
    old = time.time() - STALE_AFTER_S - 60
    os.utime(legacy, (old, old))
    saved(path)
    assert leftovers(tmp_path) == [other.name]


def test_a_temporary_file_of_a_running_save_is_left_alone(tmp_path: Path) -> None:
    path = saved(tmp_path / "k.json")
    with subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)"]) as running:
        try:
            busy = temp_path(path, running.pid)
            busy.write_text("being written", encoding="utf-8")
            saved(path)
            assert busy.exists()
            old = time.time() - STALE_AFTER_S - 60  # a pid alive that long was reused
            os.utime(busy, (old, old))
            saved(path)
            assert not busy.exists()
        finally:
            running.kill()
