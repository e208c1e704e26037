"""``python -m robosoccer.cli``: the same as the ``robosoccer`` command."""

import sys

from robosoccer.cli import main

sys.exit(main())
