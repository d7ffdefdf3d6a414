// KnowTeam Studio in a real browser: Debian's chromium, headless, driven by playwright-core.
// Started by CTest (studio.browser) with the knowteam binary, the built web app, a plan folder to
// copy, a work folder and the team stand-in that publishes engine messages on the middleware.
// Every wait is Playwright's waiting for a selector or a text, bounded by a timeout; no sleeps.
// With --srsim-map and --wumpus-world it also starts `knowteam srsim serve` and
// `knowteam wumpus serve` on loopback and checks the Studio's live views of them.
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import readline from "node:readline";
import { chromium } from "playwright-core";

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, "")] = process.argv[i + 1];
for (const k of ["knowteam", "web", "fixtures", "work", "screenshots", "publisher"]) {
  if (!args[k]) { console.error(`missing --${k}`); process.exit(2); }
}
const chromiumPath = process.env.KNOWTEAM_CHROMIUM ?? "/usr/bin/chromium";
const TIMEOUT = 15000;

fs.rmSync(args.work, { recursive: true, force: true });
const plans = path.join(args.work, "plans");
fs.mkdirSync(plans, { recursive: true });
fs.cpSync(args.fixtures, plans, { recursive: true });
fs.mkdirSync(args.screenshots, { recursive: true });

// A ConceptNet store for the lookup panel, from the shared household sample when it is there.
const cnCsv = path.join(path.dirname(path.dirname(path.resolve(args.fixtures))), "..", "..", "shared", "conceptnet", "household.csv");
const cnDb = path.join(args.work, "cn.db");
const haveCn = fs.existsSync(cnCsv) &&
  spawnSync(args.knowteam, ["cn", "import", cnCsv, "--db", cnDb, "--quiet"], { stdio: "ignore" }).status === 0;

const children = [];
function stopAll() {
  for (const c of children) if (c.exitCode === null) c.kill("SIGTERM");
}
process.on("exit", stopAll);

// Starts a knowteam command and resolves with the match of `pattern` on its standard output.
function startAndRead(commandArgs, pattern, what) {
  const child = spawn(args.knowteam, commandArgs, { stdio: ["ignore", "pipe", "inherit"] });
  children.push(child);
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`${what} did not start within 20 s`)), 20000);
    child.on("exit", (code) => reject(new Error(`${what} exited with ${code}`)));
    readline.createInterface({ input: child.stdout }).on("line", (line) => {
      const m = line.match(pattern);
      if (m) { clearTimeout(timer); resolve(m); }
    });
  });
}

// The service-robot simulator in real time for long enough, cups beamed often; the Wumpus
// server on a generated 4x4 world for one agent.
let srsim = null;
if (args["srsim-map"]) {
  const m = await startAndRead(["srsim", "serve", args["srsim-map"], "--publish", "tcp://127.0.0.1:*",
    "--commands", "tcp://127.0.0.1:*", "--seconds", "170", "--beam", "0.3", "--seed", "7", "--quiet"],
    /^srsim: agents hear it at (\S+) and send commands to (\S+);/, "srsim serve");
  srsim = { publish: m[1], commands: m[2] };
}
let wumpusServer = null;
const wumpusWorld = path.join(args.work, "w.wwf");
if (args["srsim-map"]) {
  const gen = spawnSync(args.knowteam, ["wumpus", "generate", "--size", "4", "--agents", "1", "--traps", "1",
    "--wumpi", "1", "--seed", "1", "-o", wumpusWorld], { encoding: "utf8" });
  if (gen.status !== 0) throw new Error(`wumpus generate failed: ${gen.stdout}${gen.stderr}`);
  const m = await startAndRead(["wumpus", "serve", wumpusWorld, "--publish", "tcp://127.0.0.1:*",
    "--requests", "tcp://127.0.0.1:*", "--timeout", "170"],
    /^simulator: agents hear it at (\S+) and talk to it at (\S+);/, "wumpus serve");
  wumpusServer = { publish: m[1], requests: m[2] };
}

