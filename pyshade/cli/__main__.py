"""``python -m pyshade.cli``, as ``python -m pyshade`` and the ``pyshade`` command."""

import sys

from . import main

sys.exit(main())
