#!/usr/bin/env bash
# Installs what microcontact needs on Debian 12, when run as root; otherwise says what to install.
#   examples/install-debian-deps.sh               everything: the tests, benchmarks and examples, and the LAMMPS
#                                                 host (examples/hosts/lammps/install-deps.sh)
#   examples/install-debian-deps.sh examples      only what ./examples/run.sh needs
#   examples/install-debian-deps.sh reproduction  what ./examples/studies/run.sh needs (the examples' and python3)
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev)
case ${1:-} in
  examples) ;;
  reproduction) packages+=(python3) ;;
  "") packages+=(clang libclang-rt-14-dev catch2 libbenchmark-dev python3 strace valgrind) ;;
  *)
    echo "install-debian-deps.sh: unknown mode '$1' (none, examples or reproduction)" >&2
    exit 2
    ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ -n ${1:-} ]] || "$(dirname "$0")/hosts/lammps/install-deps.sh"
((${#missing[@]} == 0)) && exit 0
if [[ $(id -u) -eq 0 ]]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "microcontact needs these Debian packages: ${missing[*]}" >&2
  echo "install them with: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