// Starts the Studio on a free port and reads its addresses from its first lines.
function startStudio() {
  const studioArgs = ["studio", "--plans", plans, "--port", "0", "--web", args.web,
    "--listen", "tcp://127.0.0.1:*", "--codegen-out", path.join(args.work, "codegen")];
  if (haveCn) studioArgs.push("--cn-db", cnDb);
  if (srsim) studioArgs.push("--srsim-map", args["srsim-map"], "--srsim-connect", srsim.publish, "--srsim-commands", srsim.commands);
  if (wumpusServer) studioArgs.push("--wumpus-connect", wumpusServer.publish, "--wumpus-world", wumpusWorld);
  const child = spawn(args.knowteam, studioArgs, { stdio: ["ignore", "pipe", "inherit"] });
  children.push(child);
  return new Promise((resolve, reject) => {
    const found = {};
    const timer = setTimeout(() => reject(new Error("the studio did not start within 20 s")), 20000);
    child.on("exit", (code) => reject(new Error(`the studio exited with ${code}`)));
    readline.createInterface({ input: child.stdout }).on("line", (line) => {
      const m = line.match(/^(studio|monitor): (\S+)/);
      if (m) found[m[1]] = m[2];
      if (found.studio && found.monitor) { clearTimeout(timer); resolve(found); }
    });
  });
}

const results = [];
async function test(name, body) {
  try {
    await body();
    results.push([name, true]);
    console.log(`ok - ${name}`);
  } catch (e) {
    results.push([name, false]);
    console.log(`not ok - ${name}\n${e.stack ?? e}`);
    await page.screenshot({ path: path.join(args.screenshots, `failed-${results.length}.png`) }).catch(() => {});
    // The next scenario starts from a fresh page, not from whatever this one left behind.
    await page.goto(studio).catch(() => {});
  }
}
function expect(condition, message) {
  if (!condition) throw new Error(message);
}

const { studio, monitor } = await startStudio();
// The team: two agents' EngineInfo and PlanTreeInfo; it stops when its standard input closes.
const team = spawn(args.publisher, [monitor, "2000"], { stdio: ["pipe", "ignore", "inherit"] });
children.push(team);

const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
page.setDefaultTimeout(TIMEOUT);
const shot = (name) => page.screenshot({ path: path.join(args.screenshots, `${name}.png`) });
const state = (name) => `#canvas g.state[data-name="${name}"] circle.shape`;
// Asks to delete something still used until the refusal and its places show (a validation that
// is still running from the scenario before may redraw the properties view once): bounded.
async function refusedWithPlaces(button, message, place) {
  for (let attempt = 0; attempt < 3; ++attempt) {
    await page.click(button);
    await page.waitForSelector(`#message:has-text("${message}")`);
    if (await page.waitForSelector(`#where-used li:has-text("${place}")`, { timeout: 5000 })
      .then(() => true, () => false)) return;
  }
  throw new Error(`the places of "${message}" (${place}) never showed`);
}

