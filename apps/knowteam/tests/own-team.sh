#!/usr/bin/env bash
# cli.own_team: the user guide's chapter "Build your own team" (docs/USER_GUIDE.md), run as it is
# written, in an empty temporary folder, in one shell (the reader's terminal).
#
#   own-team.sh KNOWTEAM BUILD_FOLDER [GUIDE]
#
# The chapter's script is its fenced blocks marked with an HTML comment on the line before them
# (invisible when the guide is rendered); blocks without a mark are not run:
#
#   <!-- own-team: file PATH -->  the block is a file the reader saves: written to PATH, relative to
#                                 the shell's current folder
#   <!-- own-team: run -->        each `$ ` line is a command (a line ending in \ goes on), run in
#                                 the shell, which must exit with 0; the lines after it are what it
#                                 prints: each must match a line of its output, in this order
#   <!-- own-team: launch -->     the block's `$ ` line starts the team: run in the background, its
#                                 output into a log; the lines after it must all appear in the log
#                                 (in any order: the agents' lines interleave), waited for
#   <!-- own-team: log -->        lines that must all appear in the team's log, waited for
#   <!-- own-team: stop -->       (no block) Ctrl-C: SIGINT to the launcher, which must end with 0
#
# Printed lines match with `...` standing for anything. What differs from run to run may differ:
# times (`#12 t=3.500s`, `2026-01-01 12:00:00.000`), pids, numbers of ten digits or more (ids of
# speech acts), the width of runs of spaces. The loopback ports the chapter uses
# (127.0.0.1:PORT) are kept when they are free and replaced by free ones when not.
#
# `knowteam` is the binary given, first on PATH; KNOWTEAM_BUILD is the build folder (the chapter
# builds its plugin with -DKnowTeam_DIR="$KNOWTEAM_BUILD"). Every wait is bounded; the team and
# the shell are stopped on every exit; on a failure the shell's transcript and the team's log
# are printed. OWN_TEAM_KEEP=1 keeps the temporary folder.
set -uo pipefail
export LC_ALL=C
knowteam=$(realpath "$1")
build=$(realpath "$2")
guide=${3:-$(dirname "$(realpath "$0")")/../../../docs/USER_GUIDE.md}
guide=$(realpath "$guide")
chapter="Build your own team"
command_seconds=900      # one command (the plugin's build is the longest)
team_seconds=90          # the team coming up, a greeting appearing in the log
stop_seconds=60          # the launcher ending after Ctrl-C (its grace period is 5 s)

work=$(mktemp -d "${TMPDIR:-/tmp}/own-team.XXXXXX")
terminal=""
launcher=""
failed=1
started=$SECONDS

log() { echo "own-team: $*"; }

