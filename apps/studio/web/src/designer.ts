// The plan designer: the plan folder as a file tree, a repository to drag from, the canvas, the
// properties view, validation findings where they are, undo/redo, save, where-used, codegen.
import { api, ApiError, describeUse, el, say, toId, type Diagnostic, type Json, type TreeFile } from "./api";
import { PlanCanvas } from "./canvas";
import {
  emptyPlan, findElement, History, newEntryPoint, newId, newState, newSynchronisation, newTransition,
  normalise, removeElement, type Layout,
} from "./planDoc";
import { formalismEditor } from "./formalisms";

interface OpenFile {
  path: string;
  kind: string;
  doc: Json;
  layout: Layout;
  dirty: boolean;
}

const EXTENSIONS: Record<string, string> = { plan: ".pml", behaviour: ".beh", tasks: ".tsk", roleset: ".rst", plantype: ".pty", conditions: ".cnd" };

function kindOf(path: string): string {
  if (path.endsWith(".plans.json")) return "model";
  const ext = path.slice(path.lastIndexOf("."));
  return Object.entries(EXTENSIONS).find(([, e]) => e === ext)?.[0] ?? "other";
}

function refId(value: Json): number | null {
  if (value === null || value === undefined) return null;
  if (typeof value === "number") return value;
  return toId(String(value).split("#").pop());
}

export class Designer {
  private tree: TreeFile[] = [];
  private open: OpenFile | null = null;
  private selected: number | null = null;
  private transitionFrom: number | null = null;
  private mode: "select" | "transition" = "select";
  private diagnostics: Diagnostic[] = [];
  private history = new History();
  private lastCoalesce = "";
  private validation = 0;
  private canvas: PlanCanvas;
  private readonly treeView = el("div", { id: "file-tree" });
  private readonly repoView = el("div", { id: "repository" });
  private readonly props = el("div", { id: "properties" });
  private readonly diagView = el("div", { id: "diagnostics" });
  private readonly editorHost = el("div", { id: "editor" });
  private readonly title = el("div", { id: "open-title" });
  private readonly toolbar = el("div", { id: "toolbar" });

  constructor(host: HTMLElement) {
    const left = el("aside", { class: "left" },
      el("h3", { text: "Plan folder" }), this.newFileForm(), this.treeView,
      el("h3", { text: "Repository" }), el("p", { class: "hint", text: "Drag behaviours, plans and plantypes into states." }), this.repoView);
    const centre = el("section", { class: "centre" }, this.title, this.toolbar, this.editorHost,
      el("h3", { text: "Validation" }), this.diagView);
    const right = el("aside", { class: "right" }, el("h3", { text: "Properties" }), this.props);
    host.append(el("div", { class: "designer" }, left, centre, right));
    this.canvas = new PlanCanvas(this.editorHost, "canvas", {
      onNodeDown: (id, kind, e) => this.nodeDown(id, kind, e),
      onBackgroundClick: () => {
        this.selected = null;
        this.transitionFrom = null;
        this.refresh();
      },
    });
    this.installDrop();
    this.buildToolbar();
    window.addEventListener("keydown", (e) => {
      if ((e.target as HTMLElement).closest("input, textarea, select")) return;
      if ((e.ctrlKey || e.metaKey) && e.key === "z") { e.preventDefault(); this.undo(); }
      if ((e.ctrlKey || e.metaKey) && (e.key === "y" || (e.shiftKey && e.key === "Z"))) { e.preventDefault(); this.redo(); }
      if (e.key === "Delete" && this.selected !== null) this.deleteSelected();
    });
  }

  async start(): Promise<void> {
    await this.loadTree();
    this.refresh();
    await this.validateNow();
  }

  // --- the folder -------------------------------------------------------------------------------

  private newFileForm(): HTMLElement {
    const kind = el("select", { id: "new-kind" });
    for (const k of Object.keys(EXTENSIONS)) kind.append(el("option", { value: k, text: k }));
    const name = el("input", { id: "new-name", placeholder: "Name" });
    const create = el("button", { id: "new-create", text: "New" });
    create.addEventListener("click", () => this.createFile(kind.value, name.value.trim()));
    return el("div", { class: "new-file" }, kind, name, create);
  }

