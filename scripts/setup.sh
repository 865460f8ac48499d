#!/usr/bin/env bash
# Install the Debian packages imbbop needs to build and test, only those that are missing.
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  python3 python3-matplotlib
  python3-dev pybind11-dev python3-numpy python3-setuptools python3-wheel python3-pip
  chromium chromium-driver python3-selenium python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# optional: clang and its libFuzzer runtime, for the fuzz targets (make fuzz; make test skips
# the fuzzing without them). Installed when possible, never required.
optional=(clang libclang-rt-14-dev)
optional_missing=()
for p in "${optional[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    optional_missing+=("$p")
  fi
done
if [ ${#optional_missing[@]} -gt 0 ] && [ "$(id -u)" -eq 0 ]; then
  echo "setup: installing (optional) ${optional_missing[*]}" >&2
  if ! { DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      "${optional_missing[@]}" >/dev/null; }; then
    echo "setup: optional ${optional_missing[*]} not installed: fuzzing will be skipped" >&2
  fi
fi

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages: ${missing[*]} (run as root, or install them with apt-get)" >&2
  exit 1
fi

echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
