#!/bin/bash
# Every registered model (an SGF_REGISTER line in src/) has a header of its own beside it with a
# Usage block (an example dictionary and a keyword table), and `sphGeoFoam -list <family>` prints
# it with a one-line description, the family named by the keyword that selects it.
set -u
. "$(dirname "$0")/caseTools.bash"
fail=0; n=0
while IFS=: read -r file _ line; do
    model=$(sed -E 's/.*SGF_REGISTER\(\w+, (\w+),.*/\1/' <<<"$line")
    header="$(dirname "$file")/$model.H"
    n=$((n + 1))
    if [ ! -f "$header" ]; then echo "no header: $model (registered in ${file#$SGF_SOURCE_DIR/})"; fail=1; continue; fi
    grep -q '^Usage' "$header" && grep -q '^ *| keyword' "$header" \
        || { echo "no Usage block with a keyword table in ${header#$SGF_SOURCE_DIR/}"; fail=1; }
done < <(grep -rn --include='*.C' '^SGF_REGISTER(' "$SGF_SOURCE_DIR/src")
[ $n -gt 20 ] || { echo "only $n registrations found"; exit 1; }
[ $fail = 0 ] && echo "$n registered models, each with a header and a Usage block"
for family in kernel materials softening boundaries integrator artificialViscosity tensileInstability functions; do
    out=$(sphGeoFoam -list $family) || { echo "-list $family failed"; fail=1; continue; }
    [ -n "$out" ] || { echo "-list $family printed nothing"; fail=1; }
    while read -r name what; do
        [ -n "$what" ] || { echo "-list $family: '$name' has no description"; fail=1; }
    done <<<"$out"
done
sphGeoFoam -list materials | grep -q '^druckerPrager  *non-associated Drucker-Prager' || { echo "-list materials:"; sphGeoFoam -list materials; fail=1; }
err=$(sphGeoFoam -list constitutive 2>&1 >/dev/null) && { echo "-list constitutive: no error"; fail=1; }
grep -q "materials" <<<"$err" || { echo "-list of an unknown family does not list the valid ones"; fail=1; }
exit $fail
