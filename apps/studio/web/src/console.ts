// The knowledge-base console (the thesis's Knowledge Base Creator): commands of `knowteam kb`
// against the Studio's own knowledge base, or a running agent's (`knowteam studio --kb-connect`),
// its models, statistics, registered queries, history and undo.
import { api, el, say, type Json } from "./api";

const EXAMPLES = [
  "add base <<END\nrobot(leonardo).\n#external busy(leonardo).\navailable(R) :- robot(R), not busy(R).\nEND",
  "ground base",
  "solve",
  "external busy(leonardo) true",
  "filter available(wildcard)",
  "extend <<END\nidle(R) :- available(R).\nEND",
  "stats",
];

export class Console {
  private readonly input = el("textarea", { id: "kb-command", rows: "6", placeholder: "add base <<END\np(1).\nEND" });
  private readonly output = el("pre", { id: "kb-output" });
  private readonly models = el("pre", { id: "kb-models" });
  private readonly stats = el("pre", { id: "kb-stats" });
  private readonly history = el("ol", { id: "kb-history" });
  private readonly queries = el("ul", { id: "kb-queries" });
  private readonly target = el("p", { id: "kb-target", class: "hint" });

  constructor(host: HTMLElement) {
    const run = el("button", { id: "kb-run", text: "Run (Ctrl+Enter)" });
    run.addEventListener("click", () => void this.run());
    const undo = el("button", { id: "kb-undo", text: "Undo last" });
    undo.addEventListener("click", async () => this.show(await api.kbUndo()));
    this.input.addEventListener("keydown", (e) => {
      if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) { e.preventDefault(); void this.run(); }
    });
    const examples = el("select", { id: "kb-examples" });
    examples.append(el("option", { value: "", text: "examples…" }));
    EXAMPLES.forEach((x, i) => examples.append(el("option", { value: String(i), text: x.split("\n")[0] })));
    examples.addEventListener("change", () => { if (examples.value !== "") this.input.value = EXAMPLES[Number(examples.value)]; });
    host.append(el("div", { class: "console" },
      el("section", {}, el("h3", { text: "Command" }), this.target, el("p", { class: "hint", text: "The language of `knowteam kb` (help lists it): add, ground, external, solve, filter, truth, extend, answer, register, stats …" }),
        this.input, el("div", {}, run, undo, examples), el("h3", { text: "Output" }), this.output),
      el("section", {}, el("h3", { text: "Models of the last solve" }), this.models, el("h3", { text: "Ground program and queries" }), this.stats,
        el("h3", { text: "Registered queries" }), this.queries),
      el("section", {}, el("h3", { text: "History" }), this.history)));
  }

  async start(): Promise<void> {
    this.show(await api.kb());
  }

  private async run(): Promise<void> {
    const command = this.input.value.trim();
    if (!command) return;
    const r = await api.kbRun(command);
    this.show(r);
    if (r.ok) this.input.value = "";
  }

  private show(r: Json): void {
    this.output.textContent = r.ok ? r.output : `error: ${r.error}`;
    this.output.className = r.ok ? "" : "error";
    this.models.textContent = r.models || "(not solved yet)";
    this.stats.textContent = r.statistics;
    this.history.replaceChildren(...r.history.map((c: string) => el("li", { class: "kb-history-entry", text: c })));
    this.queries.replaceChildren(...(r.queries ?? []).map((q: string) => el("li", { class: "kb-query", text: q })));
    this.target.textContent = `Knowledge base: ${r.target ?? "?"}`;
    if (!r.ok) say(r.error, true);
  }
}
