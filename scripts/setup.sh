#!/usr/bin/env bash
# Installs what cairn needs from Debian 12 packages, and only what is missing. Safe to run again.
set -euo pipefail

packages=(
  g++ cmake make git pkg-config   # toolchain
  clang                           # the second compiler scripts/test.sh builds and tests with
  libeigen3-dev                   # the library's one dependency
  catch2                          # tests (Debian ships Catch2 v2.13)
  libbenchmark-dev                # benchmarks
  libcli11-dev nlohmann-json3-dev # the cairn command-line tool
  ccache                          # faster rebuilds (used when present)
  python3 python3-jsonschema      # the tool's tests: its JSON summaries checked against docs/schemas/
  librsvg2-bin                    # the tool's tests: every SVG plot rendered to PNG by rsvg-convert
  g++-aarch64-linux-gnu qemu-user # the NEON kernels, cross-compiled and run under emulation by a test
)

# scripts/setup.sh --peers also installs what the side-by-side peers (bench/peers/) and the fixture scripts
# (scripts/fixtures/) run on: Debian's NumPy, SciPy, scikit-learn and R packages. Neither the tests nor the demo
# need them.
if [ "${1:-}" = "--peers" ]; then
  packages+=(
    python3-numpy python3-scipy python3-sklearn   # bench/peers/*.py, scripts/fixtures/*.py (run with /usr/bin/python3)
    r-base-core r-cran-proc r-cran-dirmult r-cran-dbscan   # bench/peers/*.R, scripts/fixtures/*.R
  )
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all packages present (${packages[*]})"
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: missing packages: ${missing[*]}; apt-get is not available here, so install them by hand" >&2
  exit 1
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo="sudo"
  else
    echo "setup: missing packages: ${missing[*]}; need root (or sudo) to install them with apt-get" >&2
    exit 1
  fi
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
