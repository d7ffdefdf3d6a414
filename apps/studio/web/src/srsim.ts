// The service-robot control panel (issue 11, thesis §11.2.1): the simulator's map with robots,
// humans, cups and doors, drawn on a canvas and updated live from /api/srsim/events; each
// robot's engine (role, plan, state, task) from the live monitor; a line for commands and
// speech acts to the simulator. Counts are mirrored in data-* attributes of #srsim for tests.
import { api, el, say, type Json } from "./api";

const ROOM_COLOURS: Record<string, string> = {
  kitchen: "#fff3c4", workroom: "#dde9ff", floor: "#ffffff", bathroom: "#e0f4f1",
  storeroom: "#eee6dc", conference_room: "#f1e4ff", reception: "#ffe7e0",
};
const CUP_COLOURS: Record<string, string> = { blue: "#1e63d6", red: "#d62828", yellow: "#e6b800" };

export class ServiceRobotPanel {
  private readonly root = el("div", { class: "srsim", id: "srsim" });
  private readonly canvas = el("canvas", { id: "sr-canvas" });
  private readonly status = el("div", { id: "sr-status", text: "connecting…" });
  private readonly agents = el("table", { id: "sr-agents" });
  private readonly tasks = el("ul", { id: "sr-tasks" });
  private readonly log = el("ul", { id: "sr-log" });
  private readonly input = el("input", { id: "sr-command", placeholder: "task | teach ASP | spawn 1 [x y] | move 1 up | open 1 DOOR | pickup 1 CUP | putdown 1 x y | say robot1 command|inform|query ...", size: "60" });
  private readonly result = el("div", { id: "sr-result" });
  private readonly startButton = el("button", { id: "sr-start", text: "Start" });
  private readonly stopButton = el("button", { id: "sr-stop", text: "Stop" });
  private readonly runHint = el("p", { class: "hint", id: "sr-run-hint" });
  private map: Json = null;
  private world: Json = null;
  private engines: Json[] = [];
  private updates = 0;

  constructor(host: HTMLElement) {
    const send = el("button", { id: "sr-send", text: "Send" });
    send.addEventListener("click", () => void this.send());
    this.input.addEventListener("keydown", (e) => { if (e.key === "Enter") void this.send(); });
    const task = el("button", { id: "sr-give-task", text: "Give a task" });
    task.addEventListener("click", () => { this.input.value = "task"; void this.send(); });
    this.startButton.addEventListener("click", () => void this.run(true));
    this.stopButton.addEventListener("click", () => void this.run(false));
    host.append(this.root);
    this.root.append(
      el("section", { class: "grow" }, this.status, el("div", { class: "sr-map" }, this.canvas),
        el("div", { class: "sr-commands" }, this.input, send, task, this.startButton, this.stopButton), this.result,
        this.runHint),
      el("section", {}, el("h3", { text: "Robots and humans" }), this.agents,
        el("h3", { text: "Open tasks" }), this.tasks, el("h3", { text: "What happened" }), this.log));
  }

  async start(): Promise<void> {
    const info = await api.info();
    if (!info.srsim) {
      this.status.textContent = "no simulator: start the Studio with --srsim-map MAP --srsim-connect ADDR --srsim-commands ADDR";
      return;
    }
    this.showRunning(info.srsimControl ? Boolean(info.srsimRunning) : null);
    this.map = await api.srsimMap();
    const events = new EventSource("/api/srsim/events");
    events.onmessage = (e) => this.show(JSON.parse(e.data));
    events.onerror = () => (this.status.textContent = "event stream interrupted; reconnecting…");
    const monitor = new EventSource("/api/monitor/events");
    monitor.onmessage = (e) => { this.engines = JSON.parse(e.data).agents ?? []; if (this.world) this.show(this.world); };
  }

