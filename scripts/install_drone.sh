#!/usr/bin/env bash
# On the drone's computer (Debian 12 arm64, as root): installs swoop-camera built by scripts/cross_build.sh, its
# key files and a systemd unit that starts it at boot and again whenever it stops, then starts it.
#   bash install_drone.sh SWOOP_CAMERA KEYS_DIR [--root DIR] -- CAMERA_ARGUMENTS...
# KEYS_DIR holds camera.key_secret (this end's) and vision.key (the server's public one), as `swoop keys` wrote
# them. CAMERA_ARGUMENTS are swoop camera's own (--endpoint tcp://GROUND:5555 --source ...). With --root DIR
# everything goes under DIR and nothing is installed from apt or started (an image being built, or a test).
set -euo pipefail
usage() { echo "usage: bash install_drone.sh SWOOP_CAMERA KEYS_DIR [--root DIR] -- CAMERA_ARGUMENTS..." >&2; exit 2; }
[ $# -ge 2 ] || usage
binary=$1 keys=$2
shift 2
root=""
if [ "${1:-}" = --root ]; then root=$2; shift 2; fi
[ "${1:-}" = -- ] && shift
for f in "$binary" "$keys/camera.key_secret" "$keys/vision.key"; do
  [ -f "$f" ] || { echo "install_drone: $f not found" >&2; exit 2; }
done

# What swoop-camera links (readelf -d), as Debian 12 names the arm64 packages.
runtime=(libzmq5 libsodium23 libzstd1 zlib1g libjpeg62-turbo libpng16-16 libtiff6 libprotobuf32
  libopencv-core406 libopencv-imgproc406)
if [ -z "$root" ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${runtime[@]}" >/dev/null
  id swoop >/dev/null 2>&1 || useradd --system --no-create-home --shell /usr/sbin/nologin swoop
fi
install -D -m 0755 "$binary" "$root/usr/local/bin/swoop-camera"
install -D -m 0600 "$keys/camera.key_secret" "$root/etc/swoop/keys/camera.key_secret"
install -D -m 0644 "$keys/vision.key" "$root/etc/swoop/keys/vision.key"
[ -z "$root" ] && chown swoop "$root/etc/swoop/keys/camera.key_secret"

# Each argument in double quotes, as systemd reads ExecStart: \ and " escaped, % and $ doubled.
systemd_quoted() {
  local s=${1//\\/\\\\}
  s=${s//\"/\\\"}
  s=${s//%/%%}
  s=${s//\$/\$\$}
  printf ' "%s"' "$s"
}
quoted=""
for a in "$@"; do quoted+=$(systemd_quoted "$a"); done
install -d "$root/etc/systemd/system"
cat >"$root/etc/systemd/system/swoop-camera.service" <<UNIT
[Unit]
Description=swoop camera: RGB-D frames to the vision server over CurveZMQ
After=network-online.target
Wants=network-online.target

[Service]
User=swoop
ExecStart=/usr/local/bin/swoop-camera --curve-key /etc/swoop/keys/camera.key_secret --curve-server /etc/swoop/keys/vision.key$quoted
Restart=always
RestartSec=1

[Install]
WantedBy=multi-user.target
UNIT
echo "install_drone: swoop-camera, its keys and swoop-camera.service under ${root:-/}"
if [ -z "$root" ]; then
  systemctl daemon-reload
  systemctl enable --now swoop-camera.service
  systemctl --no-pager status swoop-camera.service | head -5
fi
