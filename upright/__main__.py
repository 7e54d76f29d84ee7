"""`python -m upright`: the same command line as `upright`."""

from .hil.cli import main

raise SystemExit(main())