  private async loadTree(): Promise<void> {
    this.tree = (await api.tree()).files;
    this.treeView.replaceChildren();
    for (const f of this.tree) {
      const open = el("span", { class: "tree-file", "data-path": f.path, text: f.path });
      open.addEventListener("click", () => this.openFile(f.path));
      const del = el("button", { class: "delete-file", title: `Delete ${f.path}`, text: "✕" });
      del.addEventListener("click", () => this.deleteFile(f.path));
      const row = el("div", { class: "tree-row" + (this.open?.path === f.path ? " open" : "") + (f.valid ? "" : " invalid") }, open, del);
      this.treeView.append(row);
      for (const e of f.elements) this.treeView.append(el("div", { class: "tree-element", text: `${e.kind} ${e.name}` }));
    }
    this.renderRepository();
  }

  private names(): Map<number, string> {
    const names = new Map<number, string>();
    for (const f of this.tree) {
      if (f.id !== undefined && f.id !== null) names.set(f.id, f.name);
      for (const e of f.elements) names.set(e.id, e.name);
    }
    if (this.open?.kind === "plan") names.set(this.open.doc.id, this.open.doc.name);
    return names;
  }

  private repository(kind: string): { id: number; name: string }[] {
    if (kind === "task" || kind === "condition") {
      return this.tree.flatMap((f) => f.elements.filter((e) => e.kind === kind));
    }
    return this.tree.filter((f) => f.kind === kind && f.id !== undefined).map((f) => ({ id: f.id as number, name: f.name }));
  }

  private renderRepository(): void {
    this.repoView.replaceChildren();
    for (const [kind, label] of [["behaviour", "Behaviours"], ["plan", "Plans"], ["plantype", "Plantypes"], ["task", "Tasks"]] as const) {
      this.repoView.append(el("h4", { text: label }));
      for (const item of this.repository(kind)) {
        const e = el("div", { class: `repo-item ${kind}`, "data-id": String(item.id), text: item.name, draggable: kind === "task" ? "false" : "true" });
        e.addEventListener("dragstart", (ev) => ev.dataTransfer?.setData("text/plain", String(item.id)));
        this.repoView.append(e);
      }
    }
  }

  private async createFile(kind: string, name: string): Promise<void> {
    if (!/^[A-Za-z_][A-Za-z0-9_]*$/.test(name)) return say("a new file needs a name of letters, digits and _", true);
    const path = name + EXTENSIONS[kind];
    if (this.tree.some((f) => f.path === path)) return say(`${path} exists already`, true);
    const id = newId();
    const docs: Record<string, Json> = {
      plan: emptyPlan(name),
      behaviour: { id, name, comment: "", frequency: 30, deferring: 0, eventDriven: false, blackboard: [], variables: [], preCondition: null, runtimeCondition: null, postCondition: null },
      tasks: { id, name, comment: "", tasks: [] },
      roleset: { id, name, comment: "", defaultPriority: 0.5, defaultRoleSet: false, roles: [] },
      plantype: { id, name, comment: "", annotatedPlans: [], variableBindings: [] },
      conditions: { id, name, comment: "", conditions: [] },
    };
    this.open = { path, kind, doc: docs[kind], layout: { positions: {} }, dirty: true };
    this.history.clear();
    this.selected = null;
    say(`new ${kind} ${path} (not saved yet)`);
    this.refresh();
    await this.validateNow();
  }

  private async openFile(path: string): Promise<void> {
    const f = await api.file(path);
    if (f.document === null) {
      this.open = { path, kind: "other", doc: null, layout: { positions: {} }, dirty: false };
      say(`${path} is not valid JSON; see the validation list`, true);
    } else {
      this.open = { path, kind: kindOf(path), doc: f.document, layout: f.layout?.positions ? f.layout : { positions: {} }, dirty: false };
    }
    this.open.kind = this.open.doc === null ? "broken" : this.open.kind;
    this.history.clear();
    this.selected = null;
    this.transitionFrom = null;
    await this.loadTree();
    this.refresh();
    await this.validateNow();
  }

  private async deleteFile(path: string): Promise<void> {
    try {
      await api.remove(path);
      say(`deleted ${path}`);
      if (this.open?.path === path) this.open = null;
      await this.loadTree();
      this.refresh();
      await this.validateNow();
    } catch (e) {
      if (e instanceof ApiError && e.body.usedBy) this.showUses(`${path} is still used`, e.body.usedBy);
      else say(String(e), true);
    }
  }

  private showUses(headline: string, uses: Json[]): void {
    say(`${headline} in ${uses.length} place(s); nothing was deleted`, true);
    const list = el("ul", { id: "where-used" });
    for (const u of uses) list.append(el("li", { class: "use", text: describeUse(u) }));
    this.props.replaceChildren(el("h4", { text: headline }), list);
  }

