"""A real headless browser for the web tests: the system's Chromium, driven by Playwright.

Chromium's ``--headless=new --use-angle=swiftshader --enable-unsafe-swiftshader`` gives
WebGL2 (GLSL ES 3.00) on ANGLE over SwiftShader, on the CPU. Playwright's own browser
download is not used: ``executable_path`` names the system's (Debian's ``chromium``, or
``PYSHADE_CHROMIUM``).
"""

from __future__ import annotations

import base64
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

# SwiftShader snaps window coordinates to 1/16 pixel (4 subpixel bits; llvmpipe has 8):
# the twin snaps the same way when it is held to the browser's images.
SWIFTSHADER_SUBPIXEL_BITS = 4
CHROMIUM_FLAGS = ("--headless=new", "--use-angle=swiftshader", "--enable-unsafe-swiftshader")


def find_chromium() -> str | None:
    """The Chromium executable: PYSHADE_CHROMIUM, else chromium / chromium-browser on PATH."""
    named = os.environ.get("PYSHADE_CHROMIUM")
    if named:
        return named
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return None


class ShownPage:
    """A page of pyshade.web open in the browser, at its canvas's size."""

    def __init__(self, page: Any) -> None:
        self.page = page

    def pixels(self) -> npt.NDArray[np.uint8]:
        """The canvas's drawn pixels (H, W, 4), row 0 at the top."""
        width, height = self.page.evaluate("window.pyshade.gl.drawingBufferWidth"), \
            self.page.evaluate("window.pyshade.gl.drawingBufferHeight")
        raw = base64.b64decode(self.page.evaluate("window.pyshade.readPixels()"))
        return np.frombuffer(raw, np.uint8).reshape(height, width, 4).copy()

    def press(self, key: str) -> None:
        """A key as the user presses it (the page's keydown handler)."""
        self.page.keyboard.press(key)

    def screenshot(self) -> npt.NDArray[np.uint8]:
        """The page as the browser shows it (RGB), the canvas at its top left."""
        from io import BytesIO

        from PIL import Image

        png = self.page.screenshot()
        return np.asarray(Image.open(BytesIO(png)).convert("RGB")).copy()


class Browser:
    """One Chromium for a test module; :meth:`open` loads a page and waits for its frame."""

    def __init__(self, executable: str) -> None:
        from playwright.sync_api import sync_playwright

        self._playwright = sync_playwright().start()
        self._browser = self._playwright.chromium.launch(executable_path=executable,
                                                         args=list(CHROMIUM_FLAGS))

    def open(self, path: Path, size: tuple[int, int],
             on_request: Callable[[str], None] | None = None) -> ShownPage:
        """Load ``path`` in a viewport of ``size`` CSS pixels at one device pixel each;
        ``on_request`` sees the URL of every request the page makes."""
        page = self._browser.new_page(viewport={"width": size[0], "height": size[1]},
                                      device_scale_factor=1)
        errors: list[str] = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        if on_request is not None:
            page.on("request", lambda request: on_request(request.url))
        page.goto(path.resolve().as_uri())
        page.wait_for_function("window.pyshade && (window.pyshade.ready || window.pyshade.error)",
                               timeout=60_000)
        error = page.evaluate("window.pyshade.error")
        assert error is None and not errors, error or errors
        return ShownPage(page)

    def new_page(self, size: tuple[int, int]) -> Any:
        """A blank Playwright page with a viewport of ``size`` at one device pixel each."""
        return self._browser.new_page(viewport={"width": size[0], "height": size[1]},
                                      device_scale_factor=1)

    def evaluate_page(self, html: str, script: str) -> Any:
        """Run ``script`` (an expression) on a page made of ``html``."""
        page = self._browser.new_page()
        try:
            page.set_content(html)
            return page.evaluate(script)
        finally:
            page.close()

    def close(self) -> None:
        self._browser.close()
        self._playwright.stop()
