"""python3 -m granbox_report SWEEP_DIR [-o DIR] (what `granbox report` runs)."""

import sys

from .report import main

sys.exit(main())
