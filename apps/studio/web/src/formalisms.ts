// Constraint formalisms as plugins: each condition chooses one (its `pluginName`), and the
// plugin gives the editor for its text. New formalisms register here; nothing else changes.
import { api, el, type Json } from "./api";
import { newId } from "./planDoc";

export interface Formalism {
  id: string; // stored as the condition's pluginName
  label: string;
  placeholder: string;
  // Checks the text; resolves to an error message or null.
  check(text: string): Promise<string | null>;
}

// CSP expressions: comparisons and arithmetic over variables and numbers, joined by and/or/not.
function checkCsp(text: string): string | null {
  const tokens = text.match(/\s*([A-Za-z_][A-Za-z0-9_.]*|\d+(?:\.\d+)?|<=|>=|==|!=|&&|\|\||[-+*/()<>!,])/g);
  const joined = (tokens ?? []).join("").replace(/\s+/g, "");
  if (!tokens || joined !== text.replace(/\s+/g, "")) return "unexpected character in the expression";
  const t = tokens.map((x) => x.trim());
  let i = 0;
  const peek = () => t[i];
  const eat = (x: string) => (t[i] === x ? (i++, true) : false);
  const primary = (): boolean => {
    if (eat("(")) return expr() && eat(")");
    if (eat("-") || eat("!") || eat("not")) return primary();
    const x = peek();
    if (x === undefined || !/^[A-Za-z_\d]/.test(x)) return false;
    i++;
    if (eat("(")) {
      if (!eat(")")) {
        do if (!expr()) return false; while (eat(","));
        return eat(")");
      }
    }
    return true;
  };
  const binary = ["+", "-", "*", "/", "<", ">", "<=", ">=", "==", "!=", "&&", "||", "and", "or"];
  const expr = (): boolean => {
    if (!primary()) return false;
    while (peek() !== undefined && binary.includes(peek())) {
      i++;
      if (!primary()) return false;
    }
    return true;
  };
  if (!expr() || i !== t.length) return `syntax error at token ${i + 1} ('${t[i] ?? "end"}')`;
  return null;
}

export const formalisms: Formalism[] = [
  { id: "DefaultPlugin", label: "C++ code", placeholder: "what the generated C++ condition checks (knowteam codegen writes its class)", check: async () => null },
  {
    id: "ASP",
    label: "ASP (clingo)",
    placeholder: "holds :- cupFound(C), not broken(C).",
    check: async (text) => {
      const r = await api.aspCheck(text);
      return r.ok ? null : r.message;
    },
  },
  { id: "CSP", label: "CSP expression", placeholder: "distance(x, y) < 0.5 && speed <= 2", check: async (text) => checkCsp(text) },
];

// The editor of one condition (inline: a transition's preCondition, a behaviour's or a plan's
// conditions). `prefix` tells several editors on one view apart ("" for the first: the ids
// prop-formalism, prop-condition-text, check-condition, formalism-result).
export function formalismEditor(condition: Json | null, change: (next: Json | null) => void, prefix = ""): HTMLElement {
  const box = el("div", { class: "formalism" });
  const select = el("select", { id: `${prefix}prop-formalism` });
  select.append(el("option", { value: "", text: "(no inline condition)" }));
  for (const f of formalisms) select.append(el("option", { value: f.id, text: f.label }));
  select.value = condition ? formalisms.find((f) => f.id === condition.pluginName)?.id ?? "DefaultPlugin" : "";
  const area = el("textarea", { id: `${prefix}prop-condition-text`, rows: "4" });
  const result = el("div", { id: `${prefix}formalism-result` });
  const checkButton = el("button", { id: `${prefix}check-condition`, text: "Check" });
  const current = () => formalisms.find((f) => f.id === select.value);
  const show = () => {
    const f = current();
    area.style.display = f ? "" : "none";
    checkButton.style.display = f ? "" : "none";
    area.placeholder = f?.placeholder ?? "";
  };
  area.value = condition?.conditionString ?? "";
  let edited: Json | null = condition;
  select.addEventListener("change", () => {
    const f = current();
    edited = f ? { id: edited?.id ?? newId(), name: edited?.name ?? "", comment: edited?.comment ?? "", conditionString: area.value, pluginName: f.id, enabled: true, variables: edited?.variables ?? [], quantifiers: edited?.quantifiers ?? [] } : null;
    change(edited);
    show();
  });
  area.addEventListener("input", () => {
    if (!edited) return;
    edited = { ...edited, conditionString: area.value };
    change(edited);
  });
  checkButton.addEventListener("click", async () => {
    const f = current();
    if (!f) return;
    result.textContent = "checking…";
    const error = await f.check(area.value);
    result.textContent = error === null ? `${f.label}: ok` : `${f.label}: ${error}`;
    result.className = error === null ? "ok" : "error";
  });
  show();
  box.append(el("label", { class: "field" }, el("span", { text: "Inline condition" }), select), area, checkButton, result);
  return box;
}
