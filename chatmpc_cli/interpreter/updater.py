"""The parameter updater f_up."""

from __future__ import annotations

import math
from typing import Mapping

from ..theta import GAMMA_MAX, GAMMA_MIN

MODES = ("multiplicative", "additive")


def update_theta(
    theta: Mapping[str, float],
    marker: Mapping[str, int],
    update_constant: Mapping[str, float],
    mode: str = "multiplicative",
    gamma_min: float = GAMMA_MIN,
    gamma_max: float = GAMMA_MAX,
) -> tuple[dict[str, float], list[str]]:
    """f_up: theta <- pow(d, s) * theta (multiplicative) or theta + d * s (additive).

    Each gamma stays within [gamma_min, gamma_max], and a marker of -1 never
    raises a gamma nor +1 lowers one, wherever it starts (even outside the
    bounds); the notes say where a bound stopped an update.  Types of theta
    missing from the marker are left alone.
    """
    if mode not in MODES:
        raise ValueError(f"unknown update mode {mode!r}; expected {' or '.join(MODES)}")
    if not (math.isfinite(gamma_min) and math.isfinite(gamma_max) and 0 < gamma_min <= gamma_max <= 1):
        raise ValueError(f"need 0 < gamma_min <= gamma_max <= 1; got {gamma_min:g} and {gamma_max:g}")
    unknown = [t for t in marker if t not in theta]
    if unknown:
        raise ValueError(f"the marker names {unknown[0]!r}, which has no gamma")
    new: dict[str, float] = {}
    notes: list[str] = []
    for t, gamma in theta.items():
        s = int(marker.get(t, 0))
        if s not in (-1, 0, 1):
            raise ValueError(f"marker entry for {t!r} must be -1, 0 or +1; got {marker.get(t)!r}")
        gamma = float(gamma)
        if s == 0:
            new[t] = gamma
            continue
        d = float(update_constant[t])
        if not (math.isfinite(d) and d > (1 if mode == "multiplicative" else 0)):
            need = "above 1 for the multiplicative rule" if mode == "multiplicative" else "positive"
            raise ValueError(f"update constant for {t!r} must be {need}; got {d:g}")
        proposed = gamma * d**s if mode == "multiplicative" else gamma + d * s
        bounded = min(max(proposed, gamma_min), gamma_max)
        value = min(gamma, bounded) if s < 0 else max(gamma, bounded)
        bound, which = (gamma_min, "lower") if s < 0 else (gamma_max, "upper")
        if value == gamma:
            where = "at" if gamma == bound else "below" if s < 0 else "above"
            notes.append(f"{t}: gamma {gamma:.4g} is already {where} its {which} bound {bound:g}, so it stays")
        elif value != proposed:
            notes.append(f"{t}: gamma would be {proposed:.4g}, held at the {which} bound {bound:g}")
        new[t] = value
    return new, notes
