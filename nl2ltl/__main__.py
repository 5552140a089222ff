"""``python -m nl2ltl`` runs the command line."""

import sys

from nl2ltl.cli import main

sys.exit(main())
