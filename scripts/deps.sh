#!/usr/bin/env bash
# Install the Debian 12 packages maglev needs (as root, or through sudo).
set -euo pipefail
PKGS="build-essential cmake pkg-config libsundials-dev libyaml-dev libmuparser-dev libslicot-dev
      liblapacke-dev libopenblas-dev libfftw3-dev libplplot-dev plplot-driver-cairo libhdf5-dev libmatio-dev libgsl-dev
      libopenmpi-dev openmpi-bin
      python3 python3-dev python3-cffi python3-numpy python3-h5py python3-scipy python3-pytest python3-matplotlib"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "installing:$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
fi
