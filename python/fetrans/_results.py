"""Flat forms of evaluate()'s results."""

from __future__ import annotations

from typing import Any


def result_rows(results: dict[str, Any]) -> list[dict[str, Any]]:
    """One dict per (condition, model, split) of ``fetrans.evaluate``'s results: condition,
    target, sigma, model, split, rms_mm, std_mm, runs. ``pandas.DataFrame(result_rows(r))`` gives
    the long table; ``.pivot_table("rms_mm", "model", "condition")`` gives Tables I and II."""
    rows = []
    for condition, by_model in zip(results["conditions"], results["rms"]):
        for model in results["models"]:
            for split, cell in enumerate(by_model[model]["splits"]):
                rows.append({
                    "condition": condition["label"],
                    "target": condition["target"],
                    "sigma": condition["sigma"],
                    "model": model,
                    "split": split,
                    "rms_mm": cell["rms_mm"],
                    "std_mm": cell["std_mm"],
                    "runs": cell["runs"],
                })
    return rows
