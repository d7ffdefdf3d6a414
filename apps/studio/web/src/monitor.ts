// The live monitor: the team's engines as the middleware shows them (server-sent events from
// /api/monitor/events), and the plan of the selected agent with its current state highlighted.
import { api, el, type Json } from "./api";
import { PlanCanvas } from "./canvas";

export class Monitor {
  private readonly table = el("table", { id: "agents" });
  private readonly status = el("div", { id: "monitor-status", text: "connecting…" });
  private readonly planTitle = el("h3", { id: "monitor-plan", text: "" });
  private readonly planTree = el("pre", { id: "monitor-tree" });
  private stateNames = new Map<number, string>();
  private readonly canvasHost = el("div", { id: "monitor-view" });
  private canvas: PlanCanvas;
  private selected: string | null = null;
  private snapshot: Json = { agents: [] };
  private plans = new Map<string, { doc: Json; layout: Json }>();
  private names = new Map<number, string>();

  constructor(host: HTMLElement) {
    host.append(el("div", { class: "monitor" },
      el("section", {}, el("h3", { text: "Agents" }), this.status, this.table,
        el("h3", { text: "Running-plan tree of the selected agent" }), this.planTree),
      el("section", { class: "grow" }, this.planTitle, this.canvasHost)));
    this.canvas = new PlanCanvas(this.canvasHost, "monitor-canvas");
  }

  async start(): Promise<void> {
    const tree = (await api.tree()).files;
    for (const f of tree) {
      if (f.id !== undefined) this.names.set(f.id, f.name);
      for (const e of f.elements) this.names.set(e.id, e.name);
    }
    for (const f of tree.filter((x) => x.kind === "plan")) {
      const file = await api.file(f.path);
      if (!file.document) continue;
      this.plans.set(file.document.name, { doc: file.document, layout: file.layout?.positions ? file.layout : { positions: {} } });
      for (const st of file.document.states ?? []) this.stateNames.set(st.id, `${file.document.name}/${st.name}`);
    }
    const events = new EventSource("/api/monitor/events");
    events.onmessage = (e) => this.show(JSON.parse(e.data));
    events.onerror = () => (this.status.textContent = "event stream interrupted; reconnecting…");
  }

  private show(snapshot: Json): void {
    this.snapshot = snapshot;
    const addresses = snapshot.addresses.length ? snapshot.addresses.join(", ") : "no middleware address (start with --connect or --listen)";
    this.status.textContent = `${snapshot.agents.length} agent(s) on ${addresses}`;
    this.table.replaceChildren(el("tr", {}, ...["Agent", "Role", "Task", "Plan", "State", "Messages"].map((h) => el("th", { text: h }))));
    for (const a of snapshot.agents) {
      const row = el("tr", { class: "agent-row" + (a.id === this.selected ? " selected" : ""), "data-agent": a.id },
        el("td", { text: a.name ? `${a.name} (${a.id})` : a.id }), el("td", { class: "agent-role", text: a.role ?? "" }),
        el("td", { class: "agent-task", text: a.task ?? "" }), el("td", { class: "agent-plan", text: a.plan ?? "" }),
        el("td", { class: "agent-state", text: a.state ?? "" }), el("td", { text: String(a.messages) }));
      row.addEventListener("click", () => { this.selected = a.id; this.show(this.snapshot); });
      this.table.append(row);
    }
    if (this.selected === null && snapshot.agents.length) this.selected = snapshot.agents[0].id;
    this.drawPlan();
  }

  // PlanTreeInfo's depth-first state ids: -1 opens a child list, -2 closes it.
  private tree(ids: number[]): string {
    let depth = 0;
    const lines: string[] = [];
    for (const id of ids) {
      if (id === -1) depth++;
      else if (id === -2) depth = Math.max(0, depth - 1);
      else lines.push(`${"  ".repeat(depth)}${this.stateNames.get(id) ?? `state ${id}`}`);
    }
    return lines.join("\n") || "(no plan-tree message yet)";
  }

  private drawPlan(): void {
    const agent = this.snapshot.agents.find((a: Json) => a.id === this.selected);
    const plan = agent ? this.plans.get(agent.plan) : undefined;
    this.planTitle.textContent = agent ? `${agent.id}: plan ${agent.plan ?? "?"}, state ${agent.state ?? "?"}` : "";
    this.planTree.textContent = agent ? this.tree(agent.stateIds ?? []) : "";
    if (!agent || !plan) return;
    const current = new Set<number>((agent.stateIds ?? []).filter((x: number) => x >= 0));
    for (const s of plan.doc.states) if (s.name === agent.state) current.add(s.id);
    this.canvas.render({ plan: plan.doc, layout: plan.layout, selected: null, errors: new Map(), current, names: this.names });
  }
}
