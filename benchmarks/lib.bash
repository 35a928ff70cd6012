# Shared by benchmarks/run, benchmarks/compareBuilds and benchmarks/compareRegressions (sourced).
#   prepare NAME CASE DX ENDTIME [fixedDeltaT]   a benchmark case in $out/NAME, setParticles run
#   cleanRun CASE                                removes what a run wrote (time folders but 0, postProcessing)
#   termVariants, prepareTerm VARIANT            the per-term 2-D scenes (terms2D-VARIANT)
#   buildRevision REV JOBS                       a build of a git revision in its own tree (prints the tree)
#   buildPair JOBS REV_A [REV_B]                 treeA, labelA, treeB, labelB: B by default this checkout
#   useTree TREE                                 that tree's applications and library on PATH, LD_LIBRARY_PATH
sgfBenchDir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
sgfRoot=$(dirname "$sgfBenchDir")   # the suite (a git checkout)
sgfPlatform=platforms/linux64GccDPInt32Opt

# prepare NAME CASE DX ENDTIME [fixedDeltaT] -> case folder in $out/NAME
prepare() {
    local name=$1 src=$2 dx=$3 end=$4 fixed=${5:-}
    local c=$out/$name
    rm -rf "$c"; cp -r "$sgfBenchDir/cases/$src" "$c"
    echo "dx $dx;" > "$c/system/resolution"
    sed -i "s/^endTime .*/endTime $end;/; s/^writeInterval .*/writeInterval 1e9;/" "$c/system/controlDict"
    [ "$src" = anchorColumnCollapse ] || sed -i '/^functions/,$d' "$c/system/controlDict"
    if [ -n "$fixed" ]; then
        sed -i "s/^adjustTimeStep .*/adjustTimeStep no;/; s/^deltaT .*/deltaT $fixed;/; s/^writeControl .*/writeControl timeStep;/" "$c/system/controlDict"
    fi
    (cd "$c" && setParticles > log.setParticles 2>&1) || { echo "setParticles failed in $c"; exit 1; }
}

# cleanRun CASE: the prepared case as setParticles left it (the cases start from the latest time)
cleanRun() {
    (cd "$1" && find . -maxdepth 1 -regex '\./[0-9.e+-]+' ! -name 0 -exec rm -rf {} + && rm -rf postProcessing)
}

# the cost of each term: the same 2-D scene (fixed step, 1000 steps) elastic / Drucker-Prager,
# viscosity off / on, the tensile-instability treatments, the kernel gradient corrections, softening
termVariants=(elastic-noViscosity elastic elastic-artificialStress elastic-conservativeSmoothing elastic-gradientCorrection
              elastic-fullCorrection elastic-artificialStressMeanField
              druckerPrager-noViscosity druckerPrager viscoplasticSoftening viscoplasticSoftening-mkz)

# prepareTerm VARIANT -> case folder $out/terms2D-VARIANT
prepareTerm() {
    local v=$1 dt2 dtv p
    dt2=$(awk 'BEGIN{printf "%.6g", 0.3*1.2*2e-3/20.6}')
    # the corrected momentum equation has a shorter stable step (SphCloud::stableDeltaT): half of it,
    # for the same number of steps
    dtv=$dt2; case $v in *-fullCorrection) dtv=$(awk -v t=$dt2 'BEGIN{printf "%.6g", t/2}') ;; esac
    prepare terms2D-$v collapse2D 2 $(awk -v t=$dtv 'BEGIN{printf "%.6g", 1000.5*t}') $dtv
    p=$out/terms2D-$v/constant/cloudProperties
    case $v in elastic*) sed -i '/phi\|psi\|^ *c  \|matching/d; s/druckerPrager/linearElastic/' "$p" ;; esac
    case $v in viscoplastic*)
        sed -i 's/type *druckerPrager;/type viscoplasticDruckerPrager; gamma1 100; gamma2 0.07;/' "$p"
        sed -i 's/^ *c  *0;/        softening { type linear; cPeak 400; Hp -2e4; cResidual 100; }/' "$p" ;;
    esac
    case $v in *-mkz) sed -i 's/^\( *softening .*\)$/\1 mkz { a 1.1; b 0.65; d 1.5; }/' "$p" ;; esac
    case $v in *noViscosity) sed -i 's/^artificialViscosity .*/artificialViscosity { type none; }/' "$p" ;; esac
    case $v in *-artificialStress) echo 'tensileInstability { type artificialStress; epsilon 0.3; n 4; }' >> "$p" ;; esac
    case $v in *-conservativeSmoothing) echo 'tensileInstability { type conservativeSmoothing; alpha 0.05; }' >> "$p" ;; esac
    case $v in *-gradientCorrection) echo 'kernelGradientCorrection yes;' >> "$p" ;; esac
    case $v in *-fullCorrection) echo 'kernelGradientCorrection full;' >> "$p" ;; esac
    case $v in *-artificialStressMeanField)
        echo 'tensileInstability { type artificialStress; epsilon 0.3; n 4; removeMeanField yes; }' >> "$p" ;;
    esac
}

