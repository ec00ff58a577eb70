"""``python -m wahwah.cli``: the ``wahwah`` command."""

import sys

from wahwah.cli import main

sys.exit(main())
