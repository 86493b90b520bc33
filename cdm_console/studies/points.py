"""The runs of a grid or Monte-Carlo study: (run number, parameter values) in a fixed order."""

from __future__ import annotations

import itertools
from typing import Any

from cdm_console.params import ParamError
from cdm_console.registry import get_kit
from cdm_console.studies.spec import StudyError, StudySpec, declared_set
from cdm_console.studies.uncertainty import load_uncertainty


def planned_points(spec: StudySpec) -> list[tuple[int, dict[str, Any]]]:
    """Every run of a grid (row-major over the axes) or Monte-Carlo study, with the base values included.

    A Monte-Carlo study's run 0 is the nominal run (no draw), runs 1..draws are the draws.
    """
    if spec.kind == "grid":
        names = [a.name for a in spec.axes]
        combos = itertools.product(*(a.values for a in spec.axes))
        return [(i, {**spec.base, **dict(zip(names, combo, strict=True))}) for i, combo in enumerate(combos)]
    if spec.kind == "mc":
        draws = mc_draws(spec)
        return [(0, dict(spec.base)), *((i, {**spec.base, **values}) for i, values in enumerate(draws, start=1))]
    raise StudyError(f"kind {spec.kind!r}: its runs are chosen as it goes, not planned")


def mc_draws(spec: StudySpec) -> list[dict[str, Any]]:
    """The values of each Monte-Carlo draw, checked against the declared parameters' names."""
    uncertainty = load_uncertainty(get_kit(spec.robot))
    params = declared_set(spec)
    for name in [*uncertainty.fixed, *(u.name for u in uncertainty.drawn)]:
        try:
            params.declaration(name)
        except ParamError as exc:
            raise StudyError(f"{uncertainty.path}: {name}: {exc}") from None
    defaults = {**params.as_dict(), **spec.base}
    return [uncertainty.draw(spec.seed, i, defaults) for i in range(1, spec.draws + 1)]