await test("create a plan, add states, a transition and an entry point with a task, save, reload and see it", async () => {
  await page.goto(studio);
  await page.waitForSelector('.tree-file[data-path="Coffee.pml"]');
  await page.selectOption("#new-kind", "plan");
  await page.fill("#new-name", "Patrol");
  await page.click("#new-create");
  await page.waitForSelector("#open-title:has-text('Patrol.pml')");
  await page.click("#add-state");
  await page.click("#add-state");
  await page.click("#add-success");
  expect((await page.locator("#canvas g.state").count()) === 3, "three states");
  // Undo and redo the last state.
  await page.click("#undo");
  await page.waitForFunction(() => document.querySelectorAll("#canvas g.state").length === 2);
  await page.click("#redo");
  await page.waitForFunction(() => document.querySelectorAll("#canvas g.state").length === 3);
  // An entry point with the task Serve, starting in State1.
  await page.click(state("State1"));
  await page.click("#add-entry");
  await page.waitForSelector("#prop-task");
  await page.selectOption("#prop-task", { label: "Serve" });
  await page.waitForSelector('#canvas g.entry text:has-text("Serve")');
  // Transitions State1 -> State2 -> Success3.
  await page.click("#add-transition");
  await page.click(state("State1"));
  await page.click(state("State2"));
  await page.waitForFunction(() => document.querySelectorAll("#canvas g.transition").length === 1);
  await page.fill("#prop-name", "Arrived");
  await page.click("#add-transition");
  await page.click(state("State2"));
  await page.click(state("Success3"));
  await page.waitForFunction(() => document.querySelectorAll("#canvas g.transition").length === 2);
  await page.click("#save");
  await page.waitForSelector("#message:has-text('saved Patrol.pml (canonical)')");
  await shot("designer-new-plan");
  const saved = JSON.parse(fs.readFileSync(path.join(plans, "Patrol.pml"), "utf8"));
  expect(saved.states.length === 3 && saved.transitions.length === 2 && saved.entryPoints.length === 1, "the file holds the plan");
  expect(saved.entryPoints[0].task === 2, "the entry point names task Serve (2)");
  const check = spawnSync(args.knowteam, ["plan", "check", plans], { encoding: "utf8" });
  expect(check.status === 0, `knowteam plan check accepts the folder: ${check.stdout}${check.stderr}`);

  await page.reload();
  await page.click('.tree-file[data-path="Patrol.pml"]');
  await page.waitForFunction(() => document.querySelectorAll("#canvas g.state").length === 3);
  expect((await page.locator("#canvas g.transition").count()) === 2, "two transitions after reload");
  await page.waitForSelector('#canvas g.entry text:has-text("Serve")');
  await page.waitForSelector('#canvas g.transition text:has-text("Arrived")');
  await page.waitForSelector("#diagnostics .ok");
  await shot("designer-reloaded");
});

await test("a broken reference shows its validation error", async () => {
  const broken = JSON.parse(fs.readFileSync(path.join(plans, "Deliver.pml"), "utf8"));
  broken.id = 700; broken.name = "Broken";
  broken.entryPoints = [{ id: 701, task: 3, state: 710, plan: 700 }];
  broken.states = [{ id: 710, name: "Lost", type: "State", parentPlan: 700, entryPoint: 701,
    confAbstractPlanWrappers: [{ id: 711, abstractPlan: "Nowhere.beh#424242" }], inTransitions: [], outTransitions: [] }];
  broken.transitions = [];
  fs.writeFileSync(path.join(plans, "Broken.pml"), JSON.stringify(broken, null, 2));
  await page.reload();
  await page.click('.tree-file[data-path="Broken.pml"]');
  const error = page.locator(".diagnostic.error", { hasText: "dangling reference" });
  await error.first().waitFor();
  expect((await error.first().textContent()).includes("424242"), "the error names the missing id");
  await page.waitForSelector('#canvas g.state.has-error[data-name="Lost"]');
  await error.first().click();
  await page.waitForSelector("#prop-kind:has-text('state 710')");
  await shot("designer-broken-reference");
  // The fix from the designer: the properties view removes the broken use; saved, the folder loads.
  await page.click(".remove-use");
  await page.click("#save");
  await page.waitForSelector("#message:has-text('saved Broken.pml (canonical)')");
});

await test("deleting a file that is still used is refused with the places", async () => {
  await refusedWithPlaces('.tree-row:has([data-path="RunFor.beh"]) .delete-file',
    "still used in 2 place(s)", "Coffee.pml");
  expect(fs.existsSync(path.join(plans, "RunFor.beh")), "RunFor.beh is still there");
  await page.click('.tree-row:has([data-path="Broken.pml"]) .delete-file');
  await page.waitForSelector("#message:has-text('deleted Broken.pml')");
  expect(!fs.existsSync(path.join(plans, "Broken.pml")), "Broken.pml is gone");
});

