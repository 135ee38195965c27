"""The parameter updater f_up."""

from __future__ import annotations

import math
from typing import Mapping

MODES = ("multiplicative", "additive")


def update_theta(
    theta: Mapping[str, float],
    marker: Mapping[str, int],
    update_constant: Mapping[str, float],
    mode: str = "multiplicative",
    gamma_min: float = 0.01,
    gamma_max: float = 1.0,
) -> tuple[dict[str, float], list[str]]:
    """f_up: theta <- pow(d, s) * theta (multiplicative) or theta + d * s (additive).

    Each gamma stays within [gamma_min, gamma_max]; the notes say where a bound
    stopped an update.  Types of theta missing from the marker are left alone.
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
        if not (math.isfinite(d) and d > 0):
            raise ValueError(f"update constant for {t!r} must be positive; got {d:g}")
        proposed = gamma * d**s if mode == "multiplicative" else gamma + d * s
        if proposed < gamma_min:
            if gamma <= gamma_min:
                notes.append(f"{t}: gamma is already at its lower bound {gamma_min:g}, so it stays")
            else:
                notes.append(f"{t}: gamma would be {proposed:.4g}, held at the lower bound {gamma_min:g}")
            proposed = max(min(gamma, gamma_max), gamma_min) if gamma <= gamma_min else gamma_min
        elif proposed > gamma_max:
            if gamma >= gamma_max:
                notes.append(f"{t}: gamma is already at its upper bound {gamma_max:g}, so it stays")
            else:
                notes.append(f"{t}: gamma would be {proposed:.4g}, held at the upper bound {gamma_max:g}")
            proposed = gamma_max if gamma < gamma_max else min(gamma, gamma_max)
        new[t] = proposed
    return new, notes
