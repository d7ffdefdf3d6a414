// The plan's state machines drawn as SVG on an unlimited canvas: pan by dragging the background,
// zoom with the wheel. Used by the designer (editable) and by the live monitor (read-only).
import type { Json } from "./api";
import { refId, type Layout, type Point } from "./planDoc";

export { refId };

const SVG = "http://www.w3.org/2000/svg";
export const STATE_RADIUS = 28;

export interface CanvasModel {
  plan: Json;
  layout: Layout;
  selected: number | null;
  errors: Map<number, string[]>;
  current: Set<number>; // states highlighted by the live monitor
  names: Map<number, string>; // ids of tasks, behaviours, plans, conditions -> names
}

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

export function defaultPosition(plan: Json, layout: Layout, id: number): Point {
  const p = layout.positions[String(id)];
  if (p) return p;
  const i = plan.states.findIndex((s: Json) => s.id === id);
  const pos = { x: 140 + (i < 0 ? 0 : i) * 240, y: 220 + ((i < 0 ? 0 : i) % 2) * 70 };
  layout.positions[String(id)] = pos;
  return pos;
}

export function entryPosition(plan: Json, layout: Layout, ep: Json, index: number): Point {
  const p = layout.positions[String(ep.id)];
  if (p) return p;
  const initial = refId(ep.state);
  const s = initial !== null ? defaultPosition(plan, layout, initial) : { x: 140 + index * 240, y: 220 };
  const pos = { x: s.x, y: s.y - 110 };
  layout.positions[String(ep.id)] = pos;
  return pos;
}

export class PlanCanvas {
  readonly root: SVGSVGElement;
  private readonly world: SVGGElement;
  private view = { x: 0, y: 0, scale: 1 };

  constructor(
    host: HTMLElement,
    id: string,
    private readonly hooks: {
      onNodeDown?: (id: number, kind: string, event: MouseEvent) => void;
      onBackgroundClick?: () => void;
    } = {},
  ) {
    this.root = svg("svg", { id, class: "canvas" });
    const defs = svg("defs");
    const marker = svg("marker", { id: `${id}-arrow`, viewBox: "0 0 10 10", refX: 10, refY: 5, markerWidth: 8, markerHeight: 8, orient: "auto-start-reverse" });
    marker.append(svg("path", { d: "M 0 0 L 10 5 L 0 10 z", class: "arrow" }));
    defs.append(marker);
    this.root.append(defs);
    this.world = svg("g", { class: "world" });
    this.root.append(this.world);
    host.append(this.root);
    this.installPanZoom();
  }

  toWorld(clientX: number, clientY: number): Point {
    const r = this.root.getBoundingClientRect();
    return { x: (clientX - r.left - this.view.x) / this.view.scale, y: (clientY - r.top - this.view.y) / this.view.scale };
  }

  get scale(): number {
    return this.view.scale;
  }

  private applyView(): void {
    this.world.setAttribute("transform", `translate(${this.view.x} ${this.view.y}) scale(${this.view.scale})`);
  }

