"""Signatures and records in words (for tables, legends and summaries)."""

from __future__ import annotations

__all__ = ["signature_text", "record_label"]


def signature_text(sig):
    """A signature in words.

    Examples
    --------
    >>> signature_text([[1, "kite", []], [2, "double parallelogram", []], ["circuits", 2]])
    '2-DOF double parallelogram; 1-DOF kite; 2 circuits'
    >>> signature_text(None), signature_text([])
    ('not analysed', 'no real configurations')
    """
    if sig is None:
        return "not analysed"
    modes = sorted((s for s in sig if isinstance(s[0], int)), key=lambda s: (-s[0], s[1]))
    words = [f"{d}-DOF {n}" + (f" (inactive {', '.join(j)})" if j else "") for d, n, j in modes]
    words += [f"{v} {k}" for k, v, *_ in (s for s in sig if not isinstance(s[0], int))]
    return "; ".join(words) or "no real configurations"


def record_label(rec):
    """The class of a record for maps and summaries: its signature in words, or its failure."""
    if rec.get("status") == "ok":
        return signature_text(rec.get("signature"))
    if rec.get("invalid"):
        return "cannot be assembled / invalid"
    return rec.get("status", "error")
