#!/bin/sh
# Reproduces the figures of docs/validation-aero.md (the identification targets stated there).
# Usage: scripts/validate-aero.sh [BUILD_DIR] [FRAMES_DIR] [OUT_DIR]
set -eu
B=${1:-build}/bin/flutterlab
F=${2:-../shared/data/mcalister}
O=${3:-/tmp/flutterlab-validate-aero}
mkdir -p "$O"
err() {  # frame curve coefficients method -> "cl_rms cl_max cm_rms cm_max"
    "$B" analyze loop --frame "$F/frame_$1.csv" --curve "$2" --coefficients "$3" --method "$4" --json |
        python3 -c 'import json,sys; e=json.load(sys.stdin)["error"]; print("%.3f %.3f %.3f %.3f" % (e["cl"]["rms"], e["cl"]["max"], e["cm"]["rms"], e["cm"]["max"]))'
}
echo "## baseline: static curve fitted to 13205+13217, Appendix D coefficients"
echo "frame coefficients method cl_rms cl_max cm_rms cm_max"
for fr in 8019 8102 8114 10022; do
    for co in appendix-d appendix-d-low-re; do
        for me in tm hb; do echo "$fr $co $me $(err $fr naca0012-mcalister-static $co $me)"; done
    done
done
fit() {  # name frames...
    name=$1; shift
    args=""
    for fr in "$@"; do args="$args $F/frame_$fr.csv"; done
    # shellcheck disable=SC2086
    "$B" identify onera --frames $args --static "$F/frame_13205.csv" "$F/frame_13217.csv" --name "$name" \
        --out "$O/$name.json" > /dev/null
    echo "## identified set $name (fitted on $*)"
    echo "frame in_fit cl_rms cl_max cm_rms cm_max"
    for fr in 8019 8102 8114 10022; do
        inf=no
        for x in "$@"; do [ "$x" = "$fr" ] && inf=yes; done
        echo "$fr $inf $(err $fr "$O/$name.json" "$O/$name.json" tm)"
    done
}
fit fit-8019-8102 8019 8102
fit fit-8019-8114 8019 8114
fit fit-8102-8114 8102 8114
