// The Studio server's JSON API (apps/studio/src/StudioServer.cpp).
export type Json = any; // eslint-disable-line @typescript-eslint/no-explicit-any

export interface Diagnostic {
  severity: "error" | "warning";
  file: string;
  element: number | null;
  pointer: string;
  reason: string;
  text: string;
  line?: number;
}

export interface ElementUse {
  file: string;
  pointer: string;
  holder: number;
  holderName: string;
  field: string;
}

export interface TreeFile {
  path: string;
  kind: string;
  id?: number;
  name: string;
  valid: boolean;
  elements: { id: number; name: string; kind: string }[];
}

export class ApiError extends Error {
  constructor(message: string, readonly body: Json) {
    super(message);
  }
}

async function call(method: string, url: string, body?: Json): Promise<Json> {
  const response = await fetch(url, {
    method,
    headers: body === undefined ? {} : { "Content-Type": "application/json" },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const data = await response.json(); // ids beyond 2^53 arrive as strings (toId)
  if (!response.ok) throw new ApiError(data.error ?? response.statusText, data);
  return data;
}

const q = encodeURIComponent;

export const api = {
  info: () => call("GET", "/api/info"),
  tree: (): Promise<{ root: string; files: TreeFile[] }> => call("GET", "/api/tree"),
  file: (path: string) => call("GET", `/api/file?path=${q(path)}`),
  save: (path: string, document: Json, layout: Json) =>
    call("PUT", `/api/file?path=${q(path)}`, { document, layout }),
  remove: (path: string) => call("DELETE", `/api/file?path=${q(path)}`),
  validate: (path?: string, document?: Json): Promise<{ diagnostics: Diagnostic[] }> =>
    call("POST", "/api/validate", path === undefined ? {} : { path, document }),
  whereUsed: (id: number): Promise<{ usedBy: ElementUse[] }> => call("GET", `/api/where-used?id=${id}`),
  codegen: () => call("POST", "/api/codegen"),
  aspCheck: (program: string) => call("POST", "/api/asp/check", { program }),
  kb: () => call("GET", "/api/kb"),
  kbRun: (command: string) => call("POST", "/api/kb", { command }),
  kbUndo: () => call("POST", "/api/kb/undo"),
  monitor: () => call("GET", "/api/monitor"),
  srsimMap: () => call("GET", "/api/srsim/map"),
  srsimCommand: (line: string) => call("POST", "/api/srsim/command", { line }),
  srsimStart: () => call("POST", "/api/srsim/start"),
  srsimStop: () => call("POST", "/api/srsim/stop"),
  conceptNet: (query: string) => call("GET", `/api/cn?q=${q(query)}`),
};

// An element id as the server sends it: a number, or for ids beyond 2^53 (which a double cannot
// hold) the string of its digits (apps/studio/include/knowteam/studio/JsonIds.hpp). Text from the
// DOM (data-id, select values) becomes an id here, never through Number() alone.
export function toId(text: string | null | undefined): number | null {
  if (text === null || text === undefined || !/^-?[0-9]+$/.test(text.trim())) return null;
  const n = Number(text);
  return (Number.isSafeInteger(n) ? n : text.trim()) as number;
}

export function describeUse(u: ElementUse): string {
  return `${u.file} ${u.pointer}` + (u.holderName ? ` (${u.holderName}, ${u.holder})` : ` (${u.holder})`);
}

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "text") e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

export function say(text: string, isError = false): void {
  const m = document.getElementById("message")!;
  m.textContent = text;
  m.className = isError ? "error" : "";
}
