"""Folders that a browser first draws already filled, so they never stay shut.

A viser folder opens with an animation that measures its content. A folder whose content
arrives while its tab is hidden (a rebuild after a robot switch, a tab opened before the first
run was built) measures 0 px, and the transition that would set its height back to "auto" never
ends: it stays 0 px high with its buttons clipped inside, under the folder's border, for good.
So a folder is created hidden, filled, and only then shown: the browser mounts it with its
content, and a folder that opens already full does not animate.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import viser


@contextmanager
def filled_folder(gui: viser.GuiApi, label: str, *,
                  replaces: viser.GuiFolderHandle | None = None) -> Iterator[viser.GuiFolderHandle]:
    """A new folder, hidden while the body fills it and shown after; it takes the place of `replaces`.

    The creation message carries `visible=False`, the content follows and the showing comes last,
    in the order every tab (and every late-joining tab's replay) receives them.
    """
    order = None if replaces is None else replaces.order
    folder = gui.add_folder(label, order=order, visible=False)
    try:
        with folder:
            yield folder
    finally:
        folder.visible = True
        if replaces is not None:
            replaces.remove()
