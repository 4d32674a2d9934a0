"""Singular's minimal primes of the k-chain linkages: the reference counts the tests read.

For each ``k`` the loop equations printed by ``mechanisms equations k-chains --set k=K
--format singular`` (the cosines and sines with the circle relations; sympy's conversion,
not the engine's) are decomposed by Singular's ``minAssGTZ``; the number of components
and their dimensions are written to ``tests/data/k_chains_reference.json``, with the
Singular version and its seconds.

Usage: ``python benchmarks/k_chains_reference.py [--k 2 3 4] [--timeout 1800]``.
"""

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))   # run from a checkout

from mechanisms.equations import render  # noqa: E402
from mechanisms.linkages.k_chains import KChains  # noqa: E402
from trigfactor.backends import singular  # noqa: E402

OUT = ROOT / "tests" / "data" / "k_chains_reference.json"


def reference(k, timeout):
    """``{"components": n, "dimensions": [...], "seconds": s}`` from Singular for ``k`` chains."""
    script = render(KChains().build(k=k), "singular")
    t0 = time.perf_counter()
    out = singular.run(script + '\nLIB "primdec.lib";\nlist P = minAssGTZ(I);\n'
                       'int i; for (i = 1; i <= size(P); i++) { print(dim(std(P[i]))); }\n'
                       'print("@@"); print(size(P));', timeout=timeout)
    seconds = time.perf_counter() - t0
    dims, _, count = out.partition("@@")
    dims = sorted(int(d) for d in dims.split())
    assert len(dims) == int(count.split()[0])
    return {"components": len(dims), "dimensions": dims, "seconds": round(seconds, 1)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--k", type=int, nargs="+", default=[2, 3, 4])
    ap.add_argument("--timeout", type=float, default=1800.0)
    args = ap.parse_args(argv)
    data = json.loads(OUT.read_text()) if OUT.exists() else {}
    data["generator"] = "benchmarks/k_chains_reference.py (Singular minAssGTZ)"
    data["singular"] = singular.version()
    for k in args.k:
        data[str(k)] = reference(k, args.timeout)
        print(k, data[str(k)], flush=True)
        OUT.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
