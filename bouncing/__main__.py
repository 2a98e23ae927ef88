"""Command line: ``python -m bouncing reproduce`` and ``python -m bouncing sweep``."""

from .cli import main

raise SystemExit(main())
