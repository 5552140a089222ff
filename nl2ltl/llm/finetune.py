"""Fine-tune a Hugging Face causal LM on the paper's chat JSONL files (full or LoRA).

Usage::

    python -m nl2ltl.llm.finetune --model PATH --method full|lora --train FILE.jsonl --out DIR
        [--eval FILE.jsonl] [--epochs E] [--lr LR] [--batch-size 1] [--grad-accum 4]
        [--max-steps N] [--max-length L] [--seed S]
        [--lora-r 8] [--lora-alpha 32] [--lora-dropout 0.05]
        [--warmup-steps 0] [--max-grad-norm 1.0] [--device cpu|cuda] [--dtype float32|bfloat16]
        [--gradient-checkpointing] [--log-every 10]

The defaults are the paper's: full fine-tuning at learning rate 1e-5, LoRA (r 8, alpha 32, every
linear layer) at 1e-4, one epoch, batch 1 with 4 steps of gradient accumulation; AdamW with a
linear decay of the learning rate.

Every row (:mod:`nl2ltl.llm.data`) becomes the text :func:`nl2ltl.hf.build_prompt` renders (the same
prompt :class:`~nl2ltl.hf.HFTranslator` gives the model) and the loss is taken on the answer only:
the prompt's tokens are labelled -100. ``--out`` receives the model (for LoRA: the adapter merged
into the base weights, so ``HFTranslator(OUT)`` loads it like any model; the adapter alone goes to
``OUT/adapter``), the tokenizer and ``train_log.json`` (config, loss per optimizer step, eval loss,
wall time).
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import random
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from nl2ltl.hf import check_model_dir, load_causal_lm
from nl2ltl.llm.config import DTYPES, METHODS, FinetuneConfig
from nl2ltl.llm.data import (
    IGNORE_INDEX,
    ChatExample,
    Encoded,
    collate,
    encode_example,
    read_chat_jsonl,
)

__all__ = ["finetune", "main"]


def _log(message: str) -> None:
    print(f"finetune: {message}", file=sys.stderr, flush=True)


def _encode_all(tokenizer: Any, examples: Sequence[ChatExample], max_length: int) -> list[Encoded]:
    out = []
    for example in examples:
        enc = encode_example(tokenizer, example, max_length=max_length)
        if enc is not None:
            out.append(enc)
    return out


def _eval_loss(model: Any, data: Sequence[Encoded], *, batch_size: int, pad_id: int) -> float:
    """The mean answer-token loss of ``data`` (weighted by answer tokens)."""
    import torch

    model.eval()
    total, count = 0.0, 0
    with torch.no_grad():
        for start in range(0, len(data), batch_size):
            batch = collate(data[start : start + batch_size], pad_id=pad_id)
            batch = {k: v.to(model.device) for k, v in batch.items()}
            n = int((batch["labels"][:, 1:] != IGNORE_INDEX).sum())
            total += float(model(**batch).loss) * n
            count += n
    model.train()
    return total / max(count, 1)


def finetune(config: FinetuneConfig) -> dict[str, Any]:
    """Fine-tune ``config.model`` on ``config.train`` and write the result to ``config.out``.

    Returns:
        The training log (also written to ``OUT/train_log.json``).

    Raises:
        FileNotFoundError: the model folder, its config.json or a data file is missing.
        ValueError: a data row is malformed, or no example fits ``max_length``.
        FloatingPointError: the loss became NaN or infinite.
    """
    model_dir = check_model_dir(config.model)
    train_rows, other_system = read_chat_jsonl(config.train)
    eval_rows = read_chat_jsonl(config.eval)[0] if config.eval is not None else None

    import torch
    import transformers
    from transformers import AutoTokenizer, get_linear_schedule_with_warmup

    started = time.perf_counter()
    random.seed(config.seed)
    torch.manual_seed(config.seed)
    device = torch.device(config.device or ("cuda" if torch.cuda.is_available() else "cpu"))

    tokenizer = AutoTokenizer.from_pretrained(str(model_dir), local_files_only=True)
    pad_id = tokenizer.pad_token_id
    if pad_id is None:
        pad_id = tokenizer.eos_token_id if tokenizer.eos_token_id is not None else 0
    train_data = _encode_all(tokenizer, train_rows, config.max_length)
    skipped = len(train_rows) - len(train_data)
    if not train_data:
        raise ValueError(
            f"no training example fits --max-length {config.max_length} tokens; raise it"
        )
    eval_data = _encode_all(tokenizer, eval_rows, config.max_length) if eval_rows else None

    model = load_causal_lm(model_dir, dtype=config.dtype)
    model.config.use_cache = False
    if config.gradient_checkpointing:
        # transformers 5 renamed gradient_checkpointing_enable to activation_checkpointing_enable
        enable = getattr(model, "activation_checkpointing_enable", None)
        (enable or model.gradient_checkpointing_enable)()
        if config.method == "lora":
            model.enable_input_require_grads()
    if config.method == "lora":
        from peft import LoraConfig, get_peft_model

        lora = LoraConfig(
            task_type="CAUSAL_LM",
            r=config.lora_r,
            lora_alpha=config.lora_alpha,
            lora_dropout=config.lora_dropout,
            target_modules="all-linear",
        )
        model = get_peft_model(model, lora)
    model.to(device)
    model.train()

    params = [p for p in model.parameters() if p.requires_grad]
    n_trainable = sum(p.numel() for p in params)
    n_total = sum(p.numel() for p in model.parameters())
    batches_per_epoch = math.ceil(len(train_data) / config.batch_size)
    steps_per_epoch = math.ceil(batches_per_epoch / config.grad_accum)
    total_steps = config.max_steps or config.epochs * steps_per_epoch
    lr = config.learning_rate
    optimizer = torch.optim.AdamW(params, lr=lr, weight_decay=0.0)
    scheduler = get_linear_schedule_with_warmup(optimizer, config.warmup_steps, total_steps)
    _log(
        f"{len(train_data)} examples ({skipped} longer than {config.max_length} tokens skipped), "
        f"{total_steps} steps of {config.batch_size}x{config.grad_accum}, method {config.method}, "
        f"lr {lr:g}, {n_trainable:,} of {n_total:,} parameters trained, device {device}"
    )
    if other_system:
        _log(f"{other_system} rows had another system prompt; SYSTEM_PROMPT is used instead")

    order_rng = random.Random(config.seed)
    steps: list[dict[str, Any]] = []
    step, epoch = 0, 0
    optimizer.zero_grad(set_to_none=True)
    while step < total_steps:
        order = list(range(len(train_data)))
        order_rng.shuffle(order)
        batches = [
            order[i : i + config.batch_size] for i in range(0, len(order), config.batch_size)
        ]
        for group_start in range(0, len(batches), config.grad_accum):
            group = batches[group_start : group_start + config.grad_accum]
            loss_sum = 0.0
            for indices in group:
                batch = collate([train_data[i] for i in indices], pad_id=pad_id)
                batch = {k: v.to(device) for k, v in batch.items()}
                loss = model(**batch).loss
                (loss / len(group)).backward()
                loss_sum += float(loss.detach())
            step_loss = loss_sum / len(group)
            if not math.isfinite(step_loss):
                raise FloatingPointError(
                    f"the loss is {step_loss} at step {step + 1}; lower --lr or use float32"
                )
            grad_norm = (
                float(torch.nn.utils.clip_grad_norm_(params, config.max_grad_norm))
                if config.max_grad_norm > 0
                else None
            )
            step_lr = scheduler.get_last_lr()[0]
            optimizer.step()
            scheduler.step()
            optimizer.zero_grad(set_to_none=True)
            step += 1
            elapsed = time.perf_counter() - started
            steps.append(
                {
                    "step": step,
                    "epoch": epoch + (group_start + len(group)) / len(batches),
                    "loss": step_loss,
                    "lr": step_lr,
                    "grad_norm": grad_norm,
                    "time_s": round(elapsed, 3),
                }
            )
            if step == 1 or step == total_steps or step % config.log_every == 0:
                _log(
                    f"step {step}/{total_steps} epoch {steps[-1]['epoch']:.2f} "
                    f"loss {step_loss:.4f} lr {step_lr:.2e} ({elapsed:.1f} s)"
                )
            if step >= total_steps:
                break
        epoch += 1
    train_time = time.perf_counter() - started

    eval_loss = None
    if eval_data:
        eval_loss = _eval_loss(model, eval_data, batch_size=config.batch_size, pad_id=pad_id)
        _log(f"eval loss {eval_loss:.4f} on {len(eval_data)} examples")

    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    if config.method == "lora":
        model.save_pretrained(str(out / "adapter"))
        model = model.merge_and_unload()
    model.config.use_cache = True
    model.save_pretrained(str(out))
    tokenizer.save_pretrained(str(out))

    import peft

    record = {
        "config": {**asdict(config), "lr": lr},
        "num_examples": len(train_data),
        "skipped_too_long": skipped,
        "other_system_prompt": other_system,
        "total_steps": total_steps,
        "trainable_parameters": n_trainable,
        "total_parameters": n_total,
        "device": str(device),
        "loss": [s["loss"] for s in steps],
        "steps": steps,
        "eval_loss": eval_loss,
        "eval_examples": len(eval_data) if eval_data else 0,
        "train_time_s": round(train_time, 3),
        "wall_time_s": round(time.perf_counter() - started, 3),
        "versions": {
            "python": platform.python_version(),
            "torch": torch.__version__,
            "transformers": transformers.__version__,
            "peft": peft.__version__,
        },
    }
    (out / "train_log.json").write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    _log(f"wrote {out} in {record['wall_time_s']:.1f} s")
    return record


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m nl2ltl.llm.finetune",
        description="Fine-tune a Hugging Face causal LM on nl2ltl chat JSONL (full or LoRA).",
    )
    p.add_argument("--model", required=True, help="base model folder (with config.json)")
    p.add_argument("--method", required=True, choices=METHODS, help="every weight, or LoRA")
    p.add_argument("--train", required=True, help="training chat JSONL")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--eval", help="chat JSONL whose answer loss is reported after training")
    p.add_argument("--epochs", type=int, default=1, help="passes over --train (default 1)")
    p.add_argument("--lr", type=float, help="learning rate (default: full 1e-5, lora 1e-4)")
    p.add_argument("--batch-size", type=int, default=1, help="examples per pass (default 1)")
    p.add_argument("--grad-accum", type=int, default=4, help="passes per step (default 4)")
    p.add_argument("--max-steps", type=int, help="stop after N optimizer steps (overrides epochs)")
    p.add_argument(
        "--max-length", type=int, default=1024, help="skip longer examples (default 1024 tokens)"
    )
    p.add_argument("--seed", type=int, default=0, help="default 0")
    p.add_argument("--lora-r", type=int, default=8, help="LoRA rank (default 8)")
    p.add_argument("--lora-alpha", type=int, default=32, help="LoRA alpha (default 32)")
    p.add_argument("--lora-dropout", type=float, default=0.05, help="LoRA dropout (default 0.05)")
    p.add_argument("--warmup-steps", type=int, default=0, help="linear warm-up (default 0)")
    p.add_argument(
        "--max-grad-norm", type=float, default=1.0, help="gradient clipping, 0: off (default 1)"
    )
    p.add_argument("--device", help="cpu, cuda, cuda:1... (default: cuda when available)")
    p.add_argument(
        "--dtype", choices=DTYPES, default="float32", help="weights' dtype (default float32)"
    )
    p.add_argument(
        "--gradient-checkpointing", action="store_true", help="save memory on large models"
    )
    p.add_argument("--log-every", type=int, default=10, help="steps between log lines (10)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """The ``python -m nl2ltl.llm.finetune`` command.

    Returns:
        0 on success, 2 on a usage error (bad option, missing file, not a model folder,
        malformed data), 1 when training fails.
    """
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as err:
        return err.code if isinstance(err.code, int) else 2
    try:
        config = FinetuneConfig(
            model=args.model,
            method=args.method,
            train=args.train,
            out=args.out,
            eval=args.eval,
            epochs=args.epochs,
            lr=args.lr,
            batch_size=args.batch_size,
            grad_accum=args.grad_accum,
            max_steps=args.max_steps,
            max_length=args.max_length,
            seed=args.seed,
            lora_r=args.lora_r,
            lora_alpha=args.lora_alpha,
            lora_dropout=args.lora_dropout,
            warmup_steps=args.warmup_steps,
            max_grad_norm=args.max_grad_norm,
            device=args.device,
            dtype=args.dtype,
            gradient_checkpointing=args.gradient_checkpointing,
            log_every=args.log_every,
        )
        check_model_dir(config.model)
        for name, path in (("--train", config.train), ("--eval", config.eval)):
            if path is not None and not Path(path).is_file():
                raise FileNotFoundError(f"{name} file {path!r} does not exist")
    except (ValueError, FileNotFoundError) as err:
        print(f"{parser.prog}: error: {err}", file=sys.stderr)
        return 2
    try:
        finetune(config)
    except (ValueError, FileNotFoundError) as err:
        print(f"{parser.prog}: error: {err}", file=sys.stderr)
        return 2
    except (FloatingPointError, RuntimeError) as err:
        print(f"{parser.prog}: training failed: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
