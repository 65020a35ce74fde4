import sys

from phong.apps.cli import main

sys.exit(main())
