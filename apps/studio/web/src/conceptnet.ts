// The ConceptNet lookup panel: the thesis's query types against the Studio's ConceptNet store;
// the edges found can be added to the console's knowledge base as ASP facts (the Studio's own or
// the connected agent's).
import { api, el, say } from "./api";

export class ConceptNetPanel {
  private readonly input = el("input", { id: "cn-query", placeholder: "AtLocation(cup, _)  ·  cup  ·  Wildcard(cup, table)" });
  private readonly results = el("table", { id: "cn-results" });
  private readonly teach = el("button", { id: "cn-teach", text: "Add to the knowledge base" });
  private asp = "";

  constructor(host: HTMLElement) {
    const run = el("button", { id: "cn-run", text: "Look up" });
    run.addEventListener("click", () => void this.run());
    this.input.addEventListener("keydown", (e) => { if (e.key === "Enter") void this.run(); });
    this.teach.disabled = true;
    this.teach.title = "add commonsense <<END ... END, then ground commonsense, in the console";
    this.teach.addEventListener("click", () => void this.addToKb());
    host.append(el("div", { class: "conceptnet" }, el("h3", { text: "ConceptNet" }), el("div", {}, this.input, run, this.teach), this.results));
  }

  private async run(): Promise<void> {
    try {
      const r = await api.conceptNet(this.input.value);
      this.results.replaceChildren(el("tr", {}, ...["Weight", "Relation", "Start", "End", "ASP"].map((h) => el("th", { text: h }))));
      for (const e of r.edges) {
        this.results.append(el("tr", { class: "cn-edge" }, el("td", { text: e.weight.toFixed(3) }), el("td", { text: e.rel }), el("td", { text: e.start }), el("td", { text: e.end }), el("td", { text: e.atom ?? "" })));
      }
      this.asp = r.asp ?? "";
      this.teach.disabled = this.asp.trim() === "";
      say(`${r.edges.length} edge(s)`);
    } catch (e) {
      say(String(e), true);
    }
  }

  // Adds the facts in a section of their own and grounds it: one console command each, so that
  // the console's undo takes them back.
  private async addToKb(): Promise<void> {
    const added = await api.kbRun(`add commonsense <<END_OF_CONCEPTNET\n${this.asp}END_OF_CONCEPTNET`);
    if (!added.ok) { say(added.error, true); return; }
    const grounded = await api.kbRun("ground commonsense");
    if (!grounded.ok) { say(grounded.error, true); return; }
    say(`added ${this.asp.trim().split("\n").length} commonsense fact(s) to ${added.target}`);
  }
}
