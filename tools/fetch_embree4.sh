#!/usr/bin/env bash
# tools/fetch_embree4.sh PREFIX - Embree 4 from Debian's package registry into
# PREFIX, for building rtri's bench and accuracy peers against Embree 4 on a
# system that ships Embree 3 (Debian 12).  Nothing is installed: apt-get runs
# on a private state folder (PREFIX/apt) and the .debs are unpacked with
# dpkg -x, so the system's packages and C library are never touched.
#
#   PREFIX/usr      Embree 4 and the oneTBB it was built with (headers, CMake
#                   package, libembree4.so.4): -DCMAKE_PREFIX_PATH=PREFIX/usr
#   PREFIX/runtime  only when this system's C/C++ runtime is older than the
#                   one Embree was built for (trixie's libembree4 needs glibc
#                   2.38 and GLIBCXX_3.4.32; Debian 12 has 2.36 and 3.4.30):
#                   the matching libc6, libstdc++6 and libgcc-s1, unpacked.
#                   CMake (RTRI_EMBREE_RUNTIME) then links the programs that
#                   use Embree with that C library's loader as their program
#                   interpreter and its folder first on their RPATH.
#   PREFIX/cmake-args.txt  the CMake arguments, one a line
#
# Idempotent: a completed PREFIX (PREFIX/fetched.txt) is reused without any
# network access; an interrupted one is redone from the start.
#
# Environment: RTRI_EMBREE4_SUITE (default trixie), RTRI_DEBIAN_MIRROR
# (default http://deb.debian.org/debian).
#
# Exit status: 0 done; 2 usage; 3 the registry cannot be reached (CI skips
# its Embree 4 step on 3 only); 1 anything else, a package missing from the
# registry's index included.
set -euo pipefail

die() { echo "fetch_embree4: $2" >&2; exit "$1"; }

