"""Writing output files without touching anything of the user's.

One rule for every file any command writes:

* **Never overwrite** an existing file without ``force``. A dangling symlink counts as
  existing (writing through it would create its target somewhere else).
* **Never follow a symlink.** A symlink in the place of an output, or a symlinked
  folder *below* the folder the user named, is refused even with ``force``: following
  it would write outside the folder named, and replacing it would destroy a link the
  user made. The folder the user named may itself be a link; that is their choice.
* **Never the input.** With ``force``, an output that is the same file (same inode) as
  one of the command's inputs is still refused.
* **Write, then rename.** The content goes to a temporary file in the same folder and
  is renamed onto the target, so a full disk or an interrupt never leaves half a file
  where the user's (or a previous run's) file was. Without ``force`` the rename is a
  hard link, which fails rather than replace a file that appeared meanwhile.
* **Only regular files are replaced.** A device, a pipe or a socket in the place of an
  output is refused even with ``force`` (``-o /dev/full --force`` must not replace the
  device node).
* **One-line errors.** Every OS error becomes an :class:`OutputError` naming the path
  and the reason (``cli`` prints it and exits 1).

A written file gets the permissions a plain ``open(..., "w")`` would give it (0666 less
the umask), or those of the file it replaces: the temporary file's private 0600 is not
kept.

A command that writes several files checks all of them first (:meth:`OutputFolder.check`),
so that a refusal leaves nothing half-written.
"""

from __future__ import annotations

import csv
import errno
import io
import os
import stat
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable


MAX_LISTED = 4  # refusals listed by OutputFolder.check; the rest are counted


class OutputError(Exception):
    """An output file that may not or cannot be written; the message names it and why."""


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)


def ensure_folder(folder: str | Path) -> Path:
    """Create ``folder`` (and its parents) if needed; an error names the folder."""
    path = Path(folder)
    check_folder(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{path}: cannot create the folder ({_reason(exc)})") from None
    return path


def check_folder(path: Path) -> None:
    """Refuse ``path`` as an output folder if something that is no folder is in its place."""
    if path.is_symlink() and not path.exists():
        raise OutputError(f"{path}: is a dangling symbolic link, not a folder")
    if path.exists() and not path.is_dir():
        raise OutputError(f"{path}: exists and is not a folder")
    for parent in path.parents:  # `-o file.txt/out`: a file where a folder would have to be
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"{path}: {parent} is not a folder")
            break


def check_target(path: str | Path, *, force: bool = False, inputs: Iterable[str | Path] = ()) -> Path:
    """Refuse ``path`` as an output unless it may be written (see the module doc)."""
    target = Path(path)
    if target.is_symlink():
        raise OutputError(f"{target}: is a symbolic link; not writing through it or replacing it "
                          f"(remove the link or choose another name)")
    if target.is_dir():
        raise OutputError(f"{target}: is a folder, not a file")
    check_folder(target.parent)
    if target.exists():
        if not target.is_file():
            raise OutputError(f"{target}: is not a regular file (a device, pipe or socket); not replacing it")
        for source in inputs:
            if _same_file(target, Path(source)):
                raise OutputError(f"{target}: is the input file {source}; choose another output")
        if not force:
            raise OutputError(f"{target}: exists; not overwriting it (give --force to replace it)")
    return target


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def write_bytes(path: str | Path, data: bytes, *, force: bool = False,
                inputs: Iterable[str | Path] = ()) -> Path:
    """Write ``data`` to ``path`` under the rule of this module; returns the path."""
    target = check_target(path, force=force, inputs=inputs)
    _atomic_write(target, lambda handle: handle.write(data), force=force)
    return target


def write_text(path: str | Path, text: str, *, force: bool = False,
               inputs: Iterable[str | Path] = ()) -> Path:
    """Write ``text`` (UTF-8) to ``path`` under the rule of this module; returns the path."""
    return write_bytes(path, text.encode("utf-8"), force=force, inputs=inputs)


def save_figure(figure: Any, path: str | Path, *, force: bool = False, **savefig: Any) -> Path:
    """``figure.savefig`` under the rule of this module (the format from the file suffix)."""
    target = check_target(path, force=force)
    fmt = target.suffix.lstrip(".").lower() or None
    _atomic_write(target, lambda handle: figure.savefig(handle, format=fmt, **savefig), force=force)
    return target


def csv_text(rows: Iterable[Iterable[Any]]) -> str:
    """``rows`` as CSV text (the csv module's dialect), for :func:`write_text`."""
    text = io.StringIO(newline="")
    csv.writer(text).writerows(rows)
    return text.getvalue()


def write_with(path: str | Path, produce: Callable[[Path], None], *, force: bool = False,
               inputs: Iterable[str | Path] = ()) -> Path:
    """For writers that want a file name, not a handle (an animation writer): ``produce``
    writes a temporary file in the same folder (same suffix), which is then renamed."""
    target = check_target(path, force=force, inputs=inputs)

    def fill(handle, temporary: str) -> None:
        handle.close()
        produce(Path(temporary))
        with open(temporary, "rb") as written:
            os.fsync(written.fileno())

    _atomic_write(target, fill, force=force, by_name=True)
    return target


