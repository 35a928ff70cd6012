# Shared by the regression scripts (sourced; not itself a test: ctest runs *.sh only).
# Puts the built applications on PATH and makes a scratch copy of a tutorial.
[ -n "${SGF_BUILD_DIR:-}" ] || { echo "SGF_BUILD_DIR not set (run through ctest)"; exit 77; }
export PATH="$SGF_BUILD_DIR:$PATH"
export SGF_PROJECT_DIR="$SGF_SOURCE_DIR"
# tests check answers, not speed: one thread each, so ctest -j2 does not oversubscribe the cores
export OMP_NUM_THREADS=${SGF_TEST_THREADS:-1}
for app in setParticles sphGeoFoam; do
    command -v $app >/dev/null || { echo "SKIP: $app is not built"; exit 77; }
done
scratchCase() {  # scratchCase TUTORIAL -> prints a fresh copy's path
    local d
    d=$(mktemp -d /tmp/sgf-test.XXXXXX)
    cp -r "$SGF_SOURCE_DIR/tutorials/$1/." "$d/"
    (cd "$d" && rm -rf [0-9]* postProcessing log.* constant/polyMesh runs cases)
    echo "$d"
}
regressionValues() {  # regressionValues LOG...: its REGRESSION lines, when SGF_REGRESSION_VALUES=1
    # (an Allrun's validation prints them into its log; benchmarks/compareRegressions reads them)
    [ "${SGF_REGRESSION_VALUES:-}" = 1 ] && grep -h '^REGRESSION ' "$@"
    return 0
}
foamHeader() {  # foamHeader OBJECT: the FoamFile header of a dictionary written by a test
    printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object %s;\n}\n' "$1"
}
setEntry() {  # setEntry FILE KEY VALUE  (top-level "key value;" line)
    sed -i "s|^$2 .*|$2 $3;|" "$1"
    grep -q "^$2 $3;" "$1" || { echo "setEntry: no '$2' in $1"; exit 1; }
}
prepareColumn() {  # prepareColumn CASE ENDTIME WRITEINTERVAL: coarse granularColumn2D, binary, setParticles run
    echo "dx 5;" > "$1/system/resolution"
    setEntry "$1/system/controlDict" endTime "$2"
    setEntry "$1/system/controlDict" writeInterval "$3"
    setEntry "$1/system/controlDict" writeFormat binary
    (cd "$1" && setParticles > log.setParticles 2>&1) || { echo "setParticles failed"; cat "$1/log.setParticles"; exit 1; }
}
columnCase() {  # columnCase DX: cd into a scratch granularColumn2D (removed on exit) at spacing DX mm
    c=$(scratchCase granularColumn2D)
    trap 'rm -rf "$c"' EXIT
    cd "$c" || exit 1
    echo "dx $1;" > system/resolution
}
restartPair() {  # restartPair A B TMID TEND: A runs to TEND; B runs to TMID, then restarts to TEND
    (cd "$1" && sphGeoFoam > log.1 2>&1) || { echo "run A failed"; tail "$1/log.1"; exit 1; }
    setEntry "$2/system/controlDict" endTime "$3"
    (cd "$2" && sphGeoFoam > log.1 2>&1) || { echo "run B1 failed"; tail "$2/log.1"; exit 1; }
    setEntry "$2/system/controlDict" endTime "$4"
    (cd "$2" && sphGeoFoam > log.2 2>&1) || { echo "run B2 failed"; tail "$2/log.2"; exit 1; }
    grep -q "starting from $3" "$2/log.2" || { echo "restart did not start from $3"; head -20 "$2/log.2"; exit 1; }
}
sameFields() {  # sameFields A B TIME FIELD...: the soil fields of TIME are byte-identical
    local a=$1 b=$2 t=$3 f fail=0
    shift 3
    for f in "$@"; do
        if cmp -s "$a/$t/lagrangian/soil/$f" "$b/$t/lagrangian/soil/$f"; then
            echo "identical: $t/lagrangian/soil/$f"
        else
            echo "DIFFERENT: $t/lagrangian/soil/$f"; fail=1
        fi
    done
    [ $fail = 0 ] || exit 1
}
tutorialCase() {  # tutorialCase TUTORIAL: cd into a scratch copy (removed on exit) without its runs/, validation/ ready
    c=$(scratchCase "$1")
    trap 'rm -rf "$c"' EXIT
    cd "$c" || exit 1
    rm -rf runs
    mkdir -p validation
}
runCase() {  # runCase: setParticles and sphGeoFoam in the current case; on failure show the log's end
    setParticles > log.setParticles 2>&1 || { cat log.setParticles; exit 1; }
    sphGeoFoam > log.sphGeoFoam 2>&1 || { tail -20 log.sphGeoFoam; exit 1; }
}
