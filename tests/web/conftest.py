"""The browser the web tests share: one headless Chromium for the session."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

from ..support.browser import Browser, find_chromium


@pytest.fixture(scope="session")
def browser() -> Iterator[Browser]:
    """Headless Chromium with WebGL2 on SwiftShader; CI requires it with
    PYSHADE_REQUIRE_BROWSER=1 (scripts/system-deps.sh installs Debian's chromium)."""
    executable = find_chromium()
    if executable is None:
        message = ("no Chromium for the browser tests: install Debian's chromium "
                   "(scripts/system-deps.sh) or name one in PYSHADE_CHROMIUM")
        if os.environ.get("PYSHADE_REQUIRE_BROWSER") == "1":
            pytest.fail(message)
        pytest.skip(message)
    shared = Browser(executable)
    yield shared
    shared.close()
