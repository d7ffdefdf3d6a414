"""The tidy-up team (examples/teams/tidyup) as three real `knowteam agent` processes over tcp.

Used by the multi-process tests of this folder (CTest label `agent`). A Team copies the example's
plans, kb and keys into a fresh temporary folder, writes the three agents' configurations there
(free loopback ports, journals in the folder, the in-tree plugin, a short agent timeout), starts
the agents with `--report`, reads their output on threads and answers questions about their
latest `state {json}` reports. Every wait is a bounded poll on a condition; nothing sleeps to
"let things happen". Team.close() kills every process it started, whatever happened.

Python 3 and its standard library only.
"""

import collections
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

# How long any one wait may take. Generous: the tests run on a loaded 2-core machine beside others.
DEADLINE = float(os.environ.get("KNOWTEAM_TEAM_TEST_DEADLINE", "60"))
REPORT_SECONDS = "0.2"
AGENT_TIMEOUT_SECONDS = 1
ANNOUNCE_PERIOD_SECONDS = 0.2
# The example's robots: name -> has the capability `arm` (role Carrier; otherwise Scout).
ROBOTS = {"alpha": True, "beta": True, "gamma": False}
ROLE = {True: "Carrier", False: "Scout"}
TAIL_LINES = 40


class TestFailure(Exception):
    pass


