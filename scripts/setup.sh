#!/usr/bin/env bash
# Idempotent set-up of everything KnowTeam's build, tests and benchmarks need on Debian 12.
# Second and later runs only check (a few seconds): apt-get runs only when something is missing.
#
#   scripts/setup.sh            install what is missing, then check versions
#   scripts/setup.sh --check    only check; exit 1 and list what is missing
#
# The clingo 5.4.1 headers are not in any binary package: they come from Debian's source package
# `gringo` and are cached in $KNOWTEAM_CACHE (default ~/.cache/knowteam), outside the source tree.
set -euo pipefail

check_only=0
[[ "${1:-}" == "--check" ]] && check_only=1

cache="${KNOWTEAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/knowteam}"
clingo_inc="$cache/clingo-5.4.1/include"

packages=(
  # build tools
  build-essential cmake ninja-build ccache pkg-config dpkg-dev git
  # libraries (DESIGN.md §4)
  gringo libzmq3-dev libpgm-dev cppzmq-dev capnproto libcapnp-dev libsqlite3-dev sqlite3
  nlohmann-json3-dev libcpp-httplib-dev libfmt-dev libcli11-dev zlib1g-dev
  # servicerobots: Tiled (TMX) maps are XML
  libtinyxml2-dev
  # kb: line editing and history in the `knowteam kb` shell
  libedit-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev clang-format clang-tidy
  # fuzzing: clang with libFuzzer and the sanitizer runtimes
  clang libclang-rt-14-dev
  # dialogue: sealed speech acts
  libsodium-dev
  # agent runtime: YAML configurations (agents, teams)
  libyaml-cpp-dev
  # agent runtime tests: team processes driven from Python
  python3
  # network tests: namespaces, veth, netem
  iproute2
  # studio: browser tests in Debian's chromium, driven by npm playwright-core
  chromium
  # commonsense: WordNet 3.0 database for `knowteam cn import-wordnet`
  wordnet-base
  # bench/net_rtt peers only (libs/net never links them): ROS 1 and Fast DDS
  libroscpp-dev libstd-msgs-dev python3-rosmaster libfastrtps-dev
  # bench/csp_* peer only: Ceres (least-squares baseline for the continuous CSP solver)
  libceres-dev
)

say() { printf 'setup: %s\n' "$*"; }
as_root() { if [[ $(id -u) -eq 0 ]]; then "$@"; else sudo "$@"; fi; }

missing_packages() {
  local p
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || echo "$p"
  done
}

has_deb_src() {
  grep -rqsE '^(deb-src[[:space:]].*bookworm|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/
}

headers_ok() { [[ -f "$clingo_inc/clingo.hh" && -f "$clingo_inc/clingo.h" ]]; }

mapfile -t missing < <(missing_packages)
# studio: Node.js and npm build the web app; Debian's packages only where no node is installed
# (a nodesource nodejs already brings npm and conflicts with Debian's npm package).
if ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

if (( check_only )); then
  status=0
  (( ${#missing[@]} )) && { say "missing Debian packages: ${missing[*]}"; status=1; }
  headers_ok || { say "missing clingo headers in $clingo_inc (run scripts/setup.sh)"; status=1; }
  (( status == 0 )) && say "everything is in place"
  exit $status
fi

need_update=0
if ! has_deb_src; then
  say "adding the bookworm deb-src entry (/etc/apt/sources.list.d/knowteam-deb-src.sources)"
  as_root tee /etc/apt/sources.list.d/knowteam-deb-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  need_update=1
fi
(( ${#missing[@]} )) && need_update=1
headers_ok || need_update=1

if (( need_update )); then
  say "apt-get update"
  as_root apt-get update -qq -o DPkg::Lock::Timeout=300
fi

if (( ${#missing[@]} )); then
  say "installing: ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends -o DPkg::Lock::Timeout=300 "${missing[@]}"
fi

if ! headers_ok; then
  say "fetching clingo headers from the gringo source package into $clingo_inc"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  (cd "$work" && apt-get source -qq gringo >/dev/null)
  src=$(find "$work" -maxdepth 1 -type d -name 'gringo-*' | head -n 1)
  [[ -n "$src" && -f "$src/libclingo/clingo.hh" ]] || { say "ERROR: apt-get source gringo gave no libclingo/clingo.hh"; exit 1; }
  mkdir -p "$clingo_inc"
  cp "$src/libclingo/clingo.h" "$src/libclingo/clingo.hh" "$clingo_inc/"
fi

# The Studio's web app (apps/studio/web): `npm ci` when the lockfile changed, then a vite build
# when a source is newer than the build. Quick when nothing changed.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/apps/studio/web"
if [[ -f "$web/package-lock.json" ]]; then
  stamp="$web/node_modules/.knowteam-package-lock.json"
  if [[ ! -f "$stamp" ]] || ! cmp -s "$web/package-lock.json" "$stamp"; then
    say "npm ci in apps/studio/web"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$web/package-lock.json" "$stamp"
  fi
  if [[ ! -f "$web/dist/index.html" ]] ||
     [[ -n "$(find "$web/src" "$web/index.html" "$web/package-lock.json" "$web/vite.config.ts" -newer "$web/dist/index.html" -print -quit)" ]]; then
    say "building the Studio web app"
    (cd "$web" && npm run build --silent)
  fi
fi

# Versions: say clearly what does not match.
problems=()
ver() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || true; }
[[ $(ver gringo) == 5.4.1* ]] || problems+=("gringo is $(ver gringo), KnowTeam needs 5.4.1 (Debian 12)")
grep -q 'CLINGO_VERSION "5.4.1"' "$clingo_inc/clingo.h" || problems+=("cached clingo.h in $clingo_inc is not 5.4.1")
cmake_ver=$(cmake --version | head -n1 | awk '{print $3}')
[[ $(printf '%s\n3.22\n' "$cmake_ver" | sort -V | head -n1) == 3.22 ]] || problems+=("cmake $cmake_ver is older than 3.22")
gcc_major=$(g++ -dumpversion | cut -d. -f1)
(( gcc_major >= 12 )) || problems+=("g++ $gcc_major is older than 12 (C++20)")
mapfile -t still < <(missing_packages)
(( ${#still[@]} )) && problems+=("still missing: ${still[*]}")

if (( ${#problems[@]} )); then
  for p in "${problems[@]}"; do say "ERROR: $p"; done
  exit 1
fi
say "ready: clingo $(ver gringo), cmake $cmake_ver, g++ $(g++ -dumpversion), headers in $clingo_inc"