await test("generate code from the designer", async () => {
  // Generating again is harmless: a click the page lost while it still redrew after the deletion
  // before is given again (bounded).
  let generated = false;
  for (let attempt = 0; attempt < 3 && !generated; ++attempt) {
    await page.click("#codegen");
    generated = await page.waitForSelector("#message:has-text('generated')", { timeout: 10000 })
      .then(() => true, () => false);
  }
  expect(generated, "the designer never said it generated the code");
  expect(fs.existsSync(path.join(args.work, "codegen", "generated", "Registration.cpp")), "Registration.cpp written");
});

await test("an ASP condition is checked by clingo through the server", async () => {
  await page.click('.tree-file[data-path="Patrol.pml"]');
  await page.waitForSelector("#open-title:has-text('Patrol.pml')");
  await page.click('#canvas g.transition text:has-text("Arrived")');
  await page.waitForSelector("#prop-formalism");
  await page.selectOption("#prop-formalism", "ASP");
  await page.fill("#prop-condition-text", "holds :- arrived(X), not");
  await page.click("#check-condition");
  await page.waitForSelector("#formalism-result.error");
  await page.fill("#prop-condition-text", "holds :- arrived(r1). arrived(r1).");
  await page.click("#check-condition");
  await page.waitForSelector("#formalism-result.ok");
});

await test("a plan's runtime condition is written as a CSP expression and checked", async () => {
  await page.click('.tree-file[data-path="Deliver.pml"]');
  await page.waitForSelector("#open-title:has-text('Deliver.pml')");
  await page.waitForSelector("#plan-runtimeCondition-prop-formalism");
  await page.selectOption("#plan-runtimeCondition-prop-formalism", "CSP");
  await page.fill("#plan-runtimeCondition-prop-condition-text", "distance(x, y) < 0.5 &&");
  await page.click("#plan-runtimeCondition-check-condition");
  await page.waitForSelector("#plan-runtimeCondition-formalism-result.error");
  await page.fill("#plan-runtimeCondition-prop-condition-text", "distance(x, y) < 0.5 && speed <= 2");
  await page.click("#plan-runtimeCondition-check-condition");
  await page.waitForSelector("#plan-runtimeCondition-formalism-result.ok");
});

await test("a behaviour dragged from the repository into a state runs there", async () => {
  await page.click('.tree-file[data-path="Patrol.pml"]');
  await page.waitForSelector("#open-title:has-text('Patrol.pml')");
  // A drag can miss its target while the loaded machine is still laying out the canvas: a few
  // bounded attempts, each waiting for the state first.
  const used = '#canvas g.state[data-name="State2"] text.uses:has-text("RunFor")';
  let dropped = false;
  for (let attempt = 0; attempt < 3 && !dropped; ++attempt) {
    await page.waitForSelector(state("State2"));
    await page.dragAndDrop('#repository .repo-item.behaviour:has-text("RunFor")', state("State2"));
    dropped = await page.waitForSelector(used, { timeout: 5000 }).then(() => true, () => false);
  }
  expect(dropped, "RunFor was dropped into State2");
  await page.fill(".use-parameters", "seconds=0.5");
  await page.press(".use-parameters", "Enter");
  await page.click("#save");
  await page.waitForSelector("#message:has-text('saved Patrol.pml (canonical)')");
  const saved = JSON.parse(fs.readFileSync(path.join(plans, "Patrol.pml"), "utf8"));
  const wrapper = saved.states.find((s) => s.name === "State2").confAbstractPlanWrappers[0];
  expect(wrapper.abstractPlan === 20, "State2 runs RunFor (20)");
  expect(JSON.stringify(wrapper.keyMapping.input).includes('"seconds"'), "with its parameter");
});

await test("deleting a task that is still used is refused with the places", async () => {
  await page.click('.tree-file[data-path="tasks.tsk"]');
  await page.waitForSelector("#form-tasks");
  await refusedWithPlaces(".task-row:has(input[value='Serve']) .delete-task",
    "task Serve is still used", "Patrol.pml");
});

