"""Outputs that appear whole or not at all.

Every file output of a run is first written into a hidden folder beside its destination
(``.<name>.partial-<id>/``, so a shapefile's side files travel with it), and moved into place
only when the algorithm has written all of its outputs. A run that fails or is cancelled
removes its hidden folders; a crash leaves at most a hidden ``.partial`` folder, never a layer
or report that looks whole. Destinations that are not plain files (memory layers, database
URIs such as ``ogr:dbname=...``, ``postgres://``) are written directly.
"""

from __future__ import annotations

import os
import shutil
import uuid
from dataclasses import dataclass, field
from pathlib import Path


def is_plain_file(dest: str) -> bool:
    """Whether a Processing destination string is a file path we can stage (not memory:, ogr:, a URI)."""
    if not dest or "|" in dest or dest.startswith(("memory:", "ogr:", "postgres:", "postgis:", "spatialite:")):
        return False
    if "://" in dest:
        return False
    return Path(dest).is_absolute() and Path(dest).suffix != ""


@dataclass
class Staging:
    """The staged outputs of one run: their hidden folders and final places."""

    moves: list[tuple[Path, Path]] = field(default_factory=list)  # (hidden folder, destination)

    def stage(self, dest: str) -> str:
        """Where to write the output ``dest`` now: a path of the same name in a new hidden folder."""
        final = Path(dest)
        final.parent.mkdir(parents=True, exist_ok=True)
        hidden = final.parent / f".{final.name}.partial-{uuid.uuid4().hex[:12]}"
        hidden.mkdir()
        self.moves.append((hidden, final))
        return str(hidden / final.name)

    def commit(self) -> None:
        """Moves every staged file into place (os.replace: each file appears whole)."""
        for hidden, final in self.moves:
            for item in sorted(hidden.iterdir()):
                os.replace(item, final.parent / item.name)
            hidden.rmdir()
        self.moves.clear()

    def discard(self) -> None:
        """Removes every staged file: nothing of the run is left."""
        for hidden, _ in self.moves:
            shutil.rmtree(hidden, ignore_errors=True)
        self.moves.clear()


__all__ = ["Staging", "is_plain_file"]
