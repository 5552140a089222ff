"""Fine-tuning causal language models as translators (the ``llm`` extra: torch, transformers,
peft).

- :mod:`~nl2ltl.llm.finetune`: full or LoRA fine-tuning on the paper's chat JSONL
  (``python -m nl2ltl.llm.finetune``), with :mod:`~nl2ltl.llm.config` (its settings) and
  :mod:`~nl2ltl.llm.data` (the chat rows, tokenized with the loss on the answer only);
- :mod:`~nl2ltl.llm.tiny`: tiny randomly initialised models, built offline, for tests and trials.

A fine-tuned model translates through :class:`nl2ltl.hf.HFTranslator` (``--translator hf:DIR``),
which the runtime holds with the prompt both sides share (:func:`nl2ltl.hf.build_prompt`).
"""