await test("the console adds a rule and the model changes", async () => {
  await page.click("#tab-console");
  const run = async (command, count) => {
    await page.fill("#kb-command", command);
    await page.click("#kb-run");
    await page.waitForFunction((n) => document.querySelectorAll("#kb-history li").length === n, count);
  };
  await run("add base <<END\nrobot(leonardo).\nEND", 1);
  await run("ground base", 2);
  await run("solve", 3);
  await page.waitForSelector("#kb-models:has-text('robot(leonardo)')");
  expect(!(await page.textContent("#kb-models")).includes("mobile"), "no mobile robot yet");
  await run("add rules <<END\nmobile(R) :- robot(R).\nEND", 4);
  await run("ground rules", 5);
  await run("solve", 6);
  await page.waitForSelector("#kb-models:has-text('mobile(leonardo)')");
  await shot("console");
  await page.click("#kb-undo");
  await page.waitForFunction(() => document.querySelectorAll("#kb-history li").length === 5);
  await page.fill("#kb-command", "ground nosuch(");
  await page.click("#kb-run");
  await page.waitForSelector("#kb-output.error");
});

await test("the monitor shows the state of a team running in the test", async () => {
  await page.click("#tab-monitor");
  await page.waitForSelector('.agent-row[data-agent="1001"] .agent-state:has-text("Search")');
  await page.waitForSelector('.agent-row[data-agent="1002"] .agent-state:has-text("Deliver")');
  await page.waitForSelector('#monitor-canvas g.state.current[data-name="Search"]');
  await page.waitForSelector("#monitor-tree:has-text('Coffee/Search')");
  // The agent list is redrawn as messages come in; a click that met a row being replaced is given
  // again (bounded).
  let selected = false;
  for (let attempt = 0; attempt < 3 && !selected; ++attempt) {
    await page.click('.agent-row[data-agent="1002"]');
    selected = await page.waitForSelector('#monitor-canvas g.state.current[data-name="Deliver"]',
      { timeout: 5000 }).then(() => true, () => false);
  }
  expect(selected, "selecting agent 1002 never showed its state Deliver");
  await shot("monitor");
});


await test("a plan with 19-digit ids round-trips unchanged through the designer", async () => {
  // Ids beyond 2^53 lose digits in a browser's JSON.parse unless they travel as strings.
  const P = "1234567890123456789", E = "1234567890123456791", S = "1234567890123456790";
  const text = `{"id": ${P}, "name": "BigIds", "comment": "", "masterPlan": false, "utilityThreshold": 0.1,
  "blackboard": [], "variables": [], "preCondition": null, "runtimeCondition": null,
  "entryPoints": [{"id": ${E}, "name": "", "comment": "", "task": "tasks.tsk#3", "state": ${S}, "plan": ${P},
    "minCardinality": 0, "maxCardinality": 1, "successRequired": false}],
  "states": [{"id": ${S}, "name": "Waiting", "comment": "", "type": "State", "parentPlan": ${P}, "entryPoint": ${E},
    "confAbstractPlanWrappers": [], "inTransitions": [], "outTransitions": []}],
  "transitions": [], "synchronisations": []}`;
  fs.writeFileSync(path.join(plans, "BigIds.pml"), text);
  await page.reload();
  await page.click('.tree-file[data-path="BigIds.pml"]');
  await page.waitForSelector('#canvas g.state[data-name="Waiting"][data-id="1234567890123456790"]');
  // An edit and a save: the ids in the file are the same digits.
  await page.click(state("Waiting"));
  await page.fill("#prop-name", "Idle");
  await page.click("#save");
  await page.waitForSelector("#message:has-text('saved BigIds.pml (canonical)')");
  const saved = fs.readFileSync(path.join(plans, "BigIds.pml"), "utf8");
  expect(/"id": 1234567890123456789\b/.test(saved), `the plan keeps its id: ${saved.slice(0, 200)}`);
  expect(/"id": 1234567890123456790\b/.test(saved) && saved.includes('"Idle"'), "the state keeps its id and its new name");
  expect(/"parentPlan": 1234567890123456789\b/.test(saved), "the state's parent plan is the same id");
  expect(/"id": 1234567890123456791\b/.test(saved), "the entry point keeps its id");
  fs.rmSync(path.join(plans, "BigIds.pml"));
});