  async save(): Promise<void> {
    if (!this.open || this.open.doc === null) return;
    const doc = this.open.kind === "plan" ? normalise(this.open.doc) : this.open.doc;
    try {
      const r = await api.save(this.open.path, doc, this.open.kind === "plan" ? this.open.layout : null);
      this.open.dirty = false;
      const errors = (r.diagnostics as Diagnostic[]).filter((d) => d.severity === "error").length;
      say(`saved ${r.saved}${r.canonical ? " (canonical)" : ""}${errors ? `, ${errors} error(s) in the folder` : ""}`, errors > 0);
      const fresh = await api.file(this.open.path);
      if (fresh.document) this.open.doc = fresh.document;
      this.diagnostics = r.diagnostics;
      await this.loadTree();
      this.refresh();
    } catch (e) {
      say(String(e), true);
    }
  }

  // --- edits --------------------------------------------------------------------------------------

  // Every change goes through here: a snapshot for undo, then the change, then validation.
  private edit(change: (doc: Json) => void, coalesce = ""): void {
    if (!this.open || this.open.doc === null) return;
    if (coalesce === "" || coalesce !== this.lastCoalesce) {
      this.history.record({ doc: this.open.doc, layout: this.open.layout });
    }
    this.lastCoalesce = coalesce;
    change(this.open.doc);
    this.open.dirty = true;
    this.refresh(coalesce === "");
    void this.validateNow();
  }

  undo(): void {
    if (!this.open) return;
    const previous = this.history.undo({ doc: this.open.doc, layout: this.open.layout });
    if (!previous) return;
    this.open.doc = previous.doc;
    this.open.layout = previous.layout;
    this.open.dirty = true;
    this.lastCoalesce = "";
    if (this.selected !== null && !findElement(this.open.doc, this.selected)) this.selected = null;
    this.refresh();
    void this.validateNow();
  }

  redo(): void {
    if (!this.open) return;
    const next = this.history.redo({ doc: this.open.doc, layout: this.open.layout });
    if (!next) return;
    this.open.doc = next.doc;
    this.open.layout = next.layout;
    this.open.dirty = true;
    this.lastCoalesce = "";
    this.refresh();
    void this.validateNow();
  }

  private buildToolbar(): void {
    const button = (id: string, text: string, action: () => void, title = "") => {
      const b = el("button", { id, text, title });
      b.addEventListener("click", action);
      this.toolbar.append(b);
      return b;
    };
    const addState = (kind: "State" | "Success" | "Failure", base: string) => () =>
      this.edit((plan) => {
        const n = plan.states.length + 1;
        const s = newState(plan, kind, `${base}${n}`);
        this.placeNew(s.id, plan.states.length - 1);
        this.selected = s.id;
      });
    button("add-state", "+ State", addState("State", "State"));
    button("add-success", "+ Success", addState("Success", "Success"));
    button("add-failure", "+ Failure", addState("Failure", "Failure"));
    button("add-entry", "+ Entry point", () =>
      this.edit((plan) => {
        const task = this.repository("task")[0]?.id ?? null;
        const sel = this.selected !== null ? findElement(plan, this.selected) : null;
        const initial = sel?.kind === "state" ? sel.element.id : plan.states[0]?.id ?? null;
        const ep = newEntryPoint(plan, task, initial);
        this.selected = ep.id;
      }));
    button("add-transition", "+ Transition", () => {
      this.mode = "transition";
      this.transitionFrom = null;
      say("transition: click the state it leaves, then the state it enters");
      this.refresh();
    }, "Click the source state, then the target state");
    button("add-sync", "+ Synchronisation", () => {
      const sel = this.open && this.selected !== null ? findElement(this.open.doc, this.selected) : null;
      if (sel?.kind !== "transition") return say("select a transition to synchronise", true);
      this.edit((plan) => {
        const s = newSynchronisation(plan, [sel.element.id]);
        this.selected = s.id;
      });
    });
    button("delete", "Delete", () => this.deleteSelected());
    button("undo", "Undo", () => this.undo(), "Ctrl+Z");
    button("redo", "Redo", () => this.redo(), "Ctrl+Y");
    button("validate", "Validate", () => void this.validateNow());
    button("save", "Save", () => void this.save());
    button("codegen", "Generate code", () => void this.generate());
  }