[ $# -eq 1 ] && [ -n "$1" ] || die 2 "usage: $0 PREFIX"
for tool in apt-get dpkg dpkg-deb; do
  command -v "$tool" >/dev/null || die 1 "$tool not found: this script needs a Debian-style system"
done
mkdir -p "$1" || die 1 "cannot create $1"
prefix=$(cd "$1" && pwd)
suite=${RTRI_EMBREE4_SUITE:-trixie}
mirror=${RTRI_DEBIAN_MIRROR:-http://deb.debian.org/debian}
arch=$(dpkg --print-architecture)
stamp="$prefix/fetched.txt"
want="suite $suite mirror $mirror arch $arch"

if [ -f "$stamp" ] && [ "$(head -n 1 "$stamp")" = "$want" ]; then
  echo "fetch_embree4: $prefix is complete ($(sed -n 2p "$stamp")); nothing to do"
  cat "$prefix/cmake-args.txt"
  exit 0
fi
rm -rf "$stamp" "$prefix/usr" "$prefix/runtime" "$prefix/debs" "$prefix/cmake-args.txt"

# apt on private state: its own sources.list, lists, cache and (empty) parts
# folders; the system's sources, preferences and lists are not read
apt="$prefix/apt"
mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial" "$apt/sources.list.d" "$apt/preferences.d" \
         "$prefix/debs"
echo "deb $mirror $suite main" >"$apt/sources.list"
aptopts=(-q -o "Dir::Etc::SourceList=$apt/sources.list" -o "Dir::Etc::SourceParts=$apt/sources.list.d"
         -o "Dir::Etc::Preferences=$apt/preferences" -o "Dir::Etc::PreferencesParts=$apt/preferences.d"
         -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache")
# the _apt sandbox user cannot write into a private folder under a build
# tree; running as root, apt would fall back to root with a warning anyway
if [ "$(id -u)" = 0 ]; then aptopts+=(-o APT::Sandbox::User=root); fi

echo "fetch_embree4: reading the package index of $mirror $suite ..."
if ! apt-get "${aptopts[@]}" --error-on=any update >"$apt/update.log" 2>&1; then
  tail -n 5 "$apt/update.log" >&2
  die 3 "cannot read the package index of $mirror $suite (no network, or the registry is unreachable); see $apt/update.log"
fi

# apt-get download fetches one named version and no dependencies: the list
# is explicit.  libtbbmalloc2: oneTBB loads its allocator at run time from
# its own folder, so it must be the same oneTBB release.
cd "$prefix/debs"
pkgs=(libembree-dev libembree4-4 libtbb12 libtbbmalloc2)
# a package gone from the index (a new soname, say) needs this script fixed,
# not a skip: exit 1
for p in "${pkgs[@]}" libc6 libstdc++6 libgcc-s1; do
  apt-cache "${aptopts[@]}" show "$p/$suite" >/dev/null 2>&1 ||
    die 1 "$mirror $suite has no package $p: update the package list in $0"
done
if ! apt-get "${aptopts[@]}" download "${pkgs[@]/%//$suite}" >"$apt/download.log" 2>&1; then
  tail -n 5 "$apt/download.log" >&2
  die 3 "cannot download ${pkgs[*]} from $mirror $suite; see $apt/download.log"
fi
for p in "${pkgs[@]}"; do
  for d in "$prefix"/debs/"${p}"_*.deb; do dpkg -x "$d" "$prefix"; done
done
rm -rf "$prefix/usr/share/man" # 400 man pages nobody reads from here

lib=$(find "$prefix/usr/lib" -name libembree4.so.4 -print -quit)
[ -n "$lib" ] || die 1 "libembree4.so.4 is not in the unpacked packages"
libdir=$(dirname "$lib")
cfg=$(find "$prefix/usr/lib" -name embree-config.cmake -print -quit)
[ -n "$cfg" ] || die 1 "embree-config.cmake is not in the unpacked packages"
version=$(basename "$(dirname "$cfg")")
echo "-DCMAKE_PREFIX_PATH=$prefix/usr" >"$prefix/cmake-args.txt"

# Can this system's loader and C/C++ libraries run it?  ld.so --list names
# every version libembree4 needs and this system's libraries lack.
sysld=$(find /lib64 /lib /usr/lib64 /usr/lib -maxdepth 2 -name 'ld-linux*.so.*' -print -quit 2>/dev/null || true)
[ -n "$sysld" ] || die 1 "this system's program loader (ld-linux*.so.*) was not found"
missing=$("$sysld" --library-path "$libdir" --list "$lib" 2>&1 >/dev/null | grep -o "version \`[^']*' not found" | sort -u || true)
if [ -n "$missing" ]; then
  echo "fetch_embree4: this system's runtime cannot run $version:"
  echo "$missing" | sed 's/^/  /'
  echo "fetch_embree4: fetching $suite's C and C++ runtime into $prefix/runtime (used by the programs linked with it only)"
  rpkgs=(libc6 libstdc++6 libgcc-s1)
  if ! apt-get "${aptopts[@]}" download "${rpkgs[@]/%//$suite}" >>"$apt/download.log" 2>&1; then
    tail -n 5 "$apt/download.log" >&2
    die 3 "cannot download ${rpkgs[*]} from $mirror $suite; see $apt/download.log"
  fi
  for p in "${rpkgs[@]}"; do
    for d in "$prefix"/debs/"${p}"_*.deb; do dpkg -x "$d" "$prefix/runtime"; done
  done
  rld=$(find "$prefix/runtime" -type f -name 'ld-linux*.so.*' -print -quit)
  [ -n "$rld" ] || die 1 "the $suite libc6 package has no program loader"
  rdir=$(dirname "$rld")
  still=$("$rld" --library-path "$rdir:$libdir" --list "$lib" 2>&1 >/dev/null | grep -o "version \`[^']*' not found\|not found" | sort -u || true)
  [ -z "$still" ] || die 1 "even with $suite's runtime, $lib lacks: $still"
  echo "-DRTRI_EMBREE_RUNTIME=$rdir" >>"$prefix/cmake-args.txt"
fi

rm -rf "$apt/lists" "$apt/cache" # 30 MB of package index, not needed again
{
  echo "$want"
  echo "$version;$(cd "$prefix/debs" && ls ./*.deb | sed 's|^\./||' | tr '\n' ' ')"
} >"$stamp"
echo "fetch_embree4: $version ready in $prefix; CMake arguments:"
cat "$prefix/cmake-args.txt"
