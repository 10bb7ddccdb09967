#!/usr/bin/env bash
# Installs the Debian packages ToonHighlights needs (only the missing ones), then
# configures and builds incrementally into build/. Sourced by scripts/demo and scripts/test.
set -euo pipefail

TH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TH_BUILD="${TH_BUILD:-$TH_ROOT/build}"

# ParaView 5.11 (and its VTK 9.2) is the one VTK we build against; the -dev packages after
# the first line are what ParaView's CMake config requires without depending on them.
TH_PACKAGES=(
  paraview-dev python3-paraview python3-numpy libcgal-dev libglm-dev libeigen3-dev libcgal-demo
  xvfb xauth cmake g++ libgtest-dev libbenchmark-dev clang libclang-rt-14-dev
  qtbase5-dev libqt5svg5-dev qttools5-dev libqt5opengl5-dev
  openmpi-bin libxml2-dev libopenmpi-dev libhdf5-dev libnetcdf-dev libutfcpp-dev libtheora-dev
  libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libswresample-dev
  libgl2ps-dev libpng-dev libgdal-dev libglew-dev liblzma-dev liblz4-dev
  libdouble-conversion-dev libjpeg-dev libtiff-dev libfreetype-dev
)

# apt's package lists, refreshed when missing or older than a day (a fresh machine's lists
# may be empty or stale, and "current" means what Debian serves today).
th_refresh_package_lists() {
  local sudo="$1"
  if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*InRelease' -mmin -1440 2>/dev/null)" ]; then
    $sudo apt-get update -q
  fi
}

# What the project depends on (the packages above and everything they pull in) that has a
# newer version than the installed one: a fresh machine gets the current versions, security
# updates included, and those are the ones to build and test against (libexpat1's security
# updates broke VTK's XML reader while machines with the older one passed).
th_outdated_packages() {
  apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
    --no-replaces --no-enhances "$@" 2>/dev/null | grep -v '^ ' | sort -u > "$TH_TMP/closure"
  apt list --upgradable 2>/dev/null | sed -n 's|^\([^/]*\)/.*|\1|p' | sort -u > "$TH_TMP/upgradable"
  comm -12 "$TH_TMP/closure" "$TH_TMP/upgradable"
}

th_install_packages() {
  local missing=()
  local pkg
  for pkg in "${TH_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  th_refresh_package_lists "$sudo"
  TH_TMP="$(mktemp -d)"
  local outdated=()
  mapfile -t outdated < <(th_outdated_packages "${TH_PACKAGES[@]}")
  rm -rf "$TH_TMP"
  if [ "${#missing[@]}" -eq 0 ] && [ "${#outdated[@]}" -eq 0 ]; then
    return 0
  fi
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "toonhighlights: installing missing packages: ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
  if [ "${#outdated[@]}" -gt 0 ]; then
    echo "toonhighlights: upgrading to the current Debian versions: ${outdated[*]}"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --only-upgrade \
      --no-install-recommends "${outdated[@]}"
  fi
}

th_build() {
  cmake -S "$TH_ROOT" -B "$TH_BUILD" -DCMAKE_BUILD_TYPE="${TH_BUILD_TYPE:-Release}" "$@"
  cmake --build "$TH_BUILD" --parallel "$(nproc)"
}

# The AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer) configuration.
th_build_sanitized() {
  local flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  cmake -S "$TH_ROOT" -B "$TH_ROOT/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DTOONHIGHLIGHTS_SANITIZE=ON
  cmake --build "$TH_ROOT/build-asan" --parallel "$(nproc)"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  th_install_packages
  th_build "$@"
fi
