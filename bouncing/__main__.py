"""Command line: ``python -m bouncing reproduce [--section S] [--json FILE]``."""

from .cli import main

raise SystemExit(main())
