"""``python -m mechanisms`` runs the command line (:func:`mechanisms.cli.main`)."""

import sys

from .cli import main

__all__ = []

if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
