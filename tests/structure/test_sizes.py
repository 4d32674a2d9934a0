"""No module of the two packages is over about 600 lines (one algorithm family each)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIMIT = 600

#: Modules that are being split under their own issues; an entry must go once its module
#: is under the limit (the second test fails while a stale exemption remains).
EXEMPT = {"mechanisms/plotting.py"}


def _sizes():
    for pkg in ("trigfactor", "mechanisms"):
        for path in sorted((ROOT / pkg).rglob("*.py")):
            with open(path, encoding="utf-8") as fh:
                yield path.relative_to(ROOT).as_posix(), sum(1 for _ in fh)


def test_no_module_over_the_limit():
    big = [f"{name}: {n} lines" for name, n in _sizes() if n > LIMIT and name not in EXEMPT]
    assert not big, f"modules over {LIMIT} lines (split them along a real seam):\n" + "\n".join(big)


def test_exemptions_are_current():
    sizes = dict(_sizes())
    stale = sorted(name for name in EXEMPT if sizes.get(name, 0) <= LIMIT)
    assert not stale, f"no longer over {LIMIT} lines (or gone): drop from EXEMPT: {stale}"
