#!/usr/bin/env bash
# fetch-fmt.sh DIR: puts the fmt headers that LAMMPS bundles (fmt 7.x in namespace fmt::v7_lmp) into DIR/fmt.
# liblammps-dev's headers include <fmt/format.h> but Debian does not ship it; it comes from the lammps source
# package of the same version as liblammps-dev, downloaded from Debian's archive (deb-src: install-deps.sh).
set -euo pipefail
dir=$1
[[ -f $dir/fmt/format.h ]] && exit 0
version=$(dpkg-query -W -f='${source:Version}' liblammps-dev)
work=$(mktemp -d "$dir.XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source --download-only -qq "lammps=$version" >/dev/null 2>&1) || {
  echo "fetch-fmt.sh: cannot download the source of lammps $version (run examples/lammps/install-deps.sh as root)" >&2
  exit 1
}
tar -xJf "$work"/lammps_*.orig.tar.xz -C "$work" --wildcards '*/src/fmt/*'
fmt_version=$(sed -n 's/^#define FMT_VERSION \([0-9]*\).*/\1/p' "$work"/*/src/fmt/core.h)
if [[ $fmt_version != 7* ]] || ! grep -q v7_lmp "$work"/*/src/fmt/core.h; then
  echo "fetch-fmt.sh: lammps $version bundles fmt $fmt_version, not LAMMPS's fmt 7 (v7_lmp)" >&2
  exit 1
fi
mkdir -p "$dir"
mv "$work"/*/src/fmt "$dir/fmt"
echo "fmt $fmt_version from the source of lammps $version in $dir/fmt" >&2
