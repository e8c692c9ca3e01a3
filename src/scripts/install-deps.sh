#!/usr/bin/env bash
# Installs every Debian 12 package episervo needs to build, test and plot (chromium: the run
# page is tested in headless Chromium). Run as root.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends \
  build-essential cmake pkg-config git ca-certificates \
  libvisp-dev libopencv-dev libeigen3-dev libyaml-cpp-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libosmesa6-dev libcli11-dev nlohmann-json3-dev \
  clang libclang-rt-14-dev \
  gnuplot-nox python3 \
  python3-numpy python3-opencv \
  chromium fonts-dejavu-core  # tests/bench/compare_prototype.py: numpy + cv2 (issue #16); the run page's browser test
