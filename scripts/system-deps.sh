#!/usr/bin/env bash
# Installs the Debian packages pyshade's headless backends need (EGL and OSMesa from
# Mesa), when they are missing. Needs root (CI runs as root); otherwise prints the command.
set -euo pipefail
# xvfb: a virtual screen for the example viewer's window test. chromium: the headless
# browser (WebGL2 on SwiftShader) the tests of the gles300 target and the web page use.
packages=(libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libglx-mesa0 libosmesa6 xvfb chromium)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if ! command -v apt-get >/dev/null; then
  echo "pyshade: missing system packages ${missing[*]} and no apt-get; install Mesa's EGL and OSMesa drivers by hand" >&2
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "pyshade: missing system packages: ${missing[*]}. Run: sudo apt-get install ${missing[*]}" >&2
  exit 0
fi
echo "pyshade: installing ${missing[*]}"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
