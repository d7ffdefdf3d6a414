#!/usr/bin/env bash
# studio.codegen_compiles: `knowteam codegen` on the thesis's service-robot plans, hand-written
# code kept across a second run, and the result compiled with -Werror and linked against the
# engine; the program then finds every implementation the engine looks up. Then a plan with one
# condition per constraint formalism (C++ code, CSP expression, ASP), compiled and linked with the
# solvers: the C++ constraint is registered, the ASP condition holds on a knowledge base.
set -euo pipefail
knowteam=$1 cxx=$2 work=$3 src=$4 engine_lib=$5 core_lib=$6 main=$7
solvers_engine_lib=$8 solvers_lib=$9 asp_lib=${10} kb_lib=${11} clingo_include=${12} formalisms=${13}
work=$(realpath -m "$work"); main=$(realpath "$main")
plans="$src/../shared/alica-compat/service-robot-ai"
out="$work/out"
rm -rf "$work"
mkdir -p "$work/obj"

"$knowteam" codegen "$plans" --out "$out"
user_file=$(find "$out/user/behaviours" -name '*.cpp' | sort | head -n 1)
[[ -n "$user_file" ]] || { echo "FAIL: no user behaviour file"; exit 1; }
echo "// hand-written: survives regeneration" >> "$user_file"
second=$("$knowteam" codegen "$plans" --out "$out")
grep -q "hand-written: survives regeneration" "$user_file" || { echo "FAIL: user code overwritten"; exit 1; }
if grep -q '^created' <<<"$second"; then echo "FAIL: second run created files: $second"; exit 1; fi

# The build's sanitizer flags (asan/tsan presets), since the libraries linked here carry them.
read -r -a extra <<<"${KNOWTEAM_EXTRA_CXXFLAGS:-}"
flags=(-std=c++20 -O0 -Wall -Wextra -Wpedantic -Wshadow -Werror "${extra[@]}"
       -I"$out/generated" -I"$out/user" -I"$src/libs/engine/include" -I"$src/libs/core/include"
       -I"$src/libs/solvers/include")
# One translation unit (a unity build of every generated and user source and the check), so that
# the test compiles the engine's headers once.
unity="$work/unity.cpp"
count=0
while IFS= read -r file; do
  echo "#include \"$file\"" >> "$unity"
  count=$((count + 1))
done < <(find "$out/generated" "$out/user" -name '*.cpp' -not -path '*/retired/*' | sort)
echo "#include \"$main\"" >> "$unity"
"$cxx" "${flags[@]}" -o "$work/codegen-check" "$unity" "$solvers_engine_lib" "$solvers_lib" \
  "$engine_lib" "$core_lib" -lfmt -pthread
"$work/codegen-check" "$plans"
echo "compiled $count generated and user sources"

# One condition per formalism.
fout="$work/formalisms"
report=$("$knowteam" codegen "$formalisms" --out "$fout")
echo "$report"
grep -q "1 C++ constraint(s)" <<<"$report" || { echo "FAIL: no C++ constraint generated"; exit 1; }
[[ -f "$fout/user/constraints/ReachableConstraint.cpp" ]] || { echo "FAIL: no user constraint file"; exit 1; }
[[ ! -e "$fout/user/conditions/CupSeenCondition.cpp" ]] || { echo "FAIL: a C++ class for the ASP condition"; exit 1; }
grep -q '"CSP", R"KT(X in \[0, 10\]' "$fout/generated/Formalisms.cpp" || { echo "FAIL: CSP text not in Formalisms.cpp"; exit 1; }
grep -q 'registerAspConditions' "$fout/generated/Formalisms.cpp" || { echo "FAIL: ASP conditions not registered"; exit 1; }
funity="$work/formalisms-unity.cpp"
: > "$funity"
while IFS= read -r file; do echo "#include \"$file\"" >> "$funity"; done \
  < <(find "$fout/generated" "$fout/user" -name '*.cpp' -not -path '*/retired/*' | sort)
echo "#include \"$main\"" >> "$funity"
fflags=(-std=c++20 -O0 -Wall -Wextra -Wpedantic -Wshadow -Werror "${extra[@]}" -DKNOWTEAM_CODEGEN_FORMALISMS
        -I"$fout/generated" -I"$fout/user" -I"$src/libs/engine/include" -I"$src/libs/core/include"
        -I"$src/libs/solvers/include" -I"$src/libs/solvers/asp/include" -I"$src/libs/kb/include"
        -isystem "$clingo_include")
"$cxx" "${fflags[@]}" -o "$work/formalisms-check" "$funity" "$asp_lib" "$solvers_engine_lib" \
  "$solvers_lib" "$kb_lib" \
  "$engine_lib" "$core_lib" -lclingo -lz -lfmt -pthread
"$work/formalisms-check" "$formalisms"
echo "compiled the constraints of three formalisms"
