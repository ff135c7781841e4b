"""A generated rule file compiled and loaded with ctypes: the C evaluator from Python.

For checking the C against :mod:`fuzzyspec` (the tests) and for running it in place
of the interpreter. One :class:`CompiledSystem` keeps one outputs struct across calls,
so ``hold`` behaves as in the engine.
"""

from __future__ import annotations

import ctypes
from pathlib import Path
from typing import Mapping

from ..errors import EvaluationError
from ..inference import FuzzySystem
from .c_text import Precision, c_name
from .compiler import shared_library
from .module import ERROR_KINDS, GeneratedC, generate_c

_KIND_NAMES = {number: kind for kind, (number, _) in ERROR_KINDS.items()}


class CEvaluationError(EvaluationError):
    """The C evaluator returned an error code; ``kind`` and ``name`` say which."""

    def __init__(self, message: str, kind: str, name: str):
        super().__init__(message)
        self.kind, self.name = kind, name


def structure(name: str, fields: tuple[str, ...], real: type) -> type[ctypes.Structure]:
    return type(name, (ctypes.Structure,), {"_fields_": [(c_name(f), real) for f in fields]})


class CompiledSystem:
    def __init__(self, fis: FuzzySystem, *, precision: Precision = "double", opt: str = "-O2",
                 cache: Path | None = None, prefix: str | None = None):
        self.fis = fis
        self.code: GeneratedC = generate_c(fis, precision=precision, prefix=prefix)
        self.library_path = shared_library({self.code.header_name: self.code.header,
                                            self.code.source_name: self.code.source}, opt=opt, cache=cache)
        self._lib = ctypes.CDLL(str(self.library_path))
        real = ctypes.c_float if precision == "float" else ctypes.c_double
        self.Inputs = structure("Inputs", self.code.inputs, real)
        self.Outputs = structure("Outputs", self.code.outputs, real)
        self._evaluate = getattr(self._lib, f"{self.code.prefix}_evaluate")
        self._evaluate.argtypes = [ctypes.POINTER(self.Inputs), ctypes.POINTER(self.Outputs)]
        self._evaluate.restype = ctypes.c_int
        self._reset = getattr(self._lib, f"{self.code.prefix}_reset")
        self._reset.argtypes = [ctypes.POINTER(self.Outputs)]
        self._in = self.Inputs()
        self._out = self.Outputs()
        self.reset()

    def reset(self) -> None:
        self._reset(ctypes.byref(self._out))

    def call(self, values: Mapping[str, float]) -> tuple[int, dict[str, float]]:
        """The raw return code and the outputs struct after one call."""
        for name in self.code.inputs:
            setattr(self._in, c_name(name), float(values[name]))
        code = self._evaluate(ctypes.byref(self._in), ctypes.byref(self._out))
        return code, {name: getattr(self._out, c_name(name)) for name in self.code.outputs}

    def evaluate(self, values: Mapping[str, float]) -> dict[str, float]:
        code, outputs = self.call(values)
        if code:
            kind, index = _KIND_NAMES.get(code & 15, str(code & 15)), code >> 4
            names = self.code.outputs if kind in ("NO_RULE_FIRED", "NOT_FINITE") else self.code.inputs
            name = names[index] if index < len(names) else f"#{index}"
            raise CEvaluationError(f"{self.code.prefix}_evaluate: {ERROR_KINDS[kind][1] if kind in ERROR_KINDS else kind} "
                                   f"({name})", kind, name)
        return outputs
