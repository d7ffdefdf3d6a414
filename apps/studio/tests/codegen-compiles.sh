#!/usr/bin/env bash
# studio.codegen_compiles: `knowteam codegen` on the thesis's service-robot plans, hand-written
# code kept across a second run, and the result compiled with -Werror and linked against the
# engine; the program then finds every implementation the engine looks up.
set -euo pipefail
knowteam=$1 cxx=$2 work=$3 src=$4 engine_lib=$5 core_lib=$6 main=$7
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

flags=(-std=c++20 -O0 -Wall -Wextra -Wpedantic -Wshadow -Werror
       -I"$out/generated" -I"$out/user" -I"$src/libs/engine/include" -I"$src/libs/core/include")
# One translation unit (a unity build of every generated and user source and the check), so that
# the test compiles the engine's headers once.
unity="$work/unity.cpp"
count=0
while IFS= read -r file; do
  echo "#include \"$file\"" >> "$unity"
  count=$((count + 1))
done < <(find "$out/generated" "$out/user" -name '*.cpp' -not -path '*/retired/*' | sort)
echo "#include \"$main\"" >> "$unity"
"$cxx" "${flags[@]}" -o "$work/codegen-check" "$unity" "$engine_lib" "$core_lib" -lfmt -pthread
"$work/codegen-check" "$plans"
echo "compiled $count generated and user sources"
