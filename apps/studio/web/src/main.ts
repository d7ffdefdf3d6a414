// KnowTeam Studio's front end: six views over the server's JSON API.
import "./style.css";
import { ConceptNetPanel } from "./conceptnet";
import { Console } from "./console";
import { Designer } from "./designer";
import { Monitor } from "./monitor";
import { ServiceRobotPanel } from "./srsim";
import { WumpusPanel } from "./wumpus";
import { el, say } from "./api";

const app = document.getElementById("app")!;
const panes: Record<string, HTMLElement> = {};
for (const name of ["designer", "console", "monitor", "srsim", "wumpus", "conceptnet"]) {
  panes[name] = el("div", { class: "pane", id: `pane-${name}` });
  app.append(panes[name]);
}
const designer = new Designer(panes.designer);
const kbConsole = new Console(panes.console);
const monitor = new Monitor(panes.monitor);
const srsim = new ServiceRobotPanel(panes.srsim);
const wumpus = new WumpusPanel(panes.wumpus);
new ConceptNetPanel(panes.conceptnet);

const started = new Set<string>();
async function show(tab: string): Promise<void> {
  for (const [name, pane] of Object.entries(panes)) pane.style.display = name === tab ? "" : "none";
  for (const b of Array.from(document.querySelectorAll(".tab"))) b.classList.toggle("active", b.getAttribute("data-tab") === tab);
  if (started.has(tab)) return;
  started.add(tab);
  try {
    if (tab === "designer") await designer.start();
    if (tab === "console") await kbConsole.start();
    if (tab === "monitor") await monitor.start();
    if (tab === "srsim") await srsim.start();
    if (tab === "wumpus") await wumpus.start();
  } catch (e) {
    say(String(e), true);
  }
  document.body.setAttribute(`data-${tab}-ready`, "true");
}
for (const b of Array.from(document.querySelectorAll(".tab"))) {
  b.addEventListener("click", () => void show(b.getAttribute("data-tab")!));
}
void show(location.hash.slice(1) || "designer");
