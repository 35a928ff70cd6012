#!/bin/bash
# The layers of src/ include downwards only. Each rule names some files (globs below src/), the
# project headers they must not include (an extended regex on the quoted path, resolved against
# src/), the ones of those that are allowed after all, and why. A rule that is commented out waits
# for the change named above it. Includes inside /* */ comments (Usage blocks) do not count.
set -u
cd "${SGF_SOURCE_DIR:?}/src" || exit 1
shopt -s globstar nullglob

# files ; forbidden ; allowed ; why   (';' separates: the regular expressions may hold '|')
rules=(
    'core/**/*.[CH];.;^core/;src/core is the bottom layer: it includes only core'
    'caseSetup/*.H cloud/CaseState.H;^cloud/SphCloud\.H$;;the case files need the geometry (io/CloudGeometry.H), not the cloud'
    'particles/**/*.[CH];^(submodels|sph|cloud|io|caseSetup)/;;particles (fields, neighbour search, the pair-loop driver) sit on core alone'
    'sph/**/*.[CH];^(cloud|caseSetup|functionObjects)/;;the SPH sums know particles and the models they call, not the cloud'
    'submodels/**/*.[CH];^(cloud|caseSetup|functionObjects)/;;the models do not depend on the cloud that uses them'
    'seismic/**/*.[CH];.;^(core|seismic)/;records and what is computed from them stand on core alone'
)

# "file:line:path" for every #include "path" of the files, outside /* */ comments
includes() {
    awk '
        FNR == 1 { inComment = 0 }
        {
            rest = $0; code = ""
            while (rest != "") {
                if (inComment) {
                    p = index(rest, "*/"); if (!p) { rest = ""; break }
                    rest = substr(rest, p + 2); inComment = 0
                } else {
                    p = index(rest, "/*"); if (!p) { code = code rest; rest = ""; break }
                    code = code substr(rest, 1, p - 1); rest = substr(rest, p + 2); inComment = 1
                }
            }
            if (match(code, /^[ \t]*#[ \t]*include[ \t]*"[^"]+"/)) {
                inc = substr(code, RSTART, RLENGTH); sub(/^[^"]*"/, "", inc); sub(/"$/, "", inc)
                print FILENAME ":" FNR ":" inc
            }
        }' "$@"
}

fail=0
nFiles=0
for rule in "${rules[@]}"; do
    IFS=';' read -r globs forbidden allowed why <<<"$rule"
    for re in "$forbidden" "$allowed"; do # a pattern bash cannot read would let everything through
        [ -z "$re" ] && continue
        [[ x =~ $re ]]
        [ $? -eq 2 ] && { echo "rule '$why': '$re' is not a regular expression"; fail=1; }
    done
    files=()
    for glob in $globs; do # (unquoted: the glob expands)
        matched=($glob)
        [ ${#matched[@]} -gt 0 ] || { echo "rule '$why': no file matches src/$glob"; fail=1; }
        files+=("${matched[@]}")
    done
    [ ${#files[@]} -gt 0 ] || continue
    nFiles=$((nFiles + ${#files[@]}))
    while IFS=: read -r file line inc; do
        # "File.H" next to the including file is that one (as the compiler looks first)
        [ -e "$(dirname "$file")/$inc" ] && inc=$(realpath -m --relative-to=. "$(dirname "$file")/$inc")
        [[ $inc =~ $forbidden ]] || continue
        [ -n "$allowed" ] && [[ $inc =~ $allowed ]] && continue
        echo "src/$file:$line includes \"$inc\": $why"
        fail=1
    done < <(includes "${files[@]}")
done
[ $fail = 0 ] && echo "${#rules[@]} include rules hold ($nFiles files)"
exit $fail
