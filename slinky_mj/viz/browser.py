"""A headless Chromium for looking at the pages the reports write: the page's test and the gallery's still.

Chromium is the system's (Debian's `chromium` package), driven by Playwright (the `test` extra): Playwright
cannot download its own browsers where the network is closed, so it is given the executable. WebGL runs
without a GPU on Chromium's built-in SwiftShader, which `--disable-gpu` leaves in place.
"""

from __future__ import annotations

import contextlib
import os
import pathlib
import shutil
import tempfile
from typing import Iterator, Optional

from slinky_mj.errors import SlinkyInputError

EXECUTABLE_NAMES = ("chromium", "chromium-browser")
FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
)
"""No sandbox (root in CI), no GPU, and nothing that reaches for the network: the pages need none."""


def executable() -> Optional[str]:
    """The path of the system's Chromium, or None."""
    return next((path for path in map(shutil.which, EXECUTABLE_NAMES) if path), None)


@contextlib.contextmanager
def open_page(path: os.PathLike, *, width: int = 1200, height: int = 900) -> Iterator[tuple]:
    """(page, messages): the file at `path` open in a fresh headless Chromium profile.

    `messages` is a list that fills with (type, text) of every console message and uncaught error
    ("pageerror"), for as long as the page is open.
    """
    from playwright.sync_api import sync_playwright

    chromium = executable()
    if chromium is None:
        raise SlinkyInputError("no Chromium found; install it (Debian: apt-get install -y chromium)")
    with tempfile.TemporaryDirectory(prefix="slinky_mj_chromium_") as profile, sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            profile, executable_path=chromium, headless=True, args=list(FLAGS),
            viewport={"width": width, "height": height})
        try:
            page = context.new_page()
            messages = []
            page.on("console", lambda message: messages.append((message.type, message.text)))
            page.on("pageerror", lambda error: messages.append(("pageerror", str(error))))
            page.goto(pathlib.Path(path).resolve().as_uri())
            yield page, messages
        finally:
            context.close()
