"""Names as students write them: Greek letters spelt out, so ``θ``, ``theta`` and ``ϑ``
are one name wherever they appear — a declaration (``given: {β: rad}``), an
expression (``sin(β)``) or a report.

>>> normalize_name("θ1"), normalize_name("ω_n")
('theta1', 'omega_n')
"""

from __future__ import annotations

import functools
import re

GREEK = {
    "α": "alpha",
    "β": "beta",
    "γ": "gamma",
    "δ": "delta",
    "ε": "epsilon",
    "ζ": "zeta",
    "η": "eta",
    "θ": "theta",
    "ϑ": "theta",
    "ι": "iota",
    "κ": "kappa",
    "λ": "lambda",
    "μ": "mu",
    "ν": "nu",
    "ξ": "xi",
    "π": "pi",
    "ρ": "rho",
    "σ": "sigma",
    "τ": "tau",
    "υ": "upsilon",
    "φ": "phi",
    "ϕ": "phi",
    "χ": "chi",
    "ψ": "psi",
    "ω": "omega",
    "Γ": "Gamma",
    "Δ": "Delta",
    "Θ": "Theta",
    "Λ": "Lambda",
    "Ξ": "Xi",
    "Π": "Pi",
    "Σ": "Sigma",
    "Φ": "Phi",
    "Ψ": "Psi",
    "Ω": "Omega",
}


def normalize_name(name: str) -> str:
    """Spell Greek letters out: ``θ1`` -> ``theta1``."""
    if name.isascii():
        return name
    return "".join(GREEK.get(ch, ch) for ch in name)


def respelt(text: str, names: dict[str, str]) -> str:
    """A sentence with each whole name in ``names`` (spelt out) as it was written: a name
    inside another (``x_rho``, ``ΣM_Omega``) is not one; a rate's primes are kept.

    >>> respelt("weight of rho about theta = 0, x_rho, rhos, theta'", {"rho": "ρ", "theta": "θ"})
    "weight of ρ about θ = 0, x_rho, rhos, θ'"
    """
    if not names or not text:
        return text
    return _whole_names(tuple(names)).sub(lambda m: names[m.group(0)], text)


@functools.lru_cache(maxsize=64)
def _whole_names(names: tuple[str, ...]) -> re.Pattern[str]:
    alternatives = "|".join(map(re.escape, sorted(names, key=len, reverse=True)))
    return re.compile(rf"(?<!\w)(?:{alternatives})(?!\w)")
