"""The `footnav` command of a pip-installed package: the compiled command line that the wheel
carries in footnav/bin/, run in this process's place."""

import os
import pathlib
import sys


def main():
    exe = pathlib.Path(__file__).resolve().parent / "bin" / "footnav"
    if not os.access(exe, os.X_OK):
        sys.exit(f"footnav: {exe} is missing: this package was built without the command line")
    os.execv(exe, [str(exe), *sys.argv[1:]])
