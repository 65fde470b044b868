#!/usr/bin/env bash
# Installs every Debian 12 package that walkmate's build, tests and benchmarks need.
# Idempotent: it asks apt only for what is missing, so a second run does nothing.
# Run as root (or with sudo) on Debian 12 (bookworm).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ccache git
  libeigen3-dev liboctomap-dev libdynamicedt3d-dev libccd-dev libfcl-dev
  libnlopt-dev libnlopt-cxx-dev libompl-dev libboost-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev   # sanitizer and libFuzzer builds (reliability checks)
  slurm-wlm munge               # the Slurm campaign test (a one-node cluster on localhost)
  chromium                      # the HTML report's test in a headless browser
  libpng-dev                    # PNG map images
  doxygen                       # the API reference (cmake --build build --target docs)
  librsvg2-bin fonts-dejavu-core  # rsvg-convert: the session summary's picture rendered in a test
  # ROS 1 (Debian's ros-*): the walkmate_ros node, walkmate-bench run --bag and the ros_ tests
  # (roscore, rosbag play/filter, roslaunch); about 140 packages, ~70 s of apt on a fresh machine.
  ros-core libroscpp-dev librosbag-dev python3-rosbag libtf2-ros-dev libtopic-tools-dev
  libstd-msgs-dev libstd-srvs-dev libsensor-msgs-dev libgeometry-msgs-dev libnav-msgs-dev
  libdiagnostic-msgs-dev libvisualization-msgs-dev libtf2-msgs-dev libros-rosgraph-msgs-dev
  python3-std-srvs python3-geometry-msgs python3-diagnostic-msgs   # rosservice/rostopic on them
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
