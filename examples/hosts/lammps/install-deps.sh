#!/usr/bin/env bash
# Installs what examples/hosts/lammps needs on Debian 12, when run as root; otherwise says what to install.
# Debian's LAMMPS (29 Sep 2021, update 2) with OpenMPI, its development files, and a deb-src entry for the lammps source
# package, from which fetch-headers.sh takes the headers that liblammps-dev lacks (fmt, neigh_request.h) and
# build-lammps.sh builds LAMMPS with its PLUGIN package (dpkg-dev unpacks it; cmake, ninja-build and g++ build it).
set -euo pipefail
packages=(lammps liblammps-dev libopenmpi-dev openmpi-bin xz-utils dpkg-dev)
sources=/etc/apt/sources.list.d/microcontact-lammps-src.sources
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
need_src=0
apt-get source --print-uris lammps >/dev/null 2>&1 || need_src=1
((${#missing[@]} == 0 && need_src == 0)) && exit 0
if [[ $(id -u) -ne 0 ]]; then
  ((${#missing[@]} == 0)) || echo "examples/hosts/lammps needs: sudo apt-get install ${missing[*]}" >&2
  ((need_src == 0)) || echo "examples/hosts/lammps needs a deb-src entry for bookworm main (see $0)" >&2
  exit 1
fi
if ((need_src)); then
  cat >"$sources" <<'SOURCES'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
((${#missing[@]} == 0)) || {
  echo "installing: ${missing[*]}" >&2
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
