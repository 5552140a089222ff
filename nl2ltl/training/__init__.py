"""How the taggers are made and how translators are measured (torch for training).

- :mod:`~nl2ltl.training.train`: the shipped translator's tagger (``python -m
  nl2ltl.training.train``), with :mod:`~nl2ltl.training.config` (its settings),
  :mod:`~nl2ltl.training.network` (the torch network) and :mod:`~nl2ltl.training.examples`
  (corpus rows as tagging examples, the exact match on them);
- :mod:`~nl2ltl.training.train_encoder`: a pretrained encoder fine-tuned as a tagger;
- :mod:`~nl2ltl.training.vectors`: the pretrained word-vector table the tagger reads;
- :mod:`~nl2ltl.training.evaluate`: any translator scored on the corpus's test splits or the
  hand-written sets (``python -m nl2ltl.training.evaluate``).

They read the corpus (:mod:`nl2ltl.corpus`) and the runtime; nothing of the runtime reads them.
"""
