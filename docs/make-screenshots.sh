#!/bin/sh
# The documentation's screenshots of the studio, each in English and German (and any other of
# the studio's languages given with LANGUAGES), taken under xvfb-run so that no display is needed:
#
#   docs/make-screenshots.sh [BUILD_DIR] [OUT_DIR]      (defaults: build/default, docs/images)
#   LANGUAGES="en de fr" docs/make-screenshots.sh
#   COVERUP=old-outline.png docs/make-screenshots.sh   (the cover-up on the canvas too)
#
# Each run uses a scratch settings folder, so that the language comes from the environment
# (LANG, as on an artist's desktop) and no Preferences or recent files of yours show.
# The test docs_screenshots runs this script into a scratch folder and checks the pictures.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/default}
out=${2:-$here/docs/images}
studio=$build/app/skinscreen-studio
[ -x "$studio" ] || { echo "make-screenshots: no studio at $studio; build it first" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "make-screenshots: xvfb-run is missing (Debian: apt-get install xvfb xauth)" >&2; exit 1; }
mkdir -p "$out"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT INT TERM

locale_of() {
    case "$1" in
        en) echo C.UTF-8 ;;
        de) echo de_DE.UTF-8 ;;
        es) echo es_ES.UTF-8 ;;
        fr) echo fr_FR.UTF-8 ;;
        pt_BR) echo pt_BR.UTF-8 ;;
        *) echo "make-screenshots: unknown language '$1'" >&2; exit 1 ;;
    esac
}

shoot() { # language, picture name, studio arguments...
    lang=$1; name=$2; shift 2
    home=$scratch/home-$lang-$name
    mkdir -p "$home"
    # LANGUAGE is cleared: it would override LANG for Qt's translations.
    env -u LANGUAGE HOME="$home" XDG_CONFIG_HOME="$home/.config" XDG_DATA_HOME="$home/.local/share" \
        LANG="$(locale_of "$lang")" LC_ALL="$(locale_of "$lang")" QT_QPA_PLATFORM=xcb \
        xvfb-run -a -s "-screen 0 1600x1000x24" "$studio" "$@" --screenshot "$out/$name-$lang.png"
    [ -s "$out/$name-$lang.png" ] || { echo "make-screenshots: $name-$lang.png was not written" >&2; exit 1; }
    echo "$out/$name-$lang.png"
}

# A job of the sample for the Machine panel.
cli=$build/app/skinscreen
sample=$here/resources/samples/fish.svg
"$cli" gcode "$sample" --width-mm 40 --substrate monk-05 -o "$scratch/fish-monk-05.job.json" >/dev/null

# For the try-on: a synthetic forearm-coloured photo lit from the right, with grain.
oiiotool --pattern fill:topleft=0.42,0.28,0.2:topright=0.62,0.45,0.34:bottomleft=0.36,0.24,0.17:bottomright=0.55,0.39,0.29 1600x1000 3 \
    --pattern noise:type=gaussian:mean=0:stddev=0.012 1600x1000 3 --add -d uint8 -o "$scratch/arm.jpg"

for lang in ${LANGUAGES:-en de}; do
    shoot "$lang" studio --substrate monk-06
    shoot "$lang" recolour --substrate monk-08 --pick 300,250
    shoot "$lang" machine "$scratch/fish-monk-05.job.json" --substrate monk-05
    shoot "$lang" tryon "$sample" --substrate monk-06 --try-on "$scratch/arm.jpg"
    shoot "$lang" ageing "$sample" --substrate monk-05 --view-mode ageing
done
# COVERUP=old.png: the cover-up on the canvas as well (the old tattoo under the sample).
[ -z "${COVERUP:-}" ] || shoot en coverup-canvas "$sample" --substrate monk-08 --coverup "$COVERUP" --view-mode coverup-align
