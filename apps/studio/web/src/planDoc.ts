// A plan document in the canonical element shape (docs/formats/plans.md) with its layout, and
// the edits the designer makes on it. Every edit goes through History, so it can be undone.
import { toId, type Json } from "./api";

export interface Point {
  x: number;
  y: number;
}

export interface Layout {
  positions: Record<string, Point>;
}

// A reference as the designer files write it: 42, "42", "#42" or "File.ext#42".
export function refId(value: Json): number | null {
  if (value === null || value === undefined) return null;
  if (typeof value === "number") return value;
  return toId(String(value).split("#").pop());
}

let counter = 0;
// 64-bit ids unique in the model: milliseconds times 1000 plus a counter stays below 2^53.
export function newId(): number {
  counter = (counter + 1) % 1000;
  return Date.now() * 1000 + counter;
}

export function emptyPlan(name: string): Json {
  const id = newId();
  return {
    id,
    name,
    comment: "",
    masterPlan: false,
    utilityThreshold: 0.1,
    blackboard: [],
    variables: [],
    preCondition: null,
    runtimeCondition: null,
    entryPoints: [],
    states: [],
    transitions: [],
    synchronisations: [],
  };
}

export function newState(plan: Json, kind: "State" | "Success" | "Failure", name: string): Json {
  const s: Json = {
    id: newId(),
    name,
    comment: "",
    type: kind === "State" ? "State" : "TerminalState",
    parentPlan: plan.id,
    entryPoint: null,
    confAbstractPlanWrappers: [],
    variableBindings: [],
    inTransitions: [],
    outTransitions: [],
  };
  if (kind !== "State") {
    s.success = kind === "Success";
    s.postCondition = null;
  }
  plan.states.push(s);
  return s;
}

export function newEntryPoint(plan: Json, task: number | null, state: number | null): Json {
  const ep: Json = {
    id: newId(),
    name: "",
    comment: "",
    task,
    state,
    plan: plan.id,
    minCardinality: 0,
    maxCardinality: 2147483647,
    successRequired: false,
  };
  plan.entryPoints.push(ep);
  return ep;
}

export function newTransition(plan: Json, from: number, to: number, condition: number | null): Json {
  const t: Json = {
    id: newId(),
    name: "",
    comment: "",
    inState: from,
    outState: to,
    condition,
    preCondition: null,
    synchronisation: null,
    keyMapping: { input: [], output: [] },
  };
  plan.transitions.push(t);
  return t;
}

export function newSynchronisation(plan: Json, transitions: number[]): Json {
  const s: Json = {
    id: newId(),
    name: "Sync",
    comment: "",
    plan: plan.id,
    syncedTransitions: transitions,
    talkTimeout: 30,
    syncTimeout: 10000,
    failOnSyncTimeout: false,
  };
  plan.synchronisations = plan.synchronisations ?? [];
  plan.synchronisations.push(s);
  for (const t of plan.transitions) if (transitions.includes(t.id)) t.synchronisation = s.id;
  return s;
}

// Removes an element of the plan and everything that refers to it inside the plan.
export function removeElement(plan: Json, id: number): void {
  plan.states = plan.states.filter((s: Json) => s.id !== id);
  plan.transitions = plan.transitions.filter((t: Json) => t.id !== id && t.inState !== id && t.outState !== id);
  plan.entryPoints = plan.entryPoints.filter((e: Json) => e.id !== id);
  for (const e of plan.entryPoints) if (e.state === id) e.state = null;
  plan.synchronisations = (plan.synchronisations ?? []).filter((s: Json) => s.id !== id);
  const syncIds = new Set(plan.synchronisations.map((s: Json) => s.id));
  const transitionIds = new Set(plan.transitions.map((t: Json) => t.id));
  for (const t of plan.transitions) if (t.synchronisation !== null && !syncIds.has(t.synchronisation)) t.synchronisation = null;
  for (const s of plan.synchronisations) s.syncedTransitions = s.syncedTransitions.filter((t: number) => transitionIds.has(t));
  for (const s of plan.states) {
    s.confAbstractPlanWrappers = (s.confAbstractPlanWrappers ?? []).filter((w: Json) => w.id !== id);
  }
}

// The back-references the loader checks, recomputed from the forward ones before saving.
export function normalise(plan: Json): Json {
  for (const s of plan.states) {
    s.parentPlan = plan.id;
    s.inTransitions = plan.transitions.filter((t: Json) => refId(t.outState) === s.id).map((t: Json) => t.id);
    s.outTransitions = plan.transitions.filter((t: Json) => refId(t.inState) === s.id).map((t: Json) => t.id);
    const ep = plan.entryPoints.find((e: Json) => refId(e.state) === s.id);
    s.entryPoint = ep ? ep.id : null;
  }
  for (const e of plan.entryPoints) e.plan = plan.id;
  for (const s of plan.synchronisations ?? []) s.plan = plan.id;
  return plan;
}

export function findElement(plan: Json, id: number): { kind: string; element: Json } | null {
  for (const s of plan.states) if (s.id === id) return { kind: "state", element: s };
  for (const t of plan.transitions) if (t.id === id) return { kind: "transition", element: t };
  for (const e of plan.entryPoints) if (e.id === id) return { kind: "entryPoint", element: e };
  for (const s of plan.synchronisations ?? []) if (s.id === id) return { kind: "synchronisation", element: s };
  for (const s of plan.states)
    for (const w of s.confAbstractPlanWrappers ?? []) if (w.id === id) return { kind: "wrapper", element: w };
  if (plan.id === id) return { kind: "plan", element: plan };
  return null;
}

// Snapshots of the whole document before each edit: undo and redo without limits of kind.
export class History {
  private undos: string[] = [];
  private redos: string[] = [];

  constructor(private readonly limit = 500) {}

  record(current: Json): void {
    this.undos.push(JSON.stringify(current));
    if (this.undos.length > this.limit) this.undos.shift();
    this.redos = [];
  }
  undo(current: Json): Json | null {
    const previous = this.undos.pop();
    if (previous === undefined) return null;
    this.redos.push(JSON.stringify(current));
    return JSON.parse(previous);
  }
  redo(current: Json): Json | null {
    const next = this.redos.pop();
    if (next === undefined) return null;
    this.undos.push(JSON.stringify(current));
    return JSON.parse(next);
  }
  canUndo(): boolean {
    return this.undos.length > 0;
  }
  canRedo(): boolean {
    return this.redos.length > 0;
  }
  clear(): void {
    this.undos = [];
    this.redos = [];
  }
}