  private placeNew(id: number, index: number): void {
    if (!this.open) return;
    const r = this.canvas.root.getBoundingClientRect();
    const centre = this.canvas.toWorld(r.left + r.width / 2, r.top + r.height / 2);
    this.open.layout.positions[String(id)] = { x: Math.round(centre.x - 340 + (index % 4) * 230), y: Math.round(centre.y - 40 + Math.floor(index / 4) * 170) };
  }

  private deleteSelected(): void {
    if (!this.open || this.selected === null || this.open.kind !== "plan") return;
    const id = this.selected;
    this.edit((plan) => removeElement(plan, id));
    this.selected = null;
    this.refresh();
  }

  private async generate(): Promise<void> {
    try {
      const r = await api.codegen();
      say(`generated ${r.behaviours} behaviour(s), ${r.conditions} condition(s), ${r.utilities} utility function(s) in ${r.out}`);
    } catch (e) {
      say(String(e), true);
    }
  }

  // --- the canvas ---------------------------------------------------------------------------------

  private nodeDown(id: number, kind: string, e: MouseEvent): void {
    if (!this.open || this.open.kind !== "plan") return;
    if (this.mode === "transition" && kind === "state") {
      if (this.transitionFrom === null) {
        this.transitionFrom = id;
        this.selected = id;
        say("transition: now click the state it enters");
        this.refresh();
      } else {
        const from = this.transitionFrom;
        this.mode = "select";
        this.transitionFrom = null;
        const condition = this.repository("condition")[0]?.id ?? null;
        this.edit((plan) => {
          const t = newTransition(plan, from, id, condition);
          this.selected = t.id;
        });
        say("transition added");
      }
      return;
    }
    this.selected = id;
    const start = this.canvas.toWorld(e.clientX, e.clientY);
    const origin = { ...(this.open.layout.positions[String(id)] ?? { x: start.x, y: start.y }) };
    let moved = false;
    const move = (ev: MouseEvent) => {
      if (!this.open) return;
      const p = this.canvas.toWorld(ev.clientX, ev.clientY);
      if (!moved && Math.hypot(p.x - start.x, p.y - start.y) < 3 / this.canvas.scale) return;
      if (!moved && kind !== "transition") this.history.record({ doc: this.open.doc, layout: this.open.layout });
      moved = true;
      if (kind === "transition") return;
      this.open.layout.positions[String(id)] = { x: Math.round(origin.x + p.x - start.x), y: Math.round(origin.y + p.y - start.y) };
      this.open.dirty = true;
      this.refresh(false);
    };
    const up = () => {
      window.removeEventListener("mousemove", move);
      window.removeEventListener("mouseup", up);
      this.lastCoalesce = "";
      this.refresh();
    };
    window.addEventListener("mousemove", move);
    window.addEventListener("mouseup", up);
    this.refresh();
  }

  private installDrop(): void {
    this.editorHost.addEventListener("dragover", (e) => e.preventDefault());
    this.editorHost.addEventListener("drop", (e) => {
      e.preventDefault();
      const id = toId(e.dataTransfer?.getData("text/plain"));
      const target = (document.elementFromPoint(e.clientX, e.clientY) as Element | null)?.closest(".state");
      const into = toId(target?.getAttribute("data-id"));
      if (!target || id === null || into === null) return say("drop behaviours, plans and plantypes onto a state", true);
      this.addToState(into, id);
    });
  }

  addToState(stateId: number, abstractPlan: number): void {
    this.edit((plan) => {
      const s = plan.states.find((x: Json) => x.id === stateId);
      if (!s) return;
      s.confAbstractPlanWrappers = s.confAbstractPlanWrappers ?? [];
      s.confAbstractPlanWrappers.push({ id: newId(), name: "", comment: "", abstractPlan, configuration: null, keyMapping: { input: [], output: [] } });
      this.selected = stateId;
    });
  }

  // --- validation ---------------------------------------------------------------------------------

  private async validateNow(): Promise<void> {
    const ticket = ++this.validation;
    try {
      const r = this.open && this.open.doc !== null && this.open.dirty
        ? await api.validate(this.open.path, this.open.kind === "plan" ? normalise(structuredClone(this.open.doc)) : this.open.doc)
        : await api.validate();
      if (ticket !== this.validation) return;
      this.diagnostics = r.diagnostics;
      this.refresh(false);
    } catch (e) {
      say(String(e), true);
    }
  }

