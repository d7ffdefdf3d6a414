// The ConceptNet lookup panel: the thesis's query types against the Studio's ConceptNet store.
import { api, el, say } from "./api";

export class ConceptNetPanel {
  private readonly input = el("input", { id: "cn-query", placeholder: "AtLocation(cup, _)  ·  cup  ·  Wildcard(cup, table)" });
  private readonly results = el("table", { id: "cn-results" });

  constructor(host: HTMLElement) {
    const run = el("button", { id: "cn-run", text: "Look up" });
    run.addEventListener("click", () => void this.run());
    this.input.addEventListener("keydown", (e) => { if (e.key === "Enter") void this.run(); });
    host.append(el("div", { class: "conceptnet" }, el("h3", { text: "ConceptNet" }), el("div", {}, this.input, run), this.results));
  }

  private async run(): Promise<void> {
    try {
      const r = await api.conceptNet(this.input.value);
      this.results.replaceChildren(el("tr", {}, ...["Weight", "Relation", "Start", "End"].map((h) => el("th", { text: h }))));
      for (const e of r.edges) {
        this.results.append(el("tr", { class: "cn-edge" }, el("td", { text: e.weight.toFixed(3) }), el("td", { text: e.rel }), el("td", { text: e.start }), el("td", { text: e.end })));
      }
      say(`${r.edges.length} edge(s)`);
    } catch (e) {
      say(String(e), true);
    }
  }
}
