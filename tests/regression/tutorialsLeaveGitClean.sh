#!/bin/bash
# A tutorial run in a clean clone leaves `git status` clean: Allrun and Allclean modify no
# tracked file and everything a run writes is ignored (.gitignore). Two quick ones: the column
# in place (-dx 5) and the footing (its runs/ folder).
set -u
. "$(dirname "$0")/caseTools.bash"
command -v git >/dev/null || { echo "SKIP: no git"; exit 77; }
git -C "$SGF_SOURCE_DIR" rev-parse --git-dir >/dev/null 2>&1 || { echo "SKIP: not a git checkout"; exit 77; }
clone=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$clone"' EXIT
git clone -q "$SGF_SOURCE_DIR" "$clone/suite" || exit 1
export SGF_PROJECT_DIR=$clone/suite OMP_NUM_THREADS=1
clean() {  # clean WHEN: git status of the clone is empty
    local s; s=$(git -C "$clone/suite" status --porcelain)
    [ -z "$s" ] || { echo "git status after $1:"; echo "$s"; exit 1; }
    echo "clean after $1"
}
t=$clone/suite/tutorials
"$t/granularColumn2D/Allrun" -dx 5 > "$clone/log.column" 2>&1 || { tail "$clone/log.column"; exit 1; }
clean "granularColumn2D/Allrun -dx 5"
"$t/granularColumn2D/Allrun" -dx 5 > "$clone/log.again" 2>&1
grep -q "Reusing an earlier setParticles run" "$clone/log.again" || { echo "no reuse notice:"; cat "$clone/log.again"; exit 1; }
"$t/granularColumn2D/Allclean" > /dev/null 2>&1; clean "granularColumn2D/Allclean"
[ -z "$(ls "$t/granularColumn2D" | grep -E '^[0-9]')" ] || { echo "Allclean left time folders"; exit 1; }
"$t/stripFooting/Allrun" > "$clone/log.footing" 2>&1 || { tail "$clone/log.footing"; exit 1; }
clean "stripFooting/Allrun"
"$t/stripFooting/Allclean" > /dev/null 2>&1; clean "stripFooting/Allclean"
