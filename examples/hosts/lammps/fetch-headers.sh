#!/usr/bin/env bash
# fetch-headers.sh DIR: puts the LAMMPS headers that liblammps-dev lacks into DIR: the fmt headers that LAMMPS bundles
# (fmt 7.x in namespace fmt::v7_lmp), DIR/fmt, which liblammps-dev's headers include, and neigh_request.h, through
# which the pair style asks for a neighbour list cut at the radii's sum. They come from the lammps source package of
# the same version as liblammps-dev, downloaded from Debian's archive (deb-src: install-deps.sh).
set -euo pipefail
dir=$1
[[ -f $dir/fmt/format.h && -f $dir/neigh_request.h ]] && exit 0
version=$(dpkg-query -W -f='${source:Version}' liblammps-dev)
work=$(mktemp -d "$dir.XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source --download-only -qq "lammps=$version" >/dev/null 2>&1) || {
  echo "fetch-headers.sh: cannot download the source of lammps $version (run examples/hosts/lammps/install-deps.sh as root)" >&2
  exit 1
}
tar -xJf "$work"/lammps_*.orig.tar.xz -C "$work" --wildcards '*/src/fmt/*' '*/src/neigh_request.h'
fmt_version=$(sed -n 's/^#define FMT_VERSION \([0-9]*\).*/\1/p' "$work"/*/src/fmt/core.h)
if [[ $fmt_version != 7* ]] || ! grep -q v7_lmp "$work"/*/src/fmt/core.h; then
  echo "fetch-headers.sh: lammps $version bundles fmt $fmt_version, not LAMMPS's fmt 7 (v7_lmp)" >&2
  exit 1
fi
mkdir -p "$dir"
rm -rf "$dir/fmt"
mv "$work"/*/src/fmt "$dir/fmt"
mv "$work"/*/src/neigh_request.h "$dir/"
echo "fmt $fmt_version and neigh_request.h from the source of lammps $version in $dir" >&2
