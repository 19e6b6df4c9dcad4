#!/usr/bin/env bash
# Installs every Debian 12 package m3plan builds, tests or runs with. Idempotent: packages
# already present are left alone and apt is only touched when something is missing.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # wire contract and transport
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler libssl-dev
  # maths and planning
  libeigen3-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  libnlopt-dev libnlopt-cxx-dev
  # world, collision, robot models
  libfcl-dev liboctomap-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev
  libassimp-dev libtinyobjloader-dev libqhull-dev
  # configuration, logging, command line, pictures
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libcairo2-dev fonts-dejavu-core
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev openssl
  # fuzzing (libFuzzer: clang and its runtimes) for scripts/fuzz.sh
  clang libclang-rt-14-dev
  # python client (Debian's interpreter, not a pyenv build)
  python3 python3-grpcio python3-grpc-tools python3-protobuf python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