if (srsim) {
  const attr = async (name) => Number(await page.getAttribute("#srsim", name));
  // Sends a command line until `done` holds: PUB/SUB may drop what is sent before the Studio's
  // connection to the simulator stands; at most 5 attempts, each waiting up to 3 s.
  async function sendUntil(line, done) {
    for (let attempt = 0; attempt < 5; ++attempt) {
      await page.fill("#sr-command", line);
      await page.click("#sr-send");
      await page.waitForSelector(`#sr-result.ok:has-text('sent "${line}"')`);
      if (await page.waitForFunction(done, null, { timeout: 3000 }).then(() => true, () => false)) return;
    }
    throw new Error(`"${line}" never took effect`);
  }

  await test("the service-robot panel draws the simulator's robots and cups and they move", async () => {
    await page.click("#tab-srsim");
    await page.waitForSelector("#srsim[data-cups='3'][data-doors]");
    expect((await attr("data-open-doors")) < (await attr("data-doors")), "a closed door is drawn closed");
    await sendUntil("spawn 1 6 5", () => document.querySelector("#srsim")?.getAttribute("data-robots") === "1");
    await page.waitForSelector('#sr-agents tr.sr-agent.robot[data-agent="1"]');
    const before = await page.getAttribute("#srsim", "data-positions");
    await sendUntil("move 1 right", () => /r1@7,5/.test(document.querySelector("#srsim")?.getAttribute("data-positions") ?? ""));
    await page.waitForSelector('#sr-log li:has-text("move right done")');
    // Cups are beamed about every 0.3 s: the positions change without anyone asking.
    await page.waitForFunction((b) => {
      const now = document.querySelector("#srsim")?.getAttribute("data-positions") ?? "";
      return now.replace(/r1@\S+/, "") !== b.replace(/r1@\S+/, "") && /c\d+@/.test(now);
    }, before);
    const pixels = await page.evaluate(() => {
      const c = document.querySelector("#sr-canvas");
      return c.width * c.height > 0 ? c.getContext("2d").getImageData(0, 0, c.width, c.height).data.some((v, i) => i % 4 === 2 && v > 200) : false;
    });
    expect(pixels, "the canvas is drawn");
    await shot("srsim-panel");
  });

  await test("a transport task sent from the panel is listed, and a bad line is refused", async () => {
    await page.click("#tab-srsim");
    await sendUntil("task", () => document.querySelectorAll("#sr-tasks li.sr-task-item").length >= 1);
    await page.waitForSelector("#sr-tasks li:has-text('cup to')");
    await sendUntil("teach likely(cup, kitchen).", () => [...document.querySelectorAll("#sr-log li")].some((l) => l.textContent.includes("taught: likely(cup, kitchen).")));
    await page.fill("#sr-command", "fly 1 home");
    await page.click("#sr-send");
    await page.waitForSelector("#sr-result.error:has-text(\"unknown verb 'fly'\")");
    await shot("srsim-task");
  });

  await test("a robot whose engine publishes to the monitor shows its role, plan, state and task", async () => {
    // The team stand-in's agent 1001 is in state Search; a robot 1001 in the simulator is it.
    await page.click("#tab-srsim");
    await sendUntil("spawn 1001 9 6", () => document.querySelector('#sr-agents tr[data-agent="1001"]') !== null);
    await page.waitForSelector('#sr-agents tr[data-agent="1001"] .sr-state:has-text("Search")');
    await page.waitForSelector('#sr-agents tr[data-agent="1001"] .sr-role:has-text("Robot")');
    await shot("srsim-engines");
  });

  await test("the simulator the Studio runs itself is started and stopped from the panel", async () => {
    await page.click("#tab-srsim");
    await page.waitForSelector("#srsim[data-running='external'] #sr-start:disabled");
    const m = await startAndRead(["studio", "--plans", plans, "--port", "0", "--web", args.web,
      "--srsim-map", args["srsim-map"], "--srsim-run"], /^studio: (\S+)/, "a second studio");
    try {
      await page.goto(`${m[1]}#srsim`);
      await page.waitForSelector("#srsim[data-running='false'][data-cups='3'] #sr-stop:disabled");
      await page.click("#sr-start");
      await page.waitForSelector("#srsim[data-running='true']");
      await sendUntil("spawn 1 6 5", () => document.querySelector("#srsim")?.getAttribute("data-robots") === "1");
      await page.click("#sr-stop");
      await page.waitForSelector("#srsim[data-running='false'] #sr-start:enabled");
      await shot("srsim-run-stopped");
    } finally {
      await page.goto(studio);
    }
  });
}

