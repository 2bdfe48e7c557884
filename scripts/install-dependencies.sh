#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever of the build and test
# dependencies this machine lacks. Needs root (or sudo); does nothing when
# everything is present.
set -euo pipefail

packages=(
  g++ cmake make
  libcgal-dev libeigen3-dev libboost-dev libboost-program-options-dev
  catch2
  doxygen              # the API reference; the test command fails on its warnings
  libsuitesparse-dev   # optional: CHOLMOD, the faster factorization
  libtbb-dev           # optional: parallel per-face loops
  libopenblas0-pthread # optional: a fast BLAS for CHOLMOD (2-3 times faster factor and solve)
  libopenmesh-dev      # optional: OpenMesh in the tests and for MeshSDFilter
  libmeshsdfilter-dev  # optional: the denoising peer in denoise_benchmark (headers)
  petsc-dev            # optional: the PETSc solver (--solver petsc, MPI; brings Open MPI's mpiexec)
  python3 povray povray-includes gnuplot-nox  # the manual's figures: python3 doc/make_figures.py
  time                 # /usr/bin/time: benchmark/compile_time.sh (seconds and peak memory of a compile)
  clang libclang-rt-14-dev  # libFuzzer and the sanitizers' runtimes: scripts/fuzz.sh
  # CGAL Lab with the Poisson editing plugin (cgal_lab/, scripts/cgal-lab.sh)
  # and its headless check (Xvfb, Mesa's software OpenGL, ImageMagick)
  libcgal-demo libcgal-qt5-dev qtbase5-dev libqt5opengl5-dev qtscript5-dev libqt5svg5-dev
  qttools5-dev libqt5websockets5-dev
  xvfb xauth libgl1-mesa-dri imagemagick
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
