#!/usr/bin/env bash
# Install the Debian packages rtrotor needs, skipping those already present.
# Idempotent: a second run installs nothing. Runs apt-get update only when
# something is missing.
set -euo pipefail

PACKAGES=(
  make gcc libc6-dev               # host builds: host shim, unit tests, tools
  gcc-arm-none-eabi binutils-arm-none-eabi
  libnewlib-arm-none-eabi          # headers for the cross compiler (nothing of it is linked)
  qemu-system-arm                  # mps2-an386 emulation
  libcmocka-dev                    # unit-test framework
  liblapack-dev libblas-dev        # offline tools: generalised eigenproblem
  gnuplot-nox                      # figures (PNG)
  parallel                         # tools/sweep: GNU parallel runs the points, also over ssh
  stlink-tools                     # make flash: st-flash for STM32 boards
  clang-14 libclang-rt-14-dev      # libFuzzer + sanitizers for the protocol fuzz test
  cppcheck clang-tidy-14           # make lint (tools/lint)
  clang-format-14                  # make format, format-check (.clang-format)
  strace                           # tests/host_sim/test_batch_line.sh: system calls per step
  libxml2-dev zip unzip            # make fmu (zip); the FMU importer test (libxml2, unzip)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
