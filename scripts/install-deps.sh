#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with; idempotent:
# a package that is already installed is not asked for again, and nothing is
# downloaded when everything is present.
set -euo pipefail

packages=(
  build-essential cmake
  python3                # the CLI tests' JSON checks and the fuzz corpus seeding
  python3-yaml           # the route report's replay configs (scripts/route_report.py and its freshness test)
  libnlopt-cxx-dev       # NLopt 2.7 C++ API (nlopt.hpp, nlopt_cxx)
  libceres-dev           # Ceres Solver 2.1
  libcli11-dev           # CLI11 2.1
  catch2                 # Catch2 v2 (catch2/catch.hpp)
  libyaml-cpp-dev        # yaml-cpp 0.7
  nlohmann-json3-dev     # nlohmann-json 3.11
  libgeographiclib-dev   # GeographicLib 2.1: WGS84 to a local tangent plane for voyage tracks
  libsqlite3-dev         # SQLite 3.40: voyage decode --sqlite, voyage analyse --sqlite
  gnuplot-nox            # plots from committed scripts
  libomp-dev             # OpenMP runtime for clang builds (GCC brings libgomp)
  clang                  # the fuzz build (libFuzzer is clang's)
  libclang-rt-14-dev     # libFuzzer, ASan and UBSan runtimes for clang 14
)
# Headless chromium for the replay pages' render test (colav.replay-render): asked for by the test
# command (scripts/test.sh sets GUIDANCE_WITH_BROWSER=1; set it to 0 there to skip), not by the
# main job. About 290 MB installed. Best effort: when it cannot be installed the render test skips,
# and this says so, rather than the whole test command failing on a browser.
browser=0
if [ "${GUIDANCE_WITH_BROWSER:-0}" = 1 ] && ! dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed"; then
  browser=1
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ] && [ "$browser" = 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ "$browser" = 1 ]; then
  echo "install-deps: installing chromium (the replay render test)" >&2
  if ! "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends chromium >/dev/null; then
    echo "install-deps: warning: chromium could not be installed; colav.replay-render will skip" >&2
  fi
fi
echo "install-deps: done" >&2
