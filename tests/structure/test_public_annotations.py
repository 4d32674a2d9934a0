"""Every public callable reachable from ``trigfactor.__all__`` is fully annotated.

Functions listed in ``__all__``, and the public methods and properties (plus
``__init__``/``__call__``) of the classes listed there, exceptions excepted: every
parameter but ``self``/``cls`` has an annotation, and so does the return value
(``__init__`` excepted). ``inspect.signature`` follows ``functools.wraps``, so the
methods wrapped by ``timeout_step`` are read through to the wrapped function.
"""

import inspect

import trigfactor


def _public_callables():
    for name in trigfactor.__all__:
        obj = getattr(trigfactor, name)
        if inspect.isclass(obj):
            if issubclass(obj, BaseException):
                continue
            for attr, member in vars(obj).items():
                if attr.startswith("_") and attr not in ("__init__", "__call__"):
                    continue
                f = member.fget if isinstance(member, property) else getattr(member, "__func__", member)
                if inspect.isfunction(f):
                    yield f"{name}.{attr}", f
        elif inspect.isfunction(obj):
            yield name, obj


def _unannotated(f):
    sig = inspect.signature(f)
    params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
    return (any(p.annotation is inspect.Parameter.empty for p in params)
            or (sig.return_annotation is inspect.Signature.empty and f.__name__ != "__init__"))


def test_the_walk_sees_the_public_api():
    # guard against a walk that silently finds nothing (and so passes trivially)
    names = {q for q, _ in _public_callables()}
    assert {"factor", "TrigRing.parse", "TrigIdeal.minimal_primes", "TrigPoly.to_sympy",
            "MonomialOrder.block", "ProgressPrinter.__call__"} <= names
    assert len(names) > 100


def test_every_public_callable_is_annotated():
    missing = [q for q, f in _public_callables() if _unannotated(f)]
    assert missing == []


def test_the_check_flags_an_unannotated_function():
    def bare(x, y: int = 0):
        return x
    def typed(x: int) -> int:
        return x
    assert _unannotated(bare) and not _unannotated(typed)
