"""Names as students write them: Greek letters spelt out, so ``θ``, ``theta`` and ``ϑ``
are one name wherever they appear — a declaration (``given: {β: rad}``), an
expression (``sin(β)``) or a report.

>>> normalize_name("θ1"), normalize_name("ω_n")
('theta1', 'omega_n')
"""

from __future__ import annotations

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