if (wumpusServer) {
  await test("the Wumpus view shows a game played against the server", async () => {
    await page.click("#tab-wumpus");
    await page.waitForSelector("#wumpus[data-size='4']");
    // The agent plays only now, with the Studio listening.
    const agent = spawn(args.knowteam, ["wumpus", "agent", "--id", "1", "--server", wumpusServer.publish,
      "--requests", wumpusServer.requests, "--agents", "1", "--timeout", "60"], { stdio: ["ignore", "ignore", "inherit"] });
    children.push(agent);
    await page.waitForSelector("#wumpus[data-agents='1']", { timeout: 30000 });
    await page.waitForSelector("#wumpus-agents tr.wumpus-agent[data-agent='1']");
    // Seed 1's world is one the ASP agent solves (18 actions): the view follows it to the end.
    // The server's GameOver did not reach the Studio in a trial (the server exits right after
    // publishing it); the agent's own status in the last ActionResponse always does.
    await page.waitForSelector("#wumpus[data-playing='0'][data-gold-carried='1']", { timeout: 60000 });
    await page.waitForSelector("#wumpus-agents tr[data-agent='1'] .wumpus-state:has-text('left the caves')");
    expect(Number(await page.getAttribute("#wumpus", "data-visited")) >= 2, "the agent visited caves");
    await page.waitForSelector("#wumpus-log li:has-text('agent 1 grab')");
    await shot("wumpus-view");
  });
}

if (haveCn) {
  await test("the ConceptNet panel looks up edges", async () => {
    await page.click("#tab-conceptnet");
    await page.fill("#cn-query", "AtLocation(cup, _)");
    await page.click("#cn-run");
    await page.waitForSelector("#cn-results .cn-edge");
    await page.waitForSelector("#cn-results .cn-edge td:has-text('cs_AtLocation(cup,')");
    await shot("conceptnet");
    // The edges as facts into the console's knowledge base (add + ground, two history entries).
    await page.click("#cn-teach");
    await page.waitForSelector("#message:has-text('commonsense fact(s)')");
    await page.click("#tab-console");
    await page.waitForSelector("#kb-history li:has-text('add commonsense')");
    await page.waitForSelector("#kb-history li:has-text('ground commonsense')");
  });
}

// The console on a running agent's knowledge base: `knowteam agent` with alice as its teacher
// and mallory as a peer who is no teacher, each Studio started with --kb-connect as one of them.
const agentDir = path.join(args.work, "agent");
fs.mkdirSync(agentDir, { recursive: true });
for (const who of ["alice", "leonardo", "mallory"]) {
  const made = spawnSync(args.knowteam, ["identity", "make", who, "--dir", agentDir], { encoding: "utf8" });
  if (made.status !== 0) throw new Error(`identity make ${who} failed: ${made.stdout}${made.stderr}`);
}
fs.writeFileSync(path.join(agentDir, "cups.lp"), "cup(c1). cup(c2).\n");
fs.writeFileSync(path.join(agentDir, "agent.json"), JSON.stringify({
  identity: "leonardo.id", inbox: `ipc://${agentDir}/inbox`, outbox: `ipc://${agentDir}/outbox`,
  journal: "leonardo.journal", programs: ["cups.lp"],
  peers: [{ identity: "alice.pub", role: "human" }, { identity: "mallory.pub", role: "human" }],
  teachers: ["alice"],
}));
const agentAt = await startAndRead(["agent", "--config", path.join(agentDir, "agent.json")],
  /listening: inbox (\S+), outbox (\S+);/, "knowteam agent");