  private async send(): Promise<void> {
    const line = this.input.value.trim();
    try {
      const r = await api.srsimCommand(line);
      if (r.to !== undefined) {
        // A speech act to a robot agent (say NAME ...): its reply.
        const answer = r.inAll !== undefined ? ` in all models: ${(r.inAll as string[]).join(" ") || "(none)"}` : "";
        this.result.textContent = `${r.to}: ${r.accepted ? "accepted" : "refused"}${r.reason ? ` (${r.reason})` : ""}${answer}`;
        this.result.className = r.accepted ? "ok" : "error";
      } else {
        this.result.textContent = `sent "${r.sent}" (command ${r.commandId})`;
        this.result.className = "ok";
      }
    } catch (e) {
      this.result.textContent = String((e as Error).message);
      this.result.className = "error";
      say(String((e as Error).message), true);
    }
  }

  // null: the simulator runs outside the Studio and cannot be started or stopped from here.
  private showRunning(running: boolean | null): void {
    this.startButton.disabled = running !== false;
    this.stopButton.disabled = running !== true;
    this.root.setAttribute("data-running", running === null ? "external" : String(running));
    this.runHint.textContent = running === null
      ? "Start and stop: `knowteam srsim serve` has no pause; run it with --seconds and stop it with Ctrl+C, or start the Studio with --srsim-run to run the simulator here."
      : `The simulator runs in the Studio: ${running ? "running" : "stopped"}.`;
  }

  private async run(start: boolean): Promise<void> {
    try {
      const r = start ? await api.srsimStart() : await api.srsimStop();
      this.showRunning(Boolean(r.running));
    } catch (e) {
      say(String((e as Error).message), true);
    }
  }

  private engineOf(robot: Json): Json | undefined {
    const id = String(robot.id);
    return this.engines.find((a) => a.id === id || a.name === id || a.name === `robot${id}` || a.name === `robot-${id}`);
  }

  private show(world: Json): void {
    this.world = world;
    this.updates++;
    const robots = world.agents.filter((a: Json) => a.kind === "robot");
    const humans = world.agents.filter((a: Json) => a.kind === "human");
    const lying = world.cups.filter((c: Json) => c.x !== undefined);
    const attrs: Record<string, string | number> = {
      "data-robots": robots.length, "data-humans": humans.length, "data-cups": world.cups.length,
      "data-cups-lying": lying.length, "data-doors": world.doors.length,
      "data-open-doors": world.doors.filter((d: Json) => d.open).length, "data-tasks": world.tasks.length,
      "data-tick": world.tick, "data-version": world.version, "data-updates": this.updates,
      "data-positions": [...robots.map((r: Json) => `r${r.id}@${r.x},${r.y}`), ...lying.map((c: Json) => `c${c.id}@${c.x},${c.y}`)].join(" "),
    };
    for (const [k, v] of Object.entries(attrs)) this.root.setAttribute(k, String(v));
    this.status.textContent = `tick ${world.tick} (${(world.tick / 30).toFixed(1)} s) · ${robots.length} robot(s), ${humans.length} human(s), ${world.cups.length} cup(s) · simulator at ${world.connect}`;
    this.agents.replaceChildren(el("tr", {}, ...["Agent", "Cell", "Carrying", "Role", "Plan", "State", "Task"].map((h) => el("th", { text: h }))));
    for (const a of world.agents) {
      const engine = a.kind === "robot" ? this.engineOf(a) : undefined;
      this.agents.append(el("tr", { class: `sr-agent ${a.kind}`, "data-agent": String(a.id) },
        el("td", { text: `${a.kind} ${a.id}` }), el("td", { text: `(${a.x},${a.y})` }),
        el("td", { text: a.carrying === null || a.carrying === undefined ? "" : `cup ${a.carrying}` }),
        el("td", { class: "sr-role", text: engine?.role ?? "" }), el("td", { class: "sr-plan", text: engine?.plan ?? "" }),
        el("td", { class: "sr-state", text: engine?.state ?? "" }), el("td", { class: "sr-task", text: engine?.task ?? "" })));
    }
    this.tasks.replaceChildren(...world.tasks.map((t: Json) => el("li", { class: "sr-task-item", "data-task": String(t.id),
      text: `task ${t.id}: a ${t.colour} cup to (${t.destination.x},${t.destination.y}) in the ${t.area}, from ${t.human === 0 ? "the department" : `human ${t.human}`}` })));
    const lines = [
      ...world.results.map((r: Json) => ({ tick: r.tick, text: `${r.agent}: ${r.command} ${r.accepted ? "done" : `refused (${r.reason})`}` })),
      ...world.completed.map((c: Json) => ({ tick: c.tick, text: `task ${c.task} completed by robot ${c.agent} in ${c.seconds.toFixed(1)} s` })),
      ...world.taught.map((t: Json) => ({ tick: t.tick, text: `taught: ${t.asp}` })),
    ].sort((a, b) => b.tick - a.tick).slice(0, 30);
    this.log.replaceChildren(...lines.map((l) => el("li", { text: `t=${l.tick} ${l.text}` })));
    this.draw();
  }