  // The element a finding is drawn at: the state, transition or entry point it is in (a
  // state's wrapper, an inline condition), found from the finding's JSON pointer.
  private drawnElement(d: Diagnostic): number | null {
    if (!this.open || this.open.doc === null || this.open.kind !== "plan") return d.element;
    const doc = this.open.doc;
    const m = d.pointer.match(/^\/(states|transitions|entryPoints|synchronisations)\/(\d+)/);
    if (m) {
      const list = doc[m[1]] ?? [];
      const e = list[Number(m[2])];
      if (e && typeof e.id === "number") return e.id;
    }
    if (d.element !== null) {
      for (const s of doc.states) if ((s.confAbstractPlanWrappers ?? []).some((w: Json) => w.id === d.element)) return s.id;
    }
    return d.element;
  }

  private errorsOfOpenFile(): Map<number, string[]> {
    const errors = new Map<number, string[]>();
    for (const d of this.diagnostics) {
      if (d.severity !== "error" || !this.open || d.file !== this.open.path) continue;
      const at = this.drawnElement(d);
      if (at === null) continue;
      errors.set(at, [...(errors.get(at) ?? []), d.reason]);
    }
    return errors;
  }

  private renderDiagnostics(): void {
    this.diagView.replaceChildren();
    const relevant = [...this.diagnostics].sort((a, b) => Number(b.file === this.open?.path) - Number(a.file === this.open?.path));
    if (relevant.length === 0) this.diagView.append(el("div", { class: "ok", text: "no findings: the folder loads" }));
    for (const d of relevant) {
      const row = el("div", { class: `diagnostic ${d.severity}`, "data-element": String(d.element ?? ""), text: d.text });
      row.addEventListener("click", async () => {
        if (this.open?.path !== d.file) await this.openFile(d.file);
        const at = this.drawnElement(d);
        if (at !== null && this.open?.doc && findElement(this.open.doc, at)) this.selected = at;
        this.refresh();
      });
      this.diagView.append(row);
    }
  }

  // --- rendering ----------------------------------------------------------------------------------

  private refresh(withProperties = true): void {
    this.title.textContent = this.open ? `${this.open.path}${this.open.dirty ? " •" : ""}` : "Open a file from the plan folder, or make a new one";
    (document.getElementById("undo") as HTMLButtonElement).disabled = !this.history.canUndo();
    (document.getElementById("redo") as HTMLButtonElement).disabled = !this.history.canRedo();
    const isPlan = this.open?.kind === "plan";
    this.canvas.root.style.display = isPlan ? "" : "none";
    this.toolbar.classList.toggle("plan-tools", isPlan);
    for (const b of Array.from(this.editorHost.querySelectorAll(".form-editor"))) b.remove();
    if (this.open && isPlan) {
      this.canvas.render({ plan: this.open.doc, layout: this.open.layout, selected: this.selected, errors: this.errorsOfOpenFile(), current: new Set(this.transitionFrom !== null ? [this.transitionFrom] : []), names: this.names() });
    } else if (this.open) {
      this.editorHost.append(this.formEditor());
    }
    this.renderDiagnostics();
    if (withProperties) this.renderProperties();
  }

  private field(label: string, input: HTMLElement): HTMLElement {
    return el("label", { class: "field" }, el("span", { text: label }), input);
  }

  private text(id: string, value: string, set: (v: string) => void): HTMLInputElement {
    const i = el("input", { id, value: value ?? "" });
    i.addEventListener("input", () => this.edit(() => set(i.value), id));
    return i;
  }

  private number(id: string, value: number, set: (v: number) => void): HTMLInputElement {
    const i = el("input", { id, type: "number", value: String(value ?? 0) });
    i.addEventListener("input", () => {
      if (i.value !== "" && Number.isFinite(Number(i.value))) this.edit(() => set(Number(i.value)), id);
    });
    return i;
  }

  private check(id: string, value: boolean, set: (v: boolean) => void): HTMLInputElement {
    const i = el("input", { id, type: "checkbox" });
    i.checked = !!value;
    i.addEventListener("change", () => this.edit(() => set(i.checked)));
    return i;
  }

  private select(id: string, options: { id: number | null; name: string }[], value: number | null, set: (v: number | null) => void): HTMLSelectElement {
    const s = el("select", { id });
    for (const o of options) {
      const opt = el("option", { value: o.id === null ? "" : String(o.id), text: o.name });
      if (o.id === value) opt.selected = true;
      s.append(opt);
    }
    if (value !== null && !options.some((o) => o.id === value)) {
      const opt = el("option", { value: String(value), text: `#${value} (not found)` });
      opt.selected = true;
      s.append(opt);
    }
    s.addEventListener("change", () => this.edit(() => set(s.value === "" ? null : toId(s.value))));
    return s;
  }

