#!/usr/bin/env bash
# agent.codegen_plugin: `knowteam codegen --plugin` on the fixture plans makes a plugin project;
# hand-written code goes into its user files; the project is configured with CMake against this
# build folder (the KnowTeam_DIR hint codegen baked in) and built with -Werror; plugin_check loads
# the plugin as an agent does and runs the plans; every symbol the plugin needs is exported by the
# knowteam executable; then the same project is built against an installed KnowTeam (component
# plugin_sdk of this build).
set -euo pipefail
export LC_ALL=C
knowteam=$1 check=$2 cmake=$3 work=$4 plans=$5 build=$6 good=$7
work=$(realpath -m "$work")
project="$work/project"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

first=$("$knowteam" codegen "$plans" --out "$project" --plugin mark_plugin)
echo "$first"
for f in CMakeLists.txt Plugin.cpp sources.cmake user/behaviours/WriteMark.cpp \
         user/conditions/MarkWrittenCondition.cpp; do
  [[ -f "$project/$f" ]] || fail "no $f"
done
grep -q 'KNOWTEAM_PLUGIN(generated::registerMarkPlugin);' "$project/Plugin.cpp" || fail "no KNOWTEAM_PLUGIN in Plugin.cpp"
grep -q "find_package(KnowTeam [0-9.]* EXACT REQUIRED" "$project/CMakeLists.txt" || fail "no find_package"
grep -q "HINTS \"$(realpath "$build")\"" "$project/CMakeLists.txt" || fail "no hint to $build"
grep -q 'knowteam_add_plugin(mark_plugin' "$project/CMakeLists.txt" || fail "no knowteam_add_plugin"

# Hand-written code: the behaviour writes its parameter to the world, the condition sees it.
cat > "$project/user/behaviours/WriteMark.cpp" <<'CPP'
#include "behaviours/WriteMark.hpp"

namespace generated {

void WriteMark::initialise(knowteam::engine::BehaviourContext& /*context*/) {}

void WriteMark::run(knowteam::engine::BehaviourContext& context) {
  context.world().set("mark", context.parameter("value", "no value"));
  context.succeed();
}

}  // namespace generated
CPP
cat > "$project/user/conditions/MarkWrittenCondition.cpp" <<'CPP'
#include "conditions/MarkWrittenCondition.hpp"

namespace generated {

bool MarkWrittenCondition::evaluate(const knowteam::engine::ConditionContext& context) {
  return context.world.has("mark");
}

}  // namespace generated
CPP
second=$("$knowteam" codegen "$plans" --out "$project" --plugin mark_plugin)
if grep -q '^created' <<<"$second"; then fail "the second run created files: $second"; fi
grep -q 'context.world.has("mark")' "$project/user/conditions/MarkWrittenCondition.cpp" || fail "user code overwritten"

# Built against this build folder, found through the hint alone.
"$cmake" -S "$project" -B "$work/build" -G Ninja -DCMAKE_CXX_FLAGS="-Wall -Wextra -Wpedantic -Werror" >"$work/configure.log" \
  || { cat "$work/configure.log"; fail "configure"; }
grep -q "^KnowTeam_DIR:PATH=$(realpath "$build")\$" "$work/build/CMakeCache.txt" || fail "KnowTeam not found in $build"
"$cmake" --build "$work/build" -j2
plugin="$work/build/libmark_plugin.so"
[[ -f "$plugin" ]] || fail "no $plugin"

out=$("$check" "$plans" Mark 5 "$plugin")
echo "$out"
grep -q '^loaded mark_plugin (KnowTeam ' <<<"$out" || fail "plugin not loaded"
grep -q '"mark":"from the plan"' <<<"$out" || fail "the behaviour did not run"

# Every symbol the plugins leave undefined (this one, and the fixture plugin that uses the
# knowledge base) is defined by the knowteam executable or a library it links, so dlopen(RTLD_NOW)
# in `knowteam agent` resolves them all: first as a list, then by the dynamic linker itself, with
# the plugins preloaded into the real executable and every symbol bound at start.
defined="$work/knowteam-symbols"
{
  nm -D --defined-only "$knowteam"
  ldd "$knowteam" | awk '/=> \// { print $3 } /^[ \t]*\// { print $1 }' | while read -r lib; do nm -D --defined-only "$lib"; done
} | awk '{ print $NF }' | sed 's/@.*//' | sort -u >"$defined"
for p in "$plugin" "$good"; do
  missing=$(nm -D --undefined-only "$p" | awk '$1 == "U" { print $2 }' | sed 's/@.*//' | sort -u \
            | comm -23 - "$defined" | grep -v '^_ITM_\|^__gmon_start__\|^_Jv_' || true)
  [[ -z "$missing" ]] || fail "symbols of $p the knowteam executable does not export: $(echo "$missing" | c++filt | head -20)"
done
LD_BIND_NOW=1 LD_PRELOAD="$plugin:$good" ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0" \
  "$knowteam" --version >"$work/preload.log" 2>&1 || { cat "$work/preload.log"; fail "the plugins do not bind in $knowteam"; }
echo "every undefined symbol of the plugins is in $knowteam"

# Against an installed KnowTeam: the plugin SDK component of this build.
"$cmake" --install "$build" --component plugin_sdk --prefix "$work/prefix" >/dev/null
config="$work/prefix/lib/cmake/KnowTeam"
[[ -f "$config/KnowTeamConfig.cmake" ]] || config=$(dirname "$(find "$work/prefix" -name KnowTeamConfig.cmake | head -n 1)")
[[ -f "$work/prefix/include/knowteam/agent/Plugin.hpp" ]] || fail "Plugin.hpp not installed"
[[ -f "$work/prefix/include/knowteam/agent/Version.hpp" ]] || fail "Version.hpp not installed"
"$cmake" -S "$project" -B "$work/build-installed" -G Ninja -DKnowTeam_DIR="$config" >"$work/configure-installed.log" \
  || { cat "$work/configure-installed.log"; fail "configure against the installed KnowTeam"; }
"$cmake" --build "$work/build-installed" -j2
if grep -q -- "$(realpath "$build")/libs/\|/libs/core/include" "$work/build-installed/build.ninja"; then
  fail "the installed package points into the build folder"
fi
out=$("$check" "$plans" Mark 5 "$work/build-installed/libmark_plugin.so")
grep -q '"mark":"from the plan"' <<<"$out" || fail "the plugin built against the installed KnowTeam did not run"
echo "ok: built against $build and against the installed $config, loaded, ran"