def log(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def free_ports(count):
    """`count` distinct loopback ports that were free a moment ago (bound to port 0, closed)."""
    sockets = []
    try:
        for _ in range(count):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.bind(("127.0.0.1", 0))
            sockets.append(s)
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def task_of(state):
    """The task of the agent's top-level plan in its snapshot (None before it has one)."""
    root = (state.get("plan") or {}).get("root")
    if not isinstance(root, dict):
        return None
    return root.get("task")


def yaml_scalar(value):
    # A JSON string or number is a YAML 1.2 flow scalar.
    return json.dumps(value)


class AgentProcess:
    """One run of `knowteam agent`: its process and what it printed so far."""

    def __init__(self, team, name, run):
        self.team = team
        self.name = name
        self.run = run  # 1 for the first start, 2 for the restart, ...
        self.tail = collections.deque(maxlen=TAIL_LINES)
        self.stdout_lines = []  # every stdout line that is no state report
        self.state = None  # the latest state report
        self.reports = 0
        self.bad_reports = 0
        self.announced = None  # the `agent NAME (id N) listening...` line
        self.id = None
        self.carry_without_arm = None  # a report in which an armless agent held Carry
        self.threads = []
        command = [team.knowteam, "agent", "--config", team.config_path(name),
                   "--report", REPORT_SECONDS]
        self.proc = subprocess.Popen(command, cwd=team.folder, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     bufsize=1, errors="replace")
        for stream, kind in ((self.proc.stdout, "out"), (self.proc.stderr, "err")):
            t = threading.Thread(target=self._read, args=(stream, kind),
                                 name=f"{name}#{run}-{kind}", daemon=True)
            t.start()
            self.threads.append(t)

    def _read(self, stream, kind):
        try:
            for line in stream:
                line = line.rstrip("\n")
                with self.team.cond:
                    self.tail.append(f"{kind}: {line}")
                    if kind == "out":
                        self._stdout(line)
                    self.team.cond.notify_all()
        finally:
            stream.close()
            with self.team.cond:
                self.team.cond.notify_all()

    def _stdout(self, line):
        if line.startswith("state "):
            try:
                state = json.loads(line[len("state "):])
            except ValueError:
                self.bad_reports += 1
                return
            self.state = state
            self.reports += 1
            if task_of(state) == "Carry" and not ROBOTS[self.name] and self.carry_without_arm is None:
                self.carry_without_arm = line
            return
        self.stdout_lines.append(line)
        if line.startswith(f"agent {self.name} (id ") and " listening" in line:
            self.announced = line
            self.id = int(line.split("(id ", 1)[1].split(")", 1)[0])

    def alive(self):
        return self.proc.poll() is None

    def output(self):
        return "\n".join(self.stdout_lines)

    def finished_reading(self, timeout):
        end = time.monotonic() + timeout
        for t in self.threads:
            t.join(max(0.0, end - time.monotonic()))
        return not any(t.is_alive() for t in self.threads)

    def kill(self):
        if self.proc.poll() is None:
            try:
                self.proc.kill()
            except ProcessLookupError:
                pass
        try:
            self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            pass

    def describe(self):
        rc = self.proc.poll()
        status = "running" if rc is None else f"exited with {rc}"
        lines = [f"--- {self.name} (run {self.run}, pid {self.proc.pid}, {status}, "
                 f"{self.reports} reports): last {len(self.tail)} lines"]
        for line in self.tail:
            lines.append("  " + (line if len(line) <= 600 else line[:600] + " ..."))
        return "\n".join(lines)


class Team:
    """The three robots in a temporary folder. Use as a context manager: leaving it kills every
    process that is still running and removes the folder (kept on failure with
    KNOWTEAM_TEAM_TEST_KEEP=1)."""

    def __init__(self, knowteam, plugin, example):
        self.knowteam = os.path.abspath(knowteam)
        self.plugin = os.path.abspath(plugin)
        self.example = os.path.abspath(example)
        for path in (self.knowteam, self.plugin, self.example):
            if not os.path.exists(path):
                raise TestFailure(f"{path} does not exist")
        self.cond = threading.Condition()
        self.folder = tempfile.mkdtemp(prefix="knowteam-team-")
        for part in ("plans", "kb", "keys"):
            shutil.copytree(os.path.join(self.example, part), os.path.join(self.folder, part))
        os.makedirs(os.path.join(self.folder, "state"))
        self.addresses = {}  # name -> {"team", "inbox", "outbox"}
        self.agents = {}  # name -> the latest AgentProcess
        self.runs = []  # every AgentProcess ever started
        self.ids = {}  # name -> agent id (from the announcement)
        self.failed = False

    # -- context ---------------------------------------------------------------------------
    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if kind is not None:
            self.failed = True
            self.dump(f"FAILED: {value!r}" if not isinstance(value, TestFailure) else
                      f"FAILED: {value}")
        self.close()
        return False

    def close(self):
        for a in self.runs:
            a.kill()
        for a in self.runs:
            a.finished_reading(10)
        if self.failed and os.environ.get("KNOWTEAM_TEAM_TEST_KEEP"):
            log(f"kept {self.folder}")
        else:
            shutil.rmtree(self.folder, ignore_errors=True)

    def dump(self, headline):
        with self.cond:
            text = "\n".join(a.describe() for a in self.runs)
        print(f"{headline}\n{text}", file=sys.stderr, flush=True)

    # -- configuration ---------------------------------------------------------------------
    def config_path(self, name):
        return os.path.join(self.folder, f"{name}.yaml")

    def assign_ports(self):
        ports = free_ports(3 * len(ROBOTS))
        for i, name in enumerate(ROBOTS):
            team, inbox, outbox = ports[3 * i:3 * i + 3]
            self.addresses[name] = {"team": f"tcp://127.0.0.1:{team}",
                                    "inbox": f"tcp://127.0.0.1:{inbox}",
                                    "outbox": f"tcp://127.0.0.1:{outbox}"}

    def write_configs(self):
        for name, arm in ROBOTS.items():
            peers = [self.addresses[n]["team"] for n in ROBOTS if n != name]
            capabilities = '{arm: "yes"}' if arm else "{}"
            text = f"""# {name}: written by {os.path.basename(__file__)} for one test run
identity: keys/{name}.id
journal: state/{name}.journal
programs: [kb/tidy.lp]
plugins: [{yaml_scalar(self.plugin)}]

plans:
  folders: plans
  master: Tidy
  frequency: 10
  capabilities: {capabilities}

network:
  bind: [{yaml_scalar(self.addresses[name]["team"])}]
  peers: [{", ".join(yaml_scalar(p) for p in peers)}]
  agentTimeoutSeconds: {AGENT_TIMEOUT_SECONDS}
  announcePeriodSeconds: {ANNOUNCE_PERIOD_SECONDS}

inbox: {yaml_scalar(self.addresses[name]["inbox"])}
outbox: {yaml_scalar(self.addresses[name]["outbox"])}
peers:
  - {{identity: keys/alice.pub, role: human}}
teachers: [alice]

worldModel:
  buffers:
    - {{name: position, capacity: 4}}
    - {{name: sightings, capacity: 32, maxAgeSeconds: 10}}
    - {{name: delivered, capacity: 8}}
  nodes:
    - name: eyes
      type: watcher
      inputs: [position]
      outputs: [sightings]
      params:
        things: {{cup1: bedroom, cup2: kitchen, book1: hall}}
    - {{name: seen, type: external, buffer: sightings, key: thing, atom: "seen({{thing}},{{room}})"}}
    - {{name: done, type: external, buffer: delivered, key: thing, atom: "delivered({{thing}})"}}
    - {{name: wanted, type: external, buffer: commands, key: number, atom: "wanted({{thing}},{{to}})"}}
"""
            with open(self.config_path(name), "w", encoding="utf-8") as f:
                f.write(text)

    # -- processes -------------------------------------------------------------------------
    def _spawn(self, name):
        with self.cond:
            run = 1 + sum(1 for a in self.runs if a.name == name)
            a = AgentProcess(self, name, run)
            self.runs.append(a)
            self.agents[name] = a
        return a

    def _wait_announced(self, agents):
        """Waits until each of `agents` announced itself or exited. True: all announced."""
        def settled():
            return all(a.announced is not None or not a.alive() for a in agents)
        self.wait_for("the agents to announce themselves", settled, check=())
        return all(a.announced is not None and a.alive() for a in agents)

    @staticmethod
    def _bind_collision(agent):
        agent.finished_reading(10)
        return any("cannot bind" in line for line in agent.tail)

    def start_all(self, fresh=True, attempts=5):
        """Starts the three agents. fresh: on new free ports with empty journals (retried on a
        port collision); otherwise with the configurations and journals they have."""
        for attempt in range(1, attempts + 1):
            if fresh:
                self.assign_ports()
                self.write_configs()
                state = os.path.join(self.folder, "state")
                for f in os.listdir(state):
                    os.remove(os.path.join(state, f))
            started = [self._spawn(name) for name in ROBOTS]
            if self._wait_announced(started):
                self._learn_ids(started)
                log("started " + ", ".join(f"{a.name} (pid {a.proc.pid})" for a in started))
                return
            collided = [a for a in started if not a.alive() and self._bind_collision(a)]
            for a in started:
                a.kill()
            if not collided:
                raise TestFailure("an agent exited at its start:\n" +
                                  "\n".join(a.describe() for a in started if not a.alive()))
            log(f"port collision at attempt {attempt} ({', '.join(a.name for a in collided)}); "
                + ("new ports" if fresh else "waiting for the ports"))
            if not fresh:
                self.wait_for("the agents' ports to be free",
                              lambda: all(self._ports_free(n) for n in ROBOTS), check=())
        raise TestFailure(f"no free ports after {attempts} attempts")

    def restart(self, name, attempts=5):
        """Starts `name` again with the same configuration (and journal)."""
        for attempt in range(1, attempts + 1):
            a = self._spawn(name)
            if self._wait_announced([a]):
                self._learn_ids([a])
                log(f"restarted {name} (pid {a.proc.pid}): {a.announced}")
                return a
            if not self._bind_collision(a):
                raise TestFailure(f"{name} exited at its restart:\n{a.describe()}")
            log(f"{name}: its port is taken at restart attempt {attempt}; waiting for it")
            self.wait_for(f"{name}'s ports to be free", lambda: self._ports_free(name), check=())
        raise TestFailure(f"{name} could not bind its ports after {attempts} attempts")

    def _ports_free(self, name):
        for address in self.addresses[name].values():
            port = int(address.rsplit(":", 1)[1])
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            try:
                s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as ZeroMQ binds
                s.bind(("127.0.0.1", port))
            except OSError:
                return False
            finally:
                s.close()
        return True

    def _learn_ids(self, agents):
        for a in agents:
            known = self.ids.get(a.name)
            if known is not None and known != a.id:
                raise TestFailure(f"{a.name} announced id {a.id}, before {known}")
            self.ids[a.name] = a.id

    def kill(self, name):
        """SIGKILL: the agent has no chance to say goodbye or flush anything."""
        a = self.agents[name]
        os.kill(a.proc.pid, signal.SIGKILL)
        try:
            rc = a.proc.wait(timeout=DEADLINE)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"{name} did not die of SIGKILL within {DEADLINE:g} s")
        log(f"killed {name} (pid {a.proc.pid}) with SIGKILL: {rc}")

    def interrupt(self, name):
        """SIGINT: the agent must stop, say so, and exit with 0."""
        a = self.agents[name]
        a.proc.send_signal(signal.SIGINT)
        try:
            rc = a.proc.wait(timeout=DEADLINE)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"{name} did not end within {DEADLINE:g} s of SIGINT")
        if not a.finished_reading(DEADLINE):
            raise TestFailure(f"{name}'s output did not end within {DEADLINE:g} s of its exit")
        if rc != 0:
            raise TestFailure(f"{name} exited with {rc} after SIGINT, not 0")
        if f"agent {name} stopped" not in a.stdout_lines:
            raise TestFailure(f"{name} did not print 'agent {name} stopped' after SIGINT")
        log(f"{name} stopped on SIGINT: exit 0, 'agent {name} stopped'")

    def running(self):
        return [name for name, a in self.agents.items() if a.alive()]

    # -- teaching --------------------------------------------------------------------------
    def _teach(self, name, act, text):
        address = self.addresses[name]
        command = [self.knowteam, "teach", "--identity", "keys/alice.id",
                   "--to", f"keys/{name}.pub", "--inbox", address["inbox"],
                   "--outbox", address["outbox"], "--timeout", str(int(DEADLINE)), act, text]
        try:
            r = subprocess.run(command, cwd=self.folder, stdin=subprocess.DEVNULL,
                               capture_output=True, text=True, timeout=2 * DEADLINE + 30)
        except subprocess.TimeoutExpired:
            raise TestFailure(f"knowteam teach {name} {act} {text!r} did not end")
        if r.returncode != 0:
            raise TestFailure(f"knowteam teach {name} {act} {text!r}: exit {r.returncode}\n"
                              f"stdout: {r.stdout}\nstderr: {r.stderr}")
        return r.stdout

    def teach(self, name, text):
        """alice teaches `name` an Inform with the real CLI (`knowteam teach`)."""
        out = self._teach(name, "inform", text)
        if "accepted" not in out:
            raise TestFailure(f"{name} did not accept {text!r}: {out}")
        log(f"taught {name} {text!r}: {out.strip()}")

    def knows(self, name, fact):
        """alice asks `name` (a Query with `knowteam teach`) whether `fact` (an atom, e.g.
        `belongs(cup1, kitchen).`) holds in all its models; TestFailure if not."""
        atom = fact.strip().rstrip(".").replace(" ", "")
        out = self._teach(name, "query", atom)
        known = [line for line in out.splitlines() if line.startswith("in all models:")]
        if not known or atom not in known[0].replace(" ", ""):
            raise TestFailure(f"{name} does not know {atom}: {out}")
        log(f"{name} knows {atom}")

    # -- waiting ---------------------------------------------------------------------------
    def wait_for(self, what, predicate, deadline=DEADLINE, check=None):
        """Polls `predicate` (called with the lock held) whenever an agent prints something, at
        least twice a second, until it returns something true (returned) or `deadline` seconds
        passed (TestFailure). `check`: the names of agents that must keep running meanwhile
        (default: every agent that runs now)."""
        end = time.monotonic() + deadline
        with self.cond:
            must_run = self.running() if check is None else list(check)
            while True:
                self._check(must_run)
                result = predicate()
                if result:
                    return result
                left = end - time.monotonic()
                if left <= 0:
                    raise TestFailure(f"waited {deadline:g} s in vain for {what}\n"
                                      f"latest reports: {self.summary()}")
                self.cond.wait(min(left, 0.5))

    def _check(self, must_run):
        for name in must_run:
            a = self.agents[name]
            if not a.alive():
                raise TestFailure(f"{name} exited unexpectedly with {a.proc.poll()}")
        for a in self.runs:
            if a.carry_without_arm is not None:
                raise TestFailure(f"{a.name} has no arm but holds Carry: {a.carry_without_arm}")

    def wait_stable(self, what, predicate, names, rounds=3, deadline=DEADLINE):
        """Like wait_for, but the predicate must give the same answer while each of `names` sends
        `rounds` more reports (the agents' reports are not simultaneous)."""
        mark = {}

        def stable():
            result = predicate()
            counts = {n: self.agents[n].reports for n in names}
            if not result:
                mark.clear()
                return None
            if mark.get("result") != result:
                mark["result"], mark["counts"] = result, counts
                return None
            if all(counts[n] >= mark["counts"][n] + rounds for n in names):
                return result
            return None

        return self.wait_for(what, stable, deadline)

    def summary(self):
        parts = []
        for name, a in self.agents.items():
            s = a.state
            if s is None:
                parts.append(f"{name}: no report")
                continue
            team = sorted(self.name_of(i) for i in s.get("team", []))
            parts.append(f"{name}: task {task_of(s)}, role {s.get('role')}, team {team}, "
                         f"taught {s.get('taught')}, cycles {s.get('cycles')}")
        return "; ".join(parts)

    def name_of(self, agent_id):
        for name, i in self.ids.items():
            if i == agent_id:
                return name
        return str(agent_id)

    # -- the questions the tests ask -------------------------------------------------------
    def allocation(self, names, extra=None):
        """With the lock held: if each of `names` reports a team of exactly `names`, its own role
        (Carrier with an arm, Scout without), and together exactly one of them holds Carry (one
        with an arm) and the others Patrol, the allocation {name: task}; otherwise None.
        `extra(name, state)` may add a condition on each report."""
        ids = sorted(self.ids[n] for n in names)
        tasks = {}
        for n in names:
            s = self.agents[n].state
            if s is None or sorted(s.get("team", [])) != ids:
                return None
            if s.get("role") != ROLE[ROBOTS[n]]:
                return None
            if extra is not None and not extra(n, s):
                return None
            tasks[n] = task_of(s)
        carriers = [n for n, t in tasks.items() if t == "Carry"]
        if len(carriers) != 1 or not ROBOTS[carriers[0]]:
            return None
        if any(t != "Patrol" for n, t in tasks.items() if n != carriers[0]):
            return None
        return tuple(sorted(tasks.items()))

    def wait_allocation(self, what, names, extra=None):
        allocation = self.wait_stable(what, lambda: self.allocation(names, extra), names)
        log(f"{what}: " + ", ".join(f"{n} {t}" for n, t in allocation))
        return dict(allocation)


def main(scenario):
    """Runs scenario(team) with the command line's knowteam, plugin and example folder; exit 0
    when it passes, 1 when it fails."""
    if len(sys.argv) != 4:
        print(f"usage: {sys.argv[0]} KNOWTEAM LIBTIDYUP EXAMPLE_FOLDER", file=sys.stderr)
        return 2

    def stop(signum, frame):
        raise KeyboardInterrupt(f"signal {signum}")

    for s in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, stop)
    started = time.monotonic()
    try:
        with Team(*sys.argv[1:]) as team:
            scenario(team)
    except (TestFailure, KeyboardInterrupt) as e:
        print(f"FAIL after {time.monotonic() - started:.1f} s: {e}", file=sys.stderr, flush=True)
        return 1
    log(f"PASS in {time.monotonic() - started:.1f} s")
    return 0
