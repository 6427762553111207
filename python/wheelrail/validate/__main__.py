"""``python -m wheelrail.validate``: rebuild the validation report (see the package docstring)."""

import sys

from wheelrail.validate import main

if __name__ == "__main__":
    sys.exit(main())