cleanup() {
  if [[ -n $launcher ]] && kill -0 "$launcher" 2>/dev/null; then
    kill -INT "$launcher" 2>/dev/null
    for _ in $(seq 100); do kill -0 "$launcher" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$launcher" 2>/dev/null  # its agents die with it (PR_SET_PDEATHSIG)
  fi
  exec 7>&-  # the shell reads the end of its input and exits
  if [[ -n $terminal ]]; then
    for _ in $(seq 50); do kill -0 "$terminal" 2>/dev/null || break; sleep 0.1; done
    kill -KILL -- "-$terminal" 2>/dev/null
  fi
  wait 2>/dev/null
  if ((failed)); then
    echo "===== the shell's transcript ($work/terminal.out)"
    cat "$work/terminal.out" 2>/dev/null
    echo "===== the team's log ($work/launch.log)"
    cat "$work/launch.log" 2>/dev/null || echo "(no log)"
    echo "====="
  fi
  if [[ ${OWN_TEAM_KEEP:-0} == 1 ]]; then
    echo "kept $work"
  else
    rm -rf "$work"
  fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() { log "FAIL: $*"; exit 1; }

# --- the chapter's script --------------------------------------------------------------------
# One step a record in $work/steps: `@@step KIND ARGUMENTS`, the block's lines, `@@end`.
awk -v chapter="## $chapter" '
  $0 == chapter { inside = 1; next }
  !inside { next }
  fence { if ($0 ~ /^```/) { print "@@end"; fence = 0 } else print; next }
  other { if ($0 ~ /^```/) other = 0; next }
  /^## / { inside = 0; next }
  /^<!-- own-team: .* -->$/ {
    if (mark != "") { print "mark without a block: " mark > "/dev/stderr"; exit 3 }
    mark = $0; sub(/^<!-- own-team: /, "", mark); sub(/ -->$/, "", mark)
    if (mark == "stop") { print "@@step stop"; print "@@end"; mark = "" }
    next
  }
  mark != "" && /^```/ { print "@@step " mark; fence = 1; mark = ""; next }
  mark != "" && /[^ ]/ { print "mark without a block: " mark > "/dev/stderr"; exit 3 }
  /^```/ { other = 1 }
  END { if (fence) { print "unterminated block" > "/dev/stderr"; exit 3 } }
' "$guide" >"$work/steps" || fail "cannot read the chapter's script from $guide"
steps=$(grep -c '^@@step ' "$work/steps")
((steps > 0)) || fail "no chapter '$chapter' with marked blocks in $guide"

# Ports: those taken are replaced by free ones, everywhere in the script.
port_taken() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
mapfile -t ports < <(grep -oE '127\.0\.0\.1:[0-9]{4,5}' "$work/steps" | cut -d: -f2 | sort -u)
for port in "${ports[@]}"; do
  if port_taken "$port"; then
    for _ in $(seq 200); do
      candidate=$((20000 + RANDOM % 12000))  # below the ephemeral ports (32768 on)
      grep -q "127\.0\.0\.1:$candidate\b" "$work/steps" || port_taken "$candidate" || break
    done
    log "port $port is taken: using $candidate"
    sed -i -E "s/127\.0\.0\.1:$port\b/127.0.0.1:$candidate/g" "$work/steps"
  fi
done

# A printed line of the guide as an extended regular expression for a whole line of output.
pattern_of() {
  local p
  p=$(printf '%s\n' "$1" | sed -E \
    -e 's/[[:space:]]+$//' \
    -e 's/[0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}/\x01D/g' \
    -e 's/#[0-9]+ t=[0-9.]+s/\x01T/g' \
    -e 's/\(pid [0-9]+\)/\x01P/g' \
    -e 's/[0-9]{10,}/\x01N/g' \
    -e 's/\.\.\./\x01W/g' \
    -e 's/[]*+?^$(){}|.\[]/\\&/g' \
    -e 's/ {2,}/\x01S/g' \
    -e 's/\x01D/[0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2}:[0-9]{2}\\.[0-9]{3}/g' \
    -e 's/\x01T/#[0-9]+ t=[0-9.]+s/g' \
    -e 's/\x01P/\\(pid [0-9]+\\)/g' \
    -e 's/\x01N/[0-9]+/g' \
    -e 's/\x01W/.*/g' \
    -e 's/\x01S/ +/g')
  printf '^%s *$' "$p"
}

# --- the shell -------------------------------------------------------------------------------
mkdir "$work/bin" "$work/reader"
ln -s "$knowteam" "$work/bin/knowteam"
mkfifo "$work/terminal.in"
: >"$work/terminal.out"
(
  cd "$work/reader" || exit 1
  export PATH="$work/bin:$PATH" KNOWTEAM_BUILD="$build"
  exec setsid bash --norc --noprofile <"$work/terminal.in" >"$work/terminal.out" 2>&1
) &
terminal=$!
exec 7>"$work/terminal.in"
count=0

# Sends one command to the shell and waits (bounded) until it is done: its output in $output,
# its exit status in $result (for `launch`: the launcher's pid).
shell() {
  local text=$1 seconds=$2 marker line
  count=$((count + 1))
  marker="@@own-team-$count"
  local from
  from=$(stat -c %s "$work/terminal.out")
  # The marker on a line of its own, also after output without a last newline.
  printf '{\n%s\n} </dev/null\nprintf "\\n%s %%s\\n" "$%s"\n' "$text" "$marker" "${3:-?}" >&7
  local deadline=$((SECONDS + seconds))
  until line=$(grep -a "^$marker " "$work/terminal.out"); do
    ((SECONDS < deadline)) || fail "no end of '$text' within $seconds s"
    kill -0 "$terminal" 2>/dev/null || fail "the shell ended during '$text'"
    sleep 0.2
  done
  result=${line#"$marker "}
  output=$(tail -c +$((from + 1)) "$work/terminal.out" | grep -av "^$marker ")
}

# Every line of $1 (a block's printed lines) in $output, in order.
check_output() {
  local expected=$1 what=$2 re line found
  local -a lines
  mapfile -t lines <<<"$output"
  local at=0
  while IFS= read -r line; do
    [[ -z ${line// /} || $line =~ ^[[:space:]]*\.\.\.[[:space:]]*$ ]] && continue
    re=$(pattern_of "$line")
    found=0
    while ((at < ${#lines[@]})); do
      if [[ ${lines[at]} =~ $re ]]; then found=1; at=$((at + 1)); break; fi
      at=$((at + 1))
    done
    ((found)) || { printf '%s\n' "$output"; fail "$what: no line '$line' (in order) in its output above"; }
  done <<<"$expected"
}

# Every line of $1 in the team's log, in any order, waited for.
wait_for_log() {
  local expected=$1 what=$2 line re missing
  local deadline=$((SECONDS + team_seconds))
  while :; do
    missing=""
    while IFS= read -r line; do
      [[ -z ${line// /} || $line =~ ^[[:space:]]*\.\.\.[[:space:]]*$ ]] && continue
      re=$(pattern_of "$line")
      grep -aEq -- "$re" "$work/launch.log" || { missing=$line; break; }
    done <<<"$expected"
    [[ -z $missing ]] && return 0
    ((SECONDS < deadline)) || fail "$what: no line '$missing' in the team's log within $team_seconds s"
    [[ -n $launcher ]] && ! kill -0 "$launcher" 2>/dev/null \
      && fail "$what: the launcher ended; no line '$missing' in the team's log"
    sleep 0.2
  done
}

# Splits a block into commands (`$ ` lines and their continuations) and what each prints;
# calls $1 COMMAND PRINTED for each.
each_command() {
  local handler=$1 block=$2 line cmd="" printed="" continued=0
  while IFS= read -r line; do
    if ((continued)); then
      cmd+=$'\n'$line
      [[ $line == *\\ ]] || continued=0
    elif [[ $line == '$ '* ]]; then
      [[ -n $cmd ]] && "$handler" "$cmd" "$printed"
      cmd=${line#'$ '} printed=""
      [[ $line == *\\ ]] && continued=1
    elif [[ -n $cmd ]]; then
      printed+=$line$'\n'
    else
      fail "a line before the block's first command: '$line'"
    fi
  done <<<"$block"
  [[ -n $cmd ]] && "$handler" "$cmd" "$printed"
}

run_command() {
  log "\$ $1"
  shell "$1" "$command_seconds"
  [[ $result == 0 ]] || { printf '%s\n' "$output"; fail "'$1' exited with $result"; }
  check_output "$2" "'$1'"
}

launch_command() {
  [[ -z $launcher ]] || fail "a second launch"
  [[ $1 != *'#'* && $1 != *$'\n'* ]] || fail "the launch command must be one line without a comment: '$1'"
  log "\$ $1 (in the background, its output into launch.log)"
  shell "$1 >\"$work/launch.log\" 2>&1 &" 10 '!'
  launcher=$result
  [[ $launcher =~ ^[0-9]+$ ]] || fail "no launcher pid: '$launcher'"
  wait_for_log "$2" "'$1'"
  log "the team is up, $((SECONDS - started)) s into the test"
}

# --- the chapter, step by step ---------------------------------------------------------------
kind="" args="" block=""
while IFS= read -r line; do
  if [[ $line == '@@step '* ]]; then
    read -r kind args <<<"${line#'@@step '}"
    block=""
    continue
  fi
  if [[ $line != '@@end' ]]; then
    block+=$line$'\n'
    continue
  fi
  block=${block%$'\n'}
  case $kind in
    file)
      [[ -n $args && $args != /* && $args != *..* ]] || fail "bad file name '$args'"
      log "save $args"
      shell "mkdir -p \"\$(dirname '$args')\" && cat >'$args' <<'@@OWN_TEAM_FILE'
$block
@@OWN_TEAM_FILE" 10
      [[ $result == 0 ]] || { printf '%s\n' "$output"; fail "cannot write $args"; }
      ;;
    run) each_command run_command "$block" ;;
    launch) each_command launch_command "$block" ;;
    log)
      log "the team's log shows the lines of the guide"
      wait_for_log "$block" "log"
      ;;
    stop)
      [[ -n $launcher ]] || fail "stop before launch"
      log "Ctrl-C: SIGINT to the launcher (pid $launcher)"
      kill -INT "$launcher" || fail "the launcher is gone"
      shell "wait $launcher" "$stop_seconds" '?'
      [[ $result == 0 ]] || fail "the launcher ended with $result after SIGINT, not 0"
      launcher=""
      ;;
    *) fail "unknown mark '$kind'" ;;
  esac
done <"$work/steps"

[[ -z $launcher ]] || fail "the chapter leaves the team running"
# What the chapter says besides its printed lines: each guest is greeted once.
greetings=$(grep -ac 'says: Good evening' "$work/launch.log")
[[ $greetings == 1 ]] || fail "$greetings greetings in the team's log, not 1"
failed=0
log "PASS: $steps steps of the chapter in $((SECONDS - started)) s"
