"""``python -m robosched`` runs the command line."""

import sys

from robosched.cli import main

sys.exit(main())
