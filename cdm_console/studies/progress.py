"""The command line's progress bar: runs done, failed, runs/s and ETA (tqdm on stderr)."""

from __future__ import annotations

from typing import Any

from tqdm import tqdm


class ProgressBar:
    """Fed one row at a time by the engine."""

    def __init__(self, quiet: bool = False) -> None:
        self.quiet = quiet
        self.failed = 0
        self._bar: tqdm | None = None

    def update(self, row: dict[str, Any], done: int, total: int) -> None:
        """One more row arrived (`done` of `total` stored)."""
        if self.quiet:
            return
        if self._bar is None:
            self._bar = tqdm(total=total, initial=done - 1, unit="run", dynamic_ncols=True, smoothing=0.1)
        self.failed += row["status"] != "ok"
        self._bar.set_postfix_str(f"failed {self.failed}", refresh=False)
        self._bar.update(1)

    def close(self) -> None:
        """End the bar's line."""
        if self._bar is not None:
            self._bar.close()
