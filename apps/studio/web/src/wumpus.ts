// The Wumpus World as a live view: the game of `knowteam wumpus serve` from its messages
// (/api/wumpus/events): the agents, the caves they visited with what they perceived there, and,
// when the Studio has the world file, the traps, wumpi, gold and ladders. Counts in data-*
// attributes of #wumpus for tests.
import { api, el, type Json } from "./api";

export class WumpusPanel {
  private readonly root = el("div", { class: "wumpus", id: "wumpus" });
  private readonly canvas = el("canvas", { id: "wumpus-canvas" });
  private readonly status = el("div", { id: "wumpus-status", text: "connecting…" });
  private readonly agents = el("table", { id: "wumpus-agents" });
  private readonly log = el("ul", { id: "wumpus-log" });

  constructor(host: HTMLElement) {
    host.append(this.root);
    this.root.append(el("section", { class: "grow" }, this.status, this.canvas,
      el("p", { class: "hint", text: "B breeze, S stench, G glitter (what agents perceived); traps, wumpi (W), gold and ladders (L) only with --wumpus-world." })),
      el("section", {}, el("h3", { text: "Agents" }), this.agents, el("h3", { text: "Last actions" }), this.log));
  }

  async start(): Promise<void> {
    const info = await api.info();
    if (!info.wumpus) {
      this.status.textContent = "no Wumpus server: start the Studio with --wumpus-connect ADDR [--wumpus-world FILE]";
      return;
    }
    const events = new EventSource("/api/wumpus/events");
    events.onmessage = (e) => this.show(JSON.parse(e.data));
    events.onerror = () => (this.status.textContent = "event stream interrupted; reconnecting…");
  }

  private show(s: Json): void {
    // The end: GameOver when it arrives, else every agent is out of play (left, dead, exhausted).
    const playing = s.agents.filter((a: Json) => a.alive && !a.exited && !a.exhausted).length;
    const attrs: Record<string, string | number> = {
      "data-playing": playing,
      "data-size": s.size, "data-agents": s.agents.length, "data-visited": s.visited.length,
      "data-turn": s.turn, "data-whose-turn": s.whoseTurn, "data-version": s.version,
      "data-over": s.over ? (s.over.solved ? "solved" : "unsolved") : "",
      "data-gold-carried": s.agents.filter((a: Json) => a.hasGold).length,
    };
    for (const [k, v] of Object.entries(attrs)) this.root.setAttribute(k, String(v));
    this.status.textContent = s.over
      ? `game over after ${s.over.turns} turns: ${s.over.solved ? "solved" : "not solved"}, ${s.over.leftWithGold} left with gold`
      : s.agents.length && !playing
        ? `every agent is out of play after turn ${s.turn}: ${s.agents.filter((a: Json) => a.exited && a.hasGold).length} left with gold`
        : `${s.size}x${s.size} world at ${s.connect} · turn ${s.turn}${s.whoseTurn ? `, agent ${s.whoseTurn} to act` : ""}`;
    this.agents.replaceChildren(el("tr", {}, ...["Agent", "Cave", "Heading", "Arrow", "Gold", "State", "Actions"].map((h) => el("th", { text: h }))));
    for (const a of s.agents) {
      const state = a.exited ? "left the caves" : !a.alive ? "dead" : a.exhausted ? "exhausted" : "playing";
      this.agents.append(el("tr", { class: "wumpus-agent", "data-agent": String(a.id) },
        el("td", { text: String(a.id) }), el("td", { text: `(${a.x},${a.y})` }), el("td", { text: a.heading }),
        el("td", { text: a.hasArrow ? "yes" : "no" }), el("td", { text: a.hasGold ? "yes" : "no" }),
        el("td", { class: "wumpus-state", text: state }), el("td", { text: String(a.actions) })));
    }
    this.log.replaceChildren(...[...s.actions].reverse().map((a: Json) => el("li", { text: `turn ${a.turn}: agent ${a.agent} ${a.action}` })));
    this.draw(s);
  }

  // Cave (x, y) with y = 0 at the bottom, as the Wumpus World is drawn.
  private draw(s: Json): void {
    const n = s.size || s.world?.size || 0;
    if (!n) return;
    const size = Math.max(24, Math.min(80, Math.floor(560 / n)));
    this.canvas.width = n * size;
    this.canvas.height = n * size;
    const g = this.canvas.getContext("2d");
    if (!g) return;
    const at = (x: number, y: number) => [x * size, (n - 1 - y) * size] as const;
    g.fillStyle = "#6b7280";
    g.fillRect(0, 0, n * size, n * size);
    g.font = `${Math.floor(size * 0.28)}px sans-serif`;
    g.textBaseline = "top";
    for (const v of s.visited) {
      const [x, y] = at(v.x, v.y);
      g.fillStyle = "#f3f4f6";
      g.fillRect(x + 1, y + 1, size - 2, size - 2);
      g.fillStyle = "#374151";
      g.fillText([v.breeze ? "B" : "", v.stench ? "S" : "", v.glitter ? "G" : ""].join(" "), x + 3, y + 3);
    }
    g.strokeStyle = "#9ca3af";
    for (let i = 0; i <= n; i++) {
      g.beginPath(); g.moveTo(i * size, 0); g.lineTo(i * size, n * size); g.stroke();
      g.beginPath(); g.moveTo(0, i * size); g.lineTo(n * size, i * size); g.stroke();
    }
    g.textAlign = "center";
    g.textBaseline = "middle";
    const w = s.world;
    if (w) {
      for (const [tx, ty] of w.traps) { const [x, y] = at(tx, ty); g.fillStyle = "#111827"; g.beginPath(); g.arc(x + size / 2, y + size / 2, size * 0.3, 0, 2 * Math.PI); g.fill(); }
      for (const [tx, ty] of w.wumpi) { const [x, y] = at(tx, ty); g.fillStyle = "#b91c1c"; g.fillText("W", x + size / 2, y + size / 2); }
      { const [x, y] = at(w.gold[0], w.gold[1]); g.fillStyle = "#d4a017"; g.fillRect(x + size * 0.6, y + size * 0.6, size * 0.3, size * 0.3); }
      for (const l of w.ladders) { const [x, y] = at(l.x, l.y); g.fillStyle = "#1f2937"; g.fillText("L", x + size * 0.15, y + size * 0.85); }
    }
    for (const a of s.agents) {
      if (a.exited) continue;
      const [x, y] = at(a.x, a.y);
      const cx = x + size / 2, cy = y + size / 2, r = size * 0.3;
      const angle = { up: -Math.PI / 2, right: 0, down: Math.PI / 2, left: Math.PI }[a.heading as string] ?? 0;
      g.fillStyle = a.alive ? "#2563eb" : "#9ca3af";
      g.beginPath();
      g.moveTo(cx + r * Math.cos(angle), cy + r * Math.sin(angle));
      g.lineTo(cx + r * Math.cos(angle + 2.5), cy + r * Math.sin(angle + 2.5));
      g.lineTo(cx + r * Math.cos(angle - 2.5), cy + r * Math.sin(angle - 2.5));
      g.fill();
      g.fillStyle = "#fff";
      g.fillText(String(a.id), cx, cy);
    }
  }
}
