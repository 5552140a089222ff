"""``python -m ltlshield`` runs the command line."""

import sys

from ltlshield.cli import main

sys.exit(main())
