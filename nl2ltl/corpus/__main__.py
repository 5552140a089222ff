"""``python -m nl2ltl.corpus`` writes the corpus (:func:`nl2ltl.corpus.generate.main`)."""

from nl2ltl.corpus.generate import main

raise SystemExit(main())
