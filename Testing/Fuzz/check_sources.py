"""The fuzz build lists the VTK layer's sources by hand (the others need IO modules it does
not link): every Filters/vtkToon*.cxx that a listed source includes must be listed too, or
fuzz_vtk_filters fails to link, and only in ./scripts/test's last step (it happened twice).

usage: python3 check_sources.py REPOSITORY_ROOT
"""

import os
import re
import sys


def main():
    root = sys.argv[1]
    filters = os.path.join(root, "Filters")
    with open(os.path.join(root, "Testing", "Fuzz", "CMakeLists.txt")) as f:
        listed = set(re.findall(r"\$\{filters\}/(\w+)\.cxx", f.read()))
    if not listed:
        print("Testing/Fuzz/CMakeLists.txt lists no ${filters}/*.cxx: the check is stale")
        return 1
    missing = set()
    pending = list(listed)
    while pending:
        name = pending.pop()
        with open(os.path.join(filters, name + ".cxx")) as f:
            for included in re.findall(r'#include "(vtkToon\w+)\.h"', f.read()):
                source = os.path.join(filters, included + ".cxx")
                if os.path.exists(source) and included not in listed | missing:
                    missing.add(included)
                    pending.append(included)
    for name in sorted(missing):
        print(f"Testing/Fuzz/CMakeLists.txt: fuzz_vtk_filters needs Filters/{name}.cxx")
    if not missing:
        print(f"the fuzz build lists all {len(listed)} sources it needs")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
