"""Parts of sympy a check never uses, loaded only if something asks for them.

sympy's ``Add`` imports ``sympy.tensor.tensor`` (and with it ``sympy.combinatorics``)
the first time two expressions are added, to ask whether a term is a tensor
expression: about a tenth of a check's start-up. No expression of fbdcheck's is
one, so the command line puts a stand-in under that name: it has the two classes
``Add`` asks about (nothing is an instance of them) and loads the real module the
moment anything asks it for more, so a program that does use tensors gets them,
and gets the real classes in every sum made after that.

>>> install()
>>> import sympy
>>> x = sympy.Symbol("x")
>>> (x + 1).is_Add
True
"""

from __future__ import annotations

import importlib
import sys
import types

TENSOR = "sympy.tensor.tensor"


class _Stand(types.ModuleType):
    """``sympy.tensor.tensor`` until the real module is needed."""

    class TensExpr:
        """Nothing is an instance of this one: no tensor exists before the real module."""

    class TensAdd:
        """Never made: ``Add`` makes one only of a ``TensExpr``."""

    def __getattr__(self, name: str) -> object:
        if name.startswith("__"):  # the import system's questions (__path__): not a need
            raise AttributeError(name)
        return getattr(_real(), name)


def _real() -> types.ModuleType:
    if isinstance(sys.modules.get(TENSOR), _Stand):
        del sys.modules[TENSOR]
    return importlib.import_module(TENSOR)


def install() -> None:
    """Put the stand-in in place, unless the real module is already loaded."""
    if TENSOR not in sys.modules:
        sys.modules[TENSOR] = _Stand(TENSOR)
