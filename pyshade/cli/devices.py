"""``pyshade devices``: the EGL devices and OSMesa, each with its GL vendor and renderer."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from ..errors import PyshadeError

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    devices = commands.add_parser("devices", help="list the EGL devices and OSMesa, with each "
                                  "one's GL vendor and renderer")
    devices.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """0 when some backend can create a context; else the reasons, and an error."""
    from ..gpu.devices import list_devices

    found, problem = list_devices()
    egl = [d for d in found if d.index is not None]
    print("index  backend  kind       GL_VENDOR | GL_RENDERER | GL_VERSION")
    for device in found:
        print(device.line())
    if problem:
        print(f"EGL devices cannot be listed: {problem}")
    usable = [d for d in found if d.error is None]
    print(f"{len(egl)} EGL device(s); choose one with --backend egl:N, PYSHADE_BACKEND=egl:N "
          "or backend=\"egl:N\"; spread `pyshade batch` workers with --devices 0,1,...")
    if not usable:
        raise PyshadeError("no backend can create an OpenGL context here; see the reasons "
                           "above")
    return 0
