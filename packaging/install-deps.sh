#!/usr/bin/env bash
# Installs the Debian 12 packages Skin-Screen Studio needs to build, test and run, when missing.
# Safe to run repeatedly: it only calls apt-get when a package is absent.
set -euo pipefail

PACKAGES=(
    build-essential cmake ninja-build ccache pkg-config git
    qt6-base-dev qt6-base-dev-tools qt6-serialport-dev qt6-svg-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-translations-l10n libgl-dev
    libeigen3-dev libceres-dev nlohmann-json3-dev
    libopenimageio-dev openimageio-tools libopencolorio-dev liblcms2-dev libxcb1-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    xvfb xauth locales poppler-utils
    desktop-file-utils appstream shared-mime-info dpkg-dev file
    clang libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#PACKAGES[@]} packages present"
else
    echo "install-deps: installing ${missing[*]}"
    $SUDO apt-get update -q
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The locale tests write every file, G-code and serial line under a German and a French locale
# (both write "0,5") and compare the bytes with the C locale's.
for loc in de_DE fr_FR; do
    if ! locale -a 2>/dev/null | grep -qix "$loc.utf-\?8"; then
        echo "install-deps: generating the $loc.UTF-8 locale"
        $SUDO localedef -i "$loc" -f UTF-8 "$loc.UTF-8"
    fi
done