  private installPanZoom(): void {
    let panning: { x: number; y: number; vx: number; vy: number; moved: boolean } | null = null;
    this.root.addEventListener("mousedown", (e) => {
      if ((e.target as Element).closest(".node")) return;
      panning = { x: e.clientX, y: e.clientY, vx: this.view.x, vy: this.view.y, moved: false };
    });
    window.addEventListener("mousemove", (e) => {
      if (!panning) return;
      const dx = e.clientX - panning.x;
      const dy = e.clientY - panning.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) panning.moved = true;
      this.view.x = panning.vx + dx;
      this.view.y = panning.vy + dy;
      this.applyView();
    });
    window.addEventListener("mouseup", () => {
      if (panning && !panning.moved) this.hooks.onBackgroundClick?.();
      panning = null;
    });
    this.root.addEventListener(
      "wheel",
      (e) => {
        e.preventDefault();
        const r = this.root.getBoundingClientRect();
        const mx = e.clientX - r.left;
        const my = e.clientY - r.top;
        const factor = Math.exp(-e.deltaY * 0.0015);
        const scale = Math.min(8, Math.max(0.05, this.view.scale * factor));
        this.view.x = mx - ((mx - this.view.x) * scale) / this.view.scale;
        this.view.y = my - ((my - this.view.y) * scale) / this.view.scale;
        this.view.scale = scale;
        this.applyView();
      },
      { passive: false },
    );
  }

  render(m: CanvasModel): void {
    this.world.replaceChildren();
    const plan = m.plan;
    const pos = (id: number) => defaultPosition(plan, m.layout, id);
    const cls = (base: string, id: number) =>
      base + (m.selected === id ? " selected" : "") + (m.errors.has(id) ? " has-error" : "") + (m.current.has(id) ? " current" : "");
    const title = (g: SVGGElement, id: number) => {
      const errs = m.errors.get(id);
      if (errs) {
        const t = svg("title");
        t.textContent = errs.join("\n");
        g.append(t);
      }
    };
    const down = (g: SVGGElement, id: number, kind: string) =>
      g.addEventListener("mousedown", (e) => {
        e.stopPropagation();
        this.hooks.onNodeDown?.(id, kind, e);
      });

    const syncOf = new Map<number, Json>();
    for (const s of plan.synchronisations ?? []) for (const t of s.syncedTransitions ?? []) syncOf.set(t, s);

    for (const t of plan.transitions) {
      const from = plan.states.find((s: Json) => s.id === refId(t.inState));
      const to = plan.states.find((s: Json) => s.id === refId(t.outState));
      if (!from || !to) continue;
      const a = pos(from.id);
      const b = pos(to.id);
      const dx = b.x - a.x;
      const dy = b.y - a.y;
      const len = Math.max(1, Math.hypot(dx, dy));
      const ux = dx / len;
      const uy = dy / len;
      // A slight bend keeps transitions in both directions apart.
      const nx = -uy * 18;
      const ny = ux * 18;
      const x1 = a.x + ux * STATE_RADIUS, y1 = a.y + uy * STATE_RADIUS;
      const x2 = b.x - ux * (STATE_RADIUS + 2), y2 = b.y - uy * (STATE_RADIUS + 2);
      const cx = (x1 + x2) / 2 + nx, cy = (y1 + y2) / 2 + ny;
      const g = svg("g", { class: cls("node transition", t.id), "data-id": t.id });
      const d = `M ${x1} ${y1} Q ${cx} ${cy} ${x2} ${y2}`;
      g.append(svg("path", { d, class: "hit" }));
      g.append(svg("path", { d, class: "line", "marker-end": `url(#${this.root.id}-arrow)` }));
      const label = svg("text", { x: cx, y: cy - 6, class: "label" });
      const condId = refId(t.condition);
      const cond = condId !== null ? m.names.get(condId) ?? `#${condId}` : "";
      const inline = t.preCondition ? `${t.preCondition.pluginName || "C++"}: ${t.preCondition.conditionString || t.preCondition.name || ""}` : "";
      label.textContent = [t.name, cond, inline].filter((x) => x).join(" · ");
      g.append(label);
      const sync = syncOf.get(t.id);
      if (sync) {
        const s = svg("text", { x: cx, y: cy + 14, class: "sync-label" });
        s.textContent = `⇄ ${sync.name}`;
        g.append(s);
      }
      title(g, t.id);
      down(g, t.id, "transition");
      this.world.append(g);
    }

    plan.entryPoints.forEach((ep: Json, i: number) => {
      const p = entryPosition(plan, m.layout, ep, i);
      const g = svg("g", { class: cls("node entry", ep.id), "data-id": ep.id });
      const initial = refId(ep.state);
      if (initial !== null && plan.states.some((s: Json) => s.id === initial)) {
        const s = pos(initial);
        g.append(svg("line", { x1: p.x, y1: p.y + 18, x2: s.x, y2: s.y - STATE_RADIUS - 2, class: "line", "marker-end": `url(#${this.root.id}-arrow)` }));
      }
      g.append(svg("rect", { x: p.x - 60, y: p.y - 18, width: 120, height: 36, rx: 6, class: "shape" }));
      const label = svg("text", { x: p.x, y: p.y + 5, class: "label" });
      const taskId = refId(ep.task);
      const task = taskId !== null ? m.names.get(taskId) ?? `#${taskId}` : "no task";
      const max = ep.maxCardinality >= 2147483647 ? "∞" : ep.maxCardinality;
      label.textContent = `${task} [${ep.minCardinality}..${max}]`;
      g.append(label);
      title(g, ep.id);
      down(g, ep.id, "entryPoint");
      this.world.append(g);
    });

    for (const s of plan.states) {
      const p = pos(s.id);
      const kind = s.type === "TerminalState" ? (s.success ? "success" : "failure") : "normal";
      const g = svg("g", { class: cls(`node state ${kind}`, s.id), "data-id": s.id, "data-name": s.name });
      g.append(svg("circle", { cx: p.x, cy: p.y, r: STATE_RADIUS, class: "shape" }));
      if (kind !== "normal") g.append(svg("circle", { cx: p.x, cy: p.y, r: STATE_RADIUS - 5, class: "inner" }));
      const label = svg("text", { x: p.x, y: p.y + STATE_RADIUS + 16, class: "label state-name" });
      label.textContent = s.name;
      g.append(label);
      (s.confAbstractPlanWrappers ?? []).forEach((w: Json, i: number) => {
        const t = svg("text", { x: p.x, y: p.y + STATE_RADIUS + 32 + i * 14, class: "uses" });
        const ref = refId(w.abstractPlan);
        t.textContent = (ref !== null && m.names.get(ref)) || `#${ref}`;
        g.append(t);
      });
      title(g, s.id);
      down(g, s.id, "state");
      this.world.append(g);
    }
    this.applyView();
  }
}