  private renderProperties(): void {
    this.props.replaceChildren();
    if (!this.open || this.open.doc === null) return;
    const doc = this.open.doc;
    if (this.open.kind !== "plan") {
      this.props.append(el("p", { class: "hint", text: `${this.open.kind} ${doc.name ?? ""} (${doc.id})` }), this.whereUsedButton(doc.id));
      return;
    }
    const found = this.selected !== null ? findElement(doc, this.selected) : { kind: "plan", element: doc };
    if (!found) return;
    const e = found.element;
    this.props.append(el("div", { class: "prop-kind", id: "prop-kind", text: `${found.kind} ${e.id}` }));
    const errors = this.errorsOfOpenFile().get(e.id);
    if (errors) for (const r of errors) this.props.append(el("div", { class: "prop-error", text: r }));
    if (found.kind !== "wrapper") this.props.append(this.field("Name", this.text("prop-name", e.name, (v) => (e.name = v))));
    if (found.kind === "plan") {
      this.props.append(
        this.field("Master plan", this.check("prop-master", e.masterPlan, (v) => (e.masterPlan = v))),
        this.field("Utility threshold", this.number("prop-threshold", e.utilityThreshold, (v) => (e.utilityThreshold = v))),
        this.whereUsedButton(e.id));
      // The plan's own conditions, each in a formalism of its choice (C++, ASP, CSP).
      for (const [key, label] of [["preCondition", "Precondition"], ["runtimeCondition", "Runtime condition"]]) {
        this.props.append(el("h4", { text: label }),
          formalismEditor(e[key] ?? null, (next) => this.edit(() => (e[key] = next), key), `plan-${key}-`));
      }
    }
    if (found.kind === "state") {
      const kind = el("select", { id: "prop-state-type" });
      for (const [v, t] of [["State", "state"], ["Success", "success state"], ["Failure", "failure state"]]) kind.append(el("option", { value: v, text: t }));
      kind.value = e.type === "TerminalState" ? (e.success ? "Success" : "Failure") : "State";
      kind.addEventListener("change", () => this.edit(() => {
        if (kind.value === "State") { e.type = "State"; delete e.success; delete e.postCondition; }
        else { e.type = "TerminalState"; e.success = kind.value === "Success"; e.postCondition = e.postCondition ?? null; }
      }));
      this.props.append(this.field("Kind", kind));
      this.props.append(el("h4", { text: "Runs" }));
      for (const w of e.confAbstractPlanWrappers ?? []) {
        const ref = refId(w.abstractPlan);
        const rm = el("button", { class: "remove-use", text: "✕" });
        rm.addEventListener("click", () => this.edit(() => { e.confAbstractPlanWrappers = e.confAbstractPlanWrappers.filter((x: Json) => x !== w); }));
        this.props.append(el("div", { class: "use-row" }, el("span", { text: this.names().get(ref ?? -1) ?? `#${ref}` }), rm));
        // Parameters of this occurrence (key-mapping inputs with constant values).
        const inputs = (w.keyMapping?.input ?? []).filter((i: Json) => i.parentKey === null || i.parentKey === undefined);
        const params = el("input", { class: "use-parameters", placeholder: "parameters: key=value, ...", value: inputs.map((i: Json) => `${i.childKey}=${JSON.stringify(i.value)}`).join(", ") });
        params.addEventListener("change", () => this.edit(() => {
          const parsed = params.value.split(",").map((x) => x.trim()).filter((x) => x.includes("=")).map((x) => {
            const [k, ...v] = x.split("=");
            const text = v.join("=").trim();
            let value: Json = text;
            try { value = JSON.parse(text); } catch { value = text; }
            return { childKey: k.trim(), parentKey: null, value };
          });
          w.keyMapping = w.keyMapping ?? { input: [], output: [] };
          w.keyMapping.input = [...(w.keyMapping.input ?? []).filter((i: Json) => i.parentKey !== null && i.parentKey !== undefined), ...parsed];
        }));
        this.props.append(params);
      }
      const options = [{ id: null, name: "add behaviour, plan or plantype…" }, ...["behaviour", "plan", "plantype"].flatMap((k) => this.repository(k).map((x) => ({ id: x.id, name: `${k} ${x.name}` })))];
      const add = el("select", { id: "prop-add-use" });
      for (const o of options) add.append(el("option", { value: o.id === null ? "" : String(o.id), text: o.name }));
      add.addEventListener("change", () => { if (add.value) { const v = toId(add.value); if (v !== null) this.addToState(e.id, v); }; });
      this.props.append(add);
    }
    if (found.kind === "entryPoint") {
      const tasks = [{ id: null, name: "(no task)" }, ...this.repository("task")];
      const states = [{ id: null, name: "(no initial state)" }, ...doc.states.map((s: Json) => ({ id: s.id, name: s.name }))];
      this.props.append(
        this.field("Task", this.select("prop-task", tasks, refId(e.task), (v) => (e.task = v))),
        this.field("Initial state", this.select("prop-initial", states, refId(e.state), (v) => (e.state = v))),
        this.field("Min agents", this.number("prop-min", e.minCardinality, (v) => (e.minCardinality = v))),
        this.field("Max agents", this.number("prop-max", e.maxCardinality, (v) => (e.maxCardinality = v))),
        this.field("Success required", this.check("prop-success-required", e.successRequired, (v) => (e.successRequired = v))));
    }
    if (found.kind === "transition") {
      const states = doc.states.map((s: Json) => ({ id: s.id, name: s.name }));
      const conditions = [{ id: null, name: "(no repository condition)" }, ...this.repository("condition")];
      this.props.append(
        this.field("From", this.select("prop-from", states, refId(e.inState), (v) => (e.inState = v))),
        this.field("To", this.select("prop-to", states, refId(e.outState), (v) => (e.outState = v))),
        this.field("Condition", this.select("prop-condition", conditions, refId(e.condition), (v) => (e.condition = v))),
        formalismEditor(e.preCondition, (next) => this.edit(() => (e.preCondition = next), "formalism")));
    }
    if (found.kind === "synchronisation") {
      this.props.append(
        this.field("Talk timeout (ms)", this.number("prop-talk", e.talkTimeout, (v) => (e.talkTimeout = v))),
        this.field("Sync timeout (ms)", this.number("prop-sync", e.syncTimeout, (v) => (e.syncTimeout = v))),
        this.field("Fail on timeout", this.check("prop-fail-timeout", e.failOnSyncTimeout, (v) => (e.failOnSyncTimeout = v))));
      const others = doc.transitions.filter((t: Json) => !e.syncedTransitions.includes(t.id)).map((t: Json) => ({ id: t.id, name: t.name || `transition ${t.id}` }));
      this.props.append(this.field("Add transition", this.select("prop-sync-add", [{ id: null, name: "…" }, ...others], null, (v) => {
        if (v !== null) { e.syncedTransitions.push(v); const t = doc.transitions.find((x: Json) => x.id === v); if (t) t.synchronisation = e.id; }
      })));
    }
    if (found.kind !== "plan") this.props.append(this.field("Comment", this.text("prop-comment", e.comment ?? "", (v) => (e.comment = v))));
  }

