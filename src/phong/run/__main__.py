"""`python -m phong.run PROGRAM -o OUT ...`: the same as `phong run PROGRAM -o OUT ...`."""

import sys

from phong.apps.cli import main

if __name__ == "__main__":
    sys.exit(main(["run", *sys.argv[1:]]))
