#!/usr/bin/env bash
# Installs what this project needs from Debian 12's packages (apt-get, as root
# or through sudo). Does nothing when everything is already installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  liblcm-dev liblcm-bin libglib2.0-dev     # LCM 1.3.1 (lcm.pc needs glib headers)
  libeigen3-dev liboctomap-dev octomap-tools libfcl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libpng-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libsodium-dev
  iproute2 nftables procps psmisc          # namespaces, fault injection, process checks
  gnuplot-nox ffmpeg                       # plots and videos
  python3 python3-yaml python3-distributed # tools/swarm-sweep (and its Dask cluster mode)
  python3-venv                             # build/venv: python/requirements.txt (PEP 668: no system pip)
  rt-tests                                 # cyclictest for timing comparisons
  clang libclang-rt-14-dev                 # libFuzzer targets
  default-jdk-headless liblcm-java libjchart2d-java   # lcm-spy and its type jar
  chromium                                 # swarm-view's browser test (headless, software WebGL)
  xvfb                                     # tools/swarm-spy's test (lcm-spy on a virtual display)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
  SUDO=sudo
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
