#!/usr/bin/env bash
# Installs the Debian packages pyshade needs, when they are missing. Needs root (CI runs
# as root); otherwise prints the command.
#   scripts/system-deps.sh render   what rendering needs: EGL and OSMesa from Mesa
#   scripts/system-deps.sh test     (the default) those, and what only the tests use
#   scripts/system-deps.sh TARGET --print   the target's package names, one per line
set -euo pipefail
target="${1:-test}"
packages=(libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libglx-mesa0 libosmesa6)
case "$target" in
  render) ;;
  # xvfb: a virtual screen for the example viewer's window test. chromium: the headless
  # browser (WebGL2 on SwiftShader) the tests of the gles300 target and the web page use.
  test) packages+=(xvfb chromium) ;;
  *) echo "pyshade: scripts/system-deps.sh takes 'render' or 'test', not '$target'" >&2; exit 2 ;;
esac
if [ "${2:-}" = "--print" ]; then printf '%s\n' "${packages[@]}"; exit 0; fi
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
