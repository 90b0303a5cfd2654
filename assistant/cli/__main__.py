"""``python -m assistant.cli``: the same as the ``arbor`` command."""

import sys

from . import main

sys.exit(main())
