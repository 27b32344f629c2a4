"""Output paths of a command, checked before any work starts (a bad --out costs no compute), and
the folders made for them removed again if the command fails (nothing half-made is left)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from ..errors import LegoptError


class OutputError(LegoptError):
    """An output path that cannot be written."""


class Outputs:
    def __init__(self):
        self.made: list[Path] = []  # folders this command created, outermost first

    def _folder(self, folder: Path, option: str) -> None:
        """Make `folder` (and its missing parents), recording what was made; refuse what cannot be."""
        missing = []
        f = folder
        while not f.exists():
            missing.append(f)
            if f.parent == f:
                break
            f = f.parent
        if not f.is_dir():
            raise OutputError(f"{option} {folder}: {f} is not a folder")
        for d in reversed(missing):
            try:
                d.mkdir()
            except OSError as e:
                raise OutputError(f"{option}: cannot create the folder {d}: {e.strerror or e}") from None
            self.made.append(d)
        try:  # os.access says yes to root where the file system says no (/proc): try for real
            fd, probe = tempfile.mkstemp(dir=folder, prefix=".legopt-probe-")
            os.close(fd)
            os.unlink(probe)
        except OSError as e:
            raise OutputError(f"{option}: cannot write in {folder}: {e.strerror or e}") from None

    def file(self, path, option: str) -> Path:
        """A file the command will write: its folder exists (made if needed) and takes files."""
        path = Path(os.path.abspath(path))
        if path.is_dir():
            raise OutputError(f"{option} {path} is a folder; give a file name")
        self._folder(path.parent, option)
        return path

    def folder(self, path, option: str) -> Path:
        """A folder the command will create and fill (its parent is checked and made)."""
        path = Path(os.path.abspath(path))
        if path.exists() and not path.is_dir():
            raise OutputError(f"{option} {path} exists and is not a folder")
        self._folder(path.parent, option)
        return path

    def make(self, path, option: str) -> Path:
        """A folder the command makes now (removed again if the command fails while it is empty)."""
        path = self.folder(path, option)
        self._folder(path, option)
        return path

    def discard(self) -> None:
        """After a failure: remove the folders made for the outputs, if they are still empty."""
        for d in reversed(self.made):
            try:
                d.rmdir()
            except OSError:
                pass  # not empty: it holds something complete (e.g. a resumable run)
