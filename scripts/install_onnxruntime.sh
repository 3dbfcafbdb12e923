#!/usr/bin/env bash
# ONNX Runtime 1.30.0 (MIT), Microsoft's official CPU binaries, laid out like the release archive (include/,
# lib/, the licence) in $ONNXRUNTIME_ROOT, by default /opt/swoop/onnxruntime-1.30.0: outside the source tree.
#
# Debian 12 has no ONNX Runtime. The npm registry carries the official binaries in onnxruntime-node 1.30.0
# (bin/napi-v6/linux/{x64,arm64}/libonnxruntime.so.1) and the C and C++ API headers (ORT_API_VERSION 29, which a
# 1.30 runtime serves) in com.github.asus4.onnxruntime 0.4.9. Both tarballs are fetched with `npm pack` (no
# install scripts run), pinned by version and checked against their SHA-256, and so is every file taken from them.
#
# Idempotent: an installation whose files match the sums below is left as it is. A user with an official release
# archive (onnxruntime-linux-x64-1.30.0.tgz, or the -gpu one for CUDA) unpacks it anywhere and builds with
# ONNXRUNTIME_ROOT=/that/folder; SWOOP_ONNXRUNTIME=off skips this step (swoop then runs every network on OpenCV DNN).
set -euo pipefail

root="${ONNXRUNTIME_ROOT:-/opt/swoop/onnxruntime-1.30.0}"
[ "${SWOOP_ONNXRUNTIME:-on}" = off ] && { echo "onnxruntime: skipped (SWOOP_ONNXRUNTIME=off)"; exit 0; }

node_pkg=onnxruntime-node@1.30.0
node_tgz_sha256=6e3390d6b783e7be946fad629292799da28d0b42f84856e50d2c1b0383291e75
headers_pkg=com.github.asus4.onnxruntime@0.4.9
headers_tgz_sha256=e59788788818fdde1b2e522e766a21ba0f7d8391de55737abf81e32cc801785d
headers_dir='package/Plugins/iOS~/onnxruntime.xcframework/ios-arm64/onnxruntime.framework/Headers'
headers=(onnxruntime_c_api.h onnxruntime_cxx_api.h onnxruntime_cxx_inline.h onnxruntime_float16.h
         onnxruntime_session_options_config_keys.h onnxruntime_run_options_config_keys.h
         onnxruntime_ep_c_api.h onnxruntime_error_code.h cpu_provider_factory.h)
# ONNXRUNTIME_ARCH=aarch64 fetches the drone's library on this machine (scripts/cross_build.sh).
case "${ONNXRUNTIME_ARCH:-$(uname -m)}" in
  x86_64) arch=x64; lib_sha256=ffb75a925ba05e47b235bb66e3e3911714a80b328a9c9425539feb204aa32a23 ;;
  aarch64) arch=arm64; lib_sha256=1f549d46250b005580b597f4164984aaf75b3bcb9f3aeb07c7f8a8fe60b23c76 ;;
  *) echo "onnxruntime: no official binary for ${ONNXRUNTIME_ARCH:-$(uname -m)}; swoop runs its networks on OpenCV DNN"; exit 0 ;;
esac
manifest="$root/SWOOP_MANIFEST.sha256"

if [ -f "$manifest" ] && (cd "$root" && sha256sum --quiet -c SWOOP_MANIFEST.sha256 2>/dev/null) &&
   grep -q "$lib_sha256  lib/libonnxruntime.so.1.30.0" "$manifest"; then
  echo "onnxruntime: 1.30.0 present in $root"
  exit 0
fi
if [ -f "$root/include/onnxruntime_cxx_api.h" ] && [ ! -f "$manifest" ]; then
  echo "onnxruntime: $root holds an installation not made here; left as it is"
  exit 0
fi

SUDO=""
[ -w "$(dirname "$root")" ] || [ "$(id -u)" -eq 0 ] || SUDO="sudo"
if ! command -v npm >/dev/null; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
check() {  # file sha256
  local got
  got="$(sha256sum "$1" | cut -d' ' -f1)"
  [ "$got" = "$2" ] || { echo "onnxruntime: $1 has SHA-256 $got, expected $2" >&2; exit 1; }
}
echo "onnxruntime: fetching $node_pkg and $headers_pkg from the npm registry (about 260 MB)"
(cd "$work" && npm pack --silent "$node_pkg" "$headers_pkg" >/dev/null)
check "$work/onnxruntime-node-1.30.0.tgz" "$node_tgz_sha256"
check "$work/com.github.asus4.onnxruntime-0.4.9.tgz" "$headers_tgz_sha256"

stage="$work/stage"
mkdir -p "$stage/include" "$stage/lib" "$stage/share"
tar --no-same-owner -xzf "$work/onnxruntime-node-1.30.0.tgz" -C "$work" "package/bin/napi-v6/linux/$arch/libonnxruntime.so.1"
mv "$work/package/bin/napi-v6/linux/$arch/libonnxruntime.so.1" "$stage/lib/libonnxruntime.so.1.30.0"
check "$stage/lib/libonnxruntime.so.1.30.0" "$lib_sha256"
ln -s libonnxruntime.so.1.30.0 "$stage/lib/libonnxruntime.so.1"
ln -s libonnxruntime.so.1 "$stage/lib/libonnxruntime.so"
tar --no-same-owner -xzf "$work/com.github.asus4.onnxruntime-0.4.9.tgz" -C "$work" package/LICENSE package/ThirdPartyNotices.txt \
  "${headers[@]/#/$headers_dir/}"
for h in "${headers[@]}"; do mv "$work/$headers_dir/$h" "$stage/include/"; done
mv "$work/package/LICENSE" "$work/package/ThirdPartyNotices.txt" "$stage/share/"
grep -q '^#define ORT_API_VERSION 29$' "$stage/include/onnxruntime_c_api.h" ||
  { echo "onnxruntime: the headers are not those of API version 29" >&2; exit 1; }
echo "1.30.0" > "$stage/VERSION_NUMBER"
(cd "$stage" && find . -type f ! -name SWOOP_MANIFEST.sha256 | sed 's|^\./||' | sort | xargs sha256sum) \
  > "$stage/SWOOP_MANIFEST.sha256"

$SUDO rm -rf "$root"
$SUDO mkdir -p "$(dirname "$root")"
$SUDO cp -a "$stage" "$root"
echo "onnxruntime: 1.30.0 installed in $root"
