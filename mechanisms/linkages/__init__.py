"""Built-in linkage plug-ins, one module per linkage (loaded lazily by the registry)."""

__all__ = []
