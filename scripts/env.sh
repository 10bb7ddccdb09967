# Source this file: puts the built tools on PATH and `toonhighlights` on PYTHONPATH.
#   source scripts/env.sh
_th_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_th_build="${TH_BUILD:-$_th_root/build}"
export PATH="$_th_build/bin:$PATH"
export PYTHONPATH="$_th_build/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$_th_build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
unset _th_root _th_build