function startConsoleStudio(who) {
  const child = spawn(args.knowteam, ["studio", "--plans", plans, "--port", "0", "--web", args.web,
    "--kb-connect", agentAt[1], agentAt[2], "--kb-agent", path.join(agentDir, "leonardo.pub"),
    "--kb-identity", path.join(agentDir, `${who}.id`), "--kb-timeout", "10"], { stdio: ["ignore", "pipe", "inherit"] });
  children.push(child);
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("the console studio did not start within 20 s")), 20000);
    child.on("exit", (code) => reject(new Error(`the console studio exited with ${code}`)));
    readline.createInterface({ input: child.stdout }).on("line", (line) => {
      const m = line.match(/^studio: (\S+)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
  });
}

await test("the console on a running agent adds a rule, the model changes, and undo takes it back", async () => {
  await page.goto(await startConsoleStudio("alice"));
  await page.click("#tab-console");
  await page.waitForSelector("#kb-target:has-text('agent leonardo')");
  const run = async (command, count) => {
    await page.fill("#kb-command", command);
    await page.click("#kb-run");
    await page.waitForFunction((n) => document.querySelectorAll("#kb-history li").length === n, count);
  };
  await run("solve", 1);
  await page.waitForSelector("#kb-models:has-text('cup(c1)')");
  expect(!(await page.textContent("#kb-models")).includes("graspable"), "nothing graspable yet");
  await run("add taught <<END\ngraspable(X) :- cup(X).\nEND", 2);
  await run("ground taught", 3);
  await run("solve", 4);
  await page.waitForSelector("#kb-models:has-text('graspable(c1) graspable(c2)')");
  await run("register graspable(wildcard)", 5);
  await page.waitForSelector("#kb-queries li:has-text('register graspable(wildcard)')");
  await shot("console-agent");
  // Undo the registration, then the ground: the rule's guard is false again, the model as before.
  await page.click("#kb-undo");
  await page.waitForFunction(() => document.querySelectorAll("#kb-history li").length === 4);
  await page.click("#kb-undo");
  await page.waitForFunction(() => document.querySelectorAll("#kb-history li").length === 2);
  await page.waitForSelector("#kb-output:has-text('undone: ground taught')");
  await page.waitForSelector("#kb-models:has-text('cup(c1)')");
  expect(!(await page.textContent("#kb-models")).includes("graspable"), "the undone rule is gone from the model");
  // And the add itself: its guard released.
  await page.click("#kb-undo");
  await page.waitForFunction(() => document.querySelectorAll("#kb-history li").length === 1);
  await page.waitForSelector("#kb-output:has-text('undone: add taught')");
  await run("ground nosuch(", 1).catch(() => {});
  await page.waitForSelector("#kb-output.error");
});

await test("an identity that is no teacher of the agent is refused by its console", async () => {
  await page.goto(await startConsoleStudio("mallory"));
  await page.click("#tab-console");
  await page.waitForSelector("#kb-output.error:has-text('mallory is not a teacher of leonardo')");
  await page.fill("#kb-command", "add base <<END\nowner(c1, mallory).\nEND");
  await page.click("#kb-run");
  await page.waitForSelector("#kb-output.error:has-text('mallory is not a teacher of leonardo')");
  expect((await page.$$("#kb-history li")).length === 0, "nothing in mallory's history");
  await shot("console-refused");
});

await browser.close();
team.stdin.end();
stopAll();
const passed = results.filter(([, ok]) => ok).length;
const failed = results.length - passed;
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
