"""`make bench`: runs every bench/bench_*.py main() and prints its tables.

`make bench BENCH="trails partition"` runs only those.
"""

from __future__ import annotations

import importlib
import pkgutil
import sys
import time
from pathlib import Path


def main(argv: list[str]) -> int:
    here = Path(__file__).parent
    names = sorted(m.name[len("bench_"):] for m in pkgutil.iter_modules([str(here)]) if m.name.startswith("bench_"))
    want = [a for arg in argv for a in arg.split()] or names
    unknown = [w for w in want if w not in names]
    if unknown:
        print(f"unknown benchmark(s): {', '.join(unknown)}; have: {', '.join(names)}", file=sys.stderr)
        return 2
    for name in want:
        print(f"\n=== bench {name} ===", flush=True)
        t = time.perf_counter()
        importlib.import_module(f"bench.bench_{name}").main()
        print(f"(bench {name}: {time.perf_counter() - t:.1f} s)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
