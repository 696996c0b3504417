#!/usr/bin/env bash
# build-lammps.sh DIR: builds LAMMPS from Debian's source package of the installed liblammps-dev (deb-src:
# install-deps.sh) as a shared library with only the packages the plugin needs (GRANULAR, PLUGIN) and MPI, and
# installs it in DIR/install (bin/lmp, lib/liblammps.so, include/lammps, lib/cmake/LAMMPS). A second call with
# the same version and options does nothing (DIR/install/stamp). Build tools: cmake, ninja-build, g++,
# libopenmpi-dev (examples/install-debian-deps.sh). About 7 minutes on 2 cores.
set -euo pipefail
dir=$(mkdir -p "$1" && cd "$1" && pwd)
jobs=${JOBS:-$(nproc)}
version=$(dpkg-query -W -f='${source:Version}' liblammps-dev 2>/dev/null) || {
  echo "build-lammps.sh: liblammps-dev is not installed (examples/hosts/lammps/install-deps.sh)" >&2
  exit 1
}
options=(-D BUILD_SHARED_LIBS=on -D BUILD_MPI=on -D BUILD_OMP=off -D PKG_GRANULAR=on -D PKG_PLUGIN=on
  -D LAMMPS_EXCEPTIONS=on -D WITH_JPEG=off -D WITH_PNG=off -D WITH_GZIP=off -D WITH_FFMPEG=off
  -D BUILD_TOOLS=off -D BUILD_LAMMPS_SHELL=off -D BUILD_DOC=off -D CMAKE_BUILD_TYPE=Release)
stamp="lammps $version ${options[*]}"
if [[ -x $dir/install/bin/lmp && -f $dir/install/stamp && $(<"$dir/install/stamp") == "$stamp" ]]; then
  exit 0
fi
if [[ ! -d $dir/source/cmake ]]; then
  rm -rf "$dir/download" "$dir/source"
  mkdir -p "$dir/download"
  (cd "$dir/download" && apt-get source --download-only -qq "lammps=$version" >/dev/null 2>&1) || {
    echo "build-lammps.sh: cannot download the source of lammps $version (examples/hosts/lammps/install-deps.sh)" >&2
    exit 1
  }
  (cd "$dir/download" && dpkg-source -x --no-check ./*.dsc unpacked >/dev/null) || {
    echo "build-lammps.sh: cannot unpack the source of lammps $version (dpkg-dev)" >&2
    exit 1
  }
  mv "$dir/download/unpacked" "$dir/source"
  rm -rf "$dir/download"
fi
echo "build-lammps.sh: LAMMPS $version from source into $dir/install (GRANULAR, PLUGIN, MPI; $jobs jobs)" >&2
rm -rf "$dir/build" "$dir/install"
cmake -S "$dir/source/cmake" -B "$dir/build" -G Ninja "${options[@]}" -D CMAKE_INSTALL_PREFIX="$dir/install" \
  >"$dir/configure.log" 2>&1 || {
  echo "build-lammps.sh: configuring LAMMPS failed ($dir/configure.log)" >&2
  exit 1
}
cmake --build "$dir/build" -j "$jobs" >"$dir/build.log" 2>&1 || {
  echo "build-lammps.sh: building LAMMPS failed ($dir/build.log)" >&2
  exit 1
}
cmake --install "$dir/build" >"$dir/install.log" 2>&1 || {
  echo "build-lammps.sh: installing LAMMPS failed ($dir/install.log)" >&2
  exit 1
}
echo "$stamp" >"$dir/install/stamp"
