"""Thin alias of `seatvib demo` (python/src/seatvib/demo.py), kept for old command lines:

    .venv/bin/python scripts/demo.py --vehicle quarter --duration 5   # = .venv/bin/seatvib demo ...
"""

import sys

from seatvib.demo import main

if __name__ == "__main__":
    sys.exit(main())
