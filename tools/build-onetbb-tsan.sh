#!/usr/bin/env bash
# Builds the oneTBB that the ThreadSanitizer pass of tools/run-tests.sh links, into build-onetbb-tsan/,
# and prints its CMake package folder (for -DTBB_DIR). Debian's libtbb is not instrumented: the
# sanitizer cannot see the order its scheduler puts between a task's creator and the thread that runs
# it, and reports oneTBB's own task objects as races. So this fetches the source of the very version
# installed (apt, through a source list of its own: the system's apt sources are not touched), builds
# it with -fsanitize=thread (about 30 s on 2 cores) and installs it beside the source. Does nothing
# when that build is already there. tools/setup.sh runs it, so that the tests need no network (until
# libtbb-dev changes version: then tools/run-tests.sh fetches that version's source).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD/build-onetbb-tsan"
# The source package and version that the installed libtbb-dev was built from, of this release.
version=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
source_package=$(dpkg-query -W -f='${source:Package}' libtbb-dev)
codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
tbb_dir="$root/install/lib/cmake/TBB"
if [ -f "$root/install/version" ] && [ "$(cat "$root/install/version")" = "$version" ]; then
  echo "$tbb_dir"
  exit 0
fi

rm -rf "$root"
mkdir -p "$root/apt/lists/partial" "$root/apt/sources"
cat > "$root/apt/sources/debian-src.sources" <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename $codename-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb-src
URIs: http://deb.debian.org/debian-security
Suites: $codename-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
: > "$root/apt/sources.list"
apt_options=(-o Dir::Etc::SourceList="$root/apt/sources.list" -o Dir::Etc::SourceParts="$root/apt/sources"
             -o Dir::State::Lists="$root/apt/lists" -o APT::Sandbox::User=root)
{
  apt-get "${apt_options[@]}" update -q
  (cd "$root" && apt-get "${apt_options[@]}" source -q "$source_package=$version")
} >&2 || { echo "build-onetbb-tsan.sh: apt could not fetch the source of $source_package $version (offline, or" \
                "a version the archive no longer holds: upgrade libtbb-dev and run this again)" >&2; exit 1; }

source_dir=$(find "$root" -maxdepth 1 -type d -name "$source_package-*" | head -n 1)
[ -n "$source_dir" ] || { echo "build-onetbb-tsan.sh: apt gave no onetbb source for $version" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
{
  cmake -S "$source_dir" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
        -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBBMALLOC_PROXY_BUILD=OFF -DTBB_STRICT=OFF \
        -DCMAKE_INSTALL_PREFIX="$root/install"
  cmake --build "$root/build" -j "$jobs"
  cmake --install "$root/build"
} > "$root/build.log" 2>&1 || { echo "build-onetbb-tsan.sh: the build failed; see $root/build.log" >&2; exit 1; }
echo "$version" > "$root/install/version"
echo "$tbb_dir"