  private whereUsedButton(id: number): HTMLElement {
    const b = el("button", { id: "where-used-button", text: "Where used?" });
    const out = el("ul", { id: "where-used" });
    b.addEventListener("click", async () => {
      const r = await api.whereUsed(id);
      out.replaceChildren();
      if (r.usedBy.length === 0) out.append(el("li", { text: "not used anywhere" }));
      for (const u of r.usedBy) out.append(el("li", { class: "use", text: describeUse(u) }));
    });
    return el("div", {}, b, out);
  }

  // --- the editors of the other files ------------------------------------------------------------

  private formEditor(): HTMLElement {
    const open = this.open!;
    const doc = open.doc;
    const box = el("div", { class: "form-editor", id: `form-${open.kind}` });
    if (doc === null) {
      box.append(el("p", { text: "This file is not valid JSON: fix it in a text editor (the validation list says where)." }));
      return box;
    }
    box.append(this.field("Name", this.text("form-name", doc.name, (v) => (doc.name = v))));
    box.append(this.field("Comment", this.text("form-comment", doc.comment ?? "", (v) => (doc.comment = v))));
    if (open.kind === "behaviour") {
      box.append(
        this.field("Frequency (Hz)", this.number("form-frequency", doc.frequency ?? 30, (v) => (doc.frequency = v))),
        this.field("Deferring (ms)", this.number("form-deferring", doc.deferring ?? 0, (v) => (doc.deferring = v))),
        this.field("Event driven", this.check("form-event-driven", doc.eventDriven, (v) => (doc.eventDriven = v))));
      for (const [key, label] of [["preCondition", "Precondition"], ["runtimeCondition", "Runtime condition"], ["postCondition", "Postcondition"]]) {
        box.append(el("h4", { text: label }), formalismEditor(doc[key], (next) => this.edit(() => (doc[key] = next), key)));
      }
    } else if (open.kind === "tasks") {
      doc.tasks = doc.tasks ?? [];
      for (const t of doc.tasks) {
        const del = el("button", { class: "delete-task", text: "Delete" });
        del.addEventListener("click", async () => {
          const uses = (await api.whereUsed(t.id)).usedBy;
          if (uses.length > 0) return this.showUses(`task ${t.name} is still used`, uses);
          this.edit(() => (doc.tasks = doc.tasks.filter((x: Json) => x !== t)));
        });
        box.append(el("div", { class: "task-row" }, this.text(`task-${t.id}`, t.name, (v) => (t.name = v)), del));
      }
      const name = el("input", { id: "new-task-name", placeholder: "Task name" });
      const add = el("button", { id: "add-task", text: "+ Task" });
      add.addEventListener("click", () => this.edit(() => doc.tasks.push({ id: newId(), name: name.value || "Task", comment: "", taskRepository: doc.id })));
      box.append(el("div", { class: "task-row" }, name, add));
    } else if (open.kind === "roleset") {
      box.append(this.field("Default priority", this.number("form-default-priority", doc.defaultPriority ?? 0.5, (v) => (doc.defaultPriority = v))));
      box.append(this.field("Default role set", this.check("form-default-roleset", doc.defaultRoleSet, (v) => (doc.defaultRoleSet = v))));
      const tasks = this.repository("task");
      const table = el("table", { class: "priorities" });
      table.append(el("tr", {}, el("th", { text: "Role" }), ...tasks.map((t) => el("th", { text: t.name }))));
      for (const r of doc.roles ?? []) {
        r.taskPriorities = r.taskPriorities ?? {};
        const row = el("tr", {}, el("td", {}, this.text(`role-${r.id}`, r.name, (v) => (r.name = v))));
        for (const t of tasks) {
          const key = Object.keys(r.taskPriorities).find((k) => refId(k) === t.id) ?? String(t.id);
          row.append(el("td", {}, this.number(`priority-${r.id}-${t.id}`, r.taskPriorities[key] ?? doc.defaultPriority ?? 0.5, (v) => (r.taskPriorities[key] = v))));
        }
        table.append(row);
      }
      const add = el("button", { id: "add-role", text: "+ Role" });
      add.addEventListener("click", () => this.edit(() => { doc.roles = doc.roles ?? []; doc.roles.push({ id: newId(), name: "Role", comment: "", taskPriorities: {}, characteristics: [], roleSet: doc.id }); }));
      box.append(el("h4", { text: "Task priorities" }), table, add);
    } else if (open.kind === "plantype") {
      doc.annotatedPlans = doc.annotatedPlans ?? [];
      for (const a of doc.annotatedPlans) {
        const ref = refId(a.plan);
        const rm = el("button", { class: "remove-plan", text: "✕" });
        rm.addEventListener("click", () => this.edit(() => (doc.annotatedPlans = doc.annotatedPlans.filter((x: Json) => x !== a))));
        box.append(el("div", { class: "task-row" }, this.check(`activated-${a.id}`, a.activated, (v) => (a.activated = v)), el("span", { text: this.names().get(ref ?? -1) ?? `#${ref}` }), rm));
      }
      box.append(this.field("Add plan", this.select("form-add-plan", [{ id: null, name: "…" }, ...this.repository("plan")], null, (v) => {
        if (v !== null) doc.annotatedPlans.push({ id: newId(), name: "", comment: "", plan: v, activated: true });
      })));
    } else {
      const area = el("textarea", { id: "json-editor", rows: "24" });
      area.value = JSON.stringify(doc, null, 2);
      const apply = el("button", { id: "json-apply", text: "Apply" });
      apply.addEventListener("click", () => {
        try {
          const next = JSON.parse(area.value);
          this.edit(() => { open.doc = next; });
        } catch (e) {
          say(`not JSON: ${e}`, true);
        }
      });
      box.append(area, apply);
    }
    return box;
  }
}
