"""``--set KEY=VALUE`` items, read the same way by every command (analyze, equations, sweep,
classify).
"""

from __future__ import annotations

from .errors import ParameterError

__all__ = ["parse_settings"]


def parse_settings(items):
    """``["a1=40", "L1=7/2"]`` -> ``{"a1": "40", "L1": "7/2"}``.

    Raises
    ------
    ParameterError
        For an item without ``=`` or a name given twice.

    Examples
    --------
    >>> parse_settings(["a1=40", "L1 = 7/2"])
    {'a1': '40', 'L1': '7/2'}
    """
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key or not value:
            raise ParameterError(f"--set expects key=value, not {item!r}", piece=item)
        if key in out:
            raise ParameterError(f"--set gives {key!r} twice", piece=key)
        out[key] = value
    return out
