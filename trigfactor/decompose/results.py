"""The result types of a decomposition: :class:`Component` and :class:`Decomposition`."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Component", "Decomposition"]


@dataclass(frozen=True)
class Component:
    """One component of a decomposition.

    Attributes
    ----------
    prime : list of flint.fmpq_mpoly
        Reduced grevlex Gröbner basis (generator order of the input context) of
        the prime, in the input context.
    dimension : int
        Krull dimension of ``Q[x]/prime``.
    primary : list of flint.fmpq_mpoly or None
        For a primary decomposition, the reduced grevlex basis of the primary
        component (radical ``prime``); ``None`` for minimal primes.
    """

    prime: list
    dimension: int
    primary: list | None = None

    @property
    def basis(self) -> list:
        """The primary basis for a primary component, else the prime basis."""
        return self.primary if self.primary is not None else self.prime

    def __iter__(self):
        # (primary, prime) unpacking for primary components, the basis otherwise
        if self.primary is not None:
            return iter((self.primary, self.prime))
        return iter(self.prime)


@dataclass
class Decomposition:
    """The result of :func:`minimal_primes` or :func:`primary_decomposition`.

    Attributes
    ----------
    components : list of Component
        Sorted by decreasing dimension, then by text.
    strategy : str
        The strategy that produced the result (``"halftangent"``, ``"gtz"``).
    verified : bool
        Always ``True`` on a returned result (a failed check raises).
    kind : str
        ``"minimal_primes"`` or ``"primary"``.
    stats : dict
        Counters of the run (nodes, Gröbner bases, splits, timings in seconds).
    """

    components: list
    strategy: str
    verified: bool
    kind: str = "minimal_primes"
    stats: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.components)

    def __iter__(self):
        return iter(self.components)

    def __getitem__(self, i):
        return self.components[i]

    def dimensions(self) -> list[int]:
        """The component dimensions, in order."""
        return [c.dimension for c in self.components]