# buildRevision REV JOBS -> prints the tree /tmp/sgf-ab-<commit> that holds a release build of the
# git revision REV (of the repository this file is in), installed into its platforms/. The source
# comes from git archive (no worktree is registered); a tree already built is reused. Progress on
# stderr, the build's output in <tree>/log.build.
buildRevision() {
    local rev=$1 jobs=$2 sha tree
    sha=$(git -C "$sgfRoot" rev-parse --verify --quiet "$rev^{commit}") || { echo "no such revision: $rev" >&2; return 1; }
    tree=/tmp/sgf-ab-${sha:0:12}
    (
        flock 9   # two comparisons building the same revision at once: the second waits
        [ -f "$tree/.sgf-ab-built" ] && [ -x "$tree/$sgfPlatform/bin/sphGeoFoam" ] && exit 0
        if [ ! -f "$tree/CMakeLists.txt" ]; then
            rm -rf "$tree" && mkdir -p "$tree" && git -C "$sgfRoot" archive "$sha" | tar -x -C "$tree" || exit 1
        fi
        echo "Building $rev (${sha:0:12}) in $tree with $jobs jobs (log: $tree/log.build) ..." >&2
        local t0=$SECONDS
        { cmake -S "$tree" -B "$tree/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSGF_TESTS=OFF &&
          ninja -C "$tree/build" -j "$jobs" && ninja -C "$tree/build" install; } > "$tree/log.build" 2>&1 ||
            { echo "build of $rev failed; the end of $tree/log.build:" >&2; tail -20 "$tree/log.build" >&2; exit 1; }
        touch "$tree/.sgf-ab-built"
        echo "Built $rev in $((SECONDS - t0)) s" >&2
    ) 9> "$tree.lock" || return 1
    echo "$tree"
}

# buildPair JOBS REV_A [REV_B] -> treeA, labelA, treeB, labelB: the builds of REV_A and REV_B, or
# without REV_B this checkout's own build as it is (./Allwmake's), with a warning when it is stale
buildPair() {
    local jobs=$1
    shift
    treeA=$(buildRevision "$1" "$jobs") || return 1
    labelA="$1 ($(git -C "$sgfRoot" rev-parse --short=12 "$1^{commit}"))"
    if [ $# = 2 ]; then
        treeB=$(buildRevision "$2" "$jobs") || return 1
        labelB="$2 ($(git -C "$sgfRoot" rev-parse --short=12 "$2^{commit}"))"
        return 0
    fi
    treeB=$sgfRoot
    [ -x "$treeB/$sgfPlatform/bin/sphGeoFoam" ] || { echo "this working tree is not built: ./Allwmake first, or give REV_B" >&2; return 1; }
    labelB="working tree $sgfRoot (HEAD $(git -C "$sgfRoot" rev-parse --short=12 HEAD)$(git -C "$sgfRoot" status --porcelain --untracked-files=no | grep -q . && echo ', with uncommitted changes'))"
    [ -f "$sgfRoot/build/build.ninja" ] && ninja -C "$sgfRoot/build" -n 2>/dev/null | grep -q '^\[' &&
        echo "Warning: the working tree's build is older than its sources (B is the build as it is; ./Allwmake to update it)" >&2
    return 0
}

# useTree TREE: TREE's applications first on PATH and its library alone on LD_LIBRARY_PATH (another
# suite's etc/bashrc may have put its own there: LD_LIBRARY_PATH goes before a binary's RUNPATH)
useTree() {
    local strip='[^:]*/platforms/linux64GccDPInt32Opt/\(bin\|lib\)'
    PATH=$1/$sgfPlatform/bin:$(echo "$PATH" | sed "s|$strip:||g; s|:$strip\$||")
    LD_LIBRARY_PATH=$1/$sgfPlatform/lib
    export PATH LD_LIBRARY_PATH
}