  private draw(): void {
    const m = this.map, w = this.world;
    if (!m || !w) return;
    const size = Math.max(6, Math.min(40, Math.floor(900 / m.width)));
    this.canvas.width = m.width * size;
    this.canvas.height = m.height * size;
    const g = this.canvas.getContext("2d");
    if (!g) return;
    const roomOf = new Map<string, string>();
    for (const r of m.rooms) for (const [x, y] of r.cells) roomOf.set(`${x},${y}`, r.type);
    for (let y = 0; y < m.height; y++) {
      for (let x = 0; x < m.width; x++) {
        g.fillStyle = m.rows[y][x] === "#" ? "#3b4252" : ROOM_COLOURS[roomOf.get(`${x},${y}`) ?? "floor"] ?? "#f7f7f7";
        g.fillRect(x * size, y * size, size, size);
      }
    }
    g.strokeStyle = "#e3e6ec";
    for (let x = 0; x <= m.width; x++) { g.beginPath(); g.moveTo(x * size, 0); g.lineTo(x * size, m.height * size); g.stroke(); }
    for (let y = 0; y <= m.height; y++) { g.beginPath(); g.moveTo(0, y * size); g.lineTo(m.width * size, y * size); g.stroke(); }
    for (const d of w.doors) {
      g.fillStyle = d.open ? "#9ccc65" : "#8d5524";
      const inset = d.open ? size * 0.35 : size * 0.1;
      g.fillRect(d.x * size + inset, d.y * size + inset, size - 2 * inset, size - 2 * inset);
    }
    for (const t of w.tasks) {
      g.strokeStyle = CUP_COLOURS[t.colour] ?? "#000";
      g.lineWidth = 3;
      const x = t.destination.x * size, y = t.destination.y * size;
      g.beginPath(); g.moveTo(x + 4, y + 4); g.lineTo(x + size - 4, y + size - 4); g.moveTo(x + size - 4, y + 4); g.lineTo(x + 4, y + size - 4); g.stroke();
      g.lineWidth = 1;
    }
    for (const c of w.cups) {
      if (c.x === undefined) continue;
      g.fillStyle = CUP_COLOURS[c.colour] ?? "#000";
      g.beginPath(); g.arc((c.x + 0.5) * size, (c.y + 0.5) * size, size * 0.25, 0, 2 * Math.PI); g.fill();
    }
    g.font = `${Math.max(8, Math.floor(size * 0.4))}px sans-serif`;
    g.textAlign = "center";
    g.textBaseline = "middle";
    for (const a of w.agents) {
      const cx = (a.x + 0.5) * size, cy = (a.y + 0.5) * size;
      g.fillStyle = a.kind === "robot" ? "#5e35b1" : "#ef6c00";
      g.beginPath();
      if (a.kind === "robot") g.rect(a.x * size + 3, a.y * size + 3, size - 6, size - 6);
      else g.arc(cx, cy, size * 0.4, 0, 2 * Math.PI);
      g.fill();
      g.fillStyle = "#fff";
      g.fillText(String(a.id), cx, cy);
      if (a.carrying !== null && a.carrying !== undefined) {
        const cup = w.cups.find((c: Json) => c.id === a.carrying);
        g.fillStyle = CUP_COLOURS[cup?.colour] ?? "#000";
        g.beginPath(); g.arc(a.x * size + size - 5, a.y * size + 5, size * 0.18, 0, 2 * Math.PI); g.fill();
      }
    }
  }
}