def _atomic_write(target: Path, fill, *, force: bool, by_name: bool = False) -> None:
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise OutputError(f"{target}: the folder {folder} does not exist")
    try:
        fd, temporary = tempfile.mkstemp(dir=folder, prefix=f".{target.name}.", suffix=".part" + target.suffix)
    except OSError as exc:
        raise OutputError(f"{target}: cannot write ({_reason(exc)})") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            if by_name:
                fill(handle, temporary)
            else:
                fill(handle)
                handle.flush()
                os.fsync(handle.fileno())
        os.chmod(temporary, _mode_for(target))
        _publish(temporary, target, force=force)
    except OSError as exc:
        raise OutputError(f"{target}: cannot write ({_reason(exc)})") from None
    finally:
        if os.path.lexists(temporary):
            os.unlink(temporary)


def _mode_for(target: Path) -> int:
    """The replaced file's permissions, else those ``open(..., "w")`` would give."""
    try:
        return stat.S_IMODE(os.stat(target).st_mode)
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def _publish(temporary: str, target: Path, *, force: bool) -> None:
    """Move the finished temporary file onto ``target``."""
    if force:
        os.replace(temporary, target)
        return
    try:
        os.link(temporary, target)  # fails if anything appeared at target meanwhile
    except FileExistsError:
        raise OutputError(f"{target}: appeared while writing; not overwriting it") from None
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EXDEV, errno.EMLINK):
            raise
        # A file system without hard links: the existence check above must do.
        if os.path.lexists(target):
            raise OutputError(f"{target}: appeared while writing; not overwriting it") from None
        os.replace(temporary, target)


@dataclass
class OutputFolder:
    """A folder a command writes several files into, all under the rule of this module.

    ``root`` is the folder the user named (created if missing). Names are relative to
    it; a name that climbs out of it (``..``) or passes through a symlinked sub-folder
    is refused. Call :meth:`check` with every name first, so that a refusal comes
    before anything is written.
    """

    root: Path
    force: bool = False
    inputs: tuple[Path, ...] = ()
    written: list[Path] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.root = Path(self.root)

    def _relative(self, name: str | Path) -> Path:
        relative = Path(name)
        if relative.is_absolute() or ".." in relative.parts or not relative.parts:
            raise OutputError(f"{relative}: an output name must stay inside {self.root}")
        return relative

    def _subfolders(self, parts: tuple[str, ...], *, create: bool) -> None:
        """Refuse a symlinked sub-folder among ``parts`` (creating them if asked)."""
        here = self.root
        for part in parts:
            here = here / part
            if here.is_symlink():
                raise OutputError(f"{here}: is a symbolic link; not writing through it")
            if create:
                ensure_folder(here)
            else:
                check_folder(here)

    def path(self, name: str | Path) -> Path:
        """The checked path of ``name`` inside the folder (sub-folders created)."""
        relative = self._relative(name)
        ensure_folder(self.root)
        self._subfolders(relative.parts[:-1], create=True)
        return self.root / relative

    def check(self, names: Iterable[str | Path]) -> None:
        """Refuse now, before anything is written, if any of ``names`` may not be written."""
        check_folder(self.root)
        problems, seen = [], set()
        for name in names:
            try:
                relative = self._relative(name)
                if relative in seen:  # two outputs of one command under one name: the second would clobber the first
                    raise OutputError(f"{self.root / relative}: two outputs of this command have this name")
                seen.add(relative)
                self._subfolders(relative.parts[:-1], create=False)
                check_target(self.root / relative, force=self.force, inputs=self.inputs)
            except OutputError as exc:
                problems.append(str(exc))
        problems = list(dict.fromkeys(problems))
        if len(problems) > MAX_LISTED:  # a re-run into the same folder: every file is there
            problems = problems[:MAX_LISTED - 1] + [f"... and {len(problems) - MAX_LISTED + 1} more"]
        if problems:
            raise OutputError("\n".join(problems))

    def sub(self, name: str) -> "OutputFolder":
        """The folder ``name`` inside this one, under the same rule (never a symlinked one)."""
        relative = self._relative(name)
        self._subfolders(relative.parts, create=False)
        return OutputFolder(self.root / relative, force=self.force, inputs=self.inputs)

    def write_text(self, name: str | Path, text: str) -> Path:
        return self._keep(write_text(self.path(name), text, force=self.force, inputs=self.inputs))

    def write_bytes(self, name: str | Path, data: bytes) -> Path:
        return self._keep(write_bytes(self.path(name), data, force=self.force, inputs=self.inputs))

    def save_figure(self, name: str | Path, figure: Any, **savefig: Any) -> Path:
        return self._keep(save_figure(figure, self.path(name), force=self.force, **savefig))

    def write_with(self, name: str | Path, produce: Callable[[Path], None]) -> Path:
        return self._keep(write_with(self.path(name), produce, force=self.force, inputs=self.inputs))

    def _keep(self, path: Path) -> Path:
        self.written.append(path)
        return path
