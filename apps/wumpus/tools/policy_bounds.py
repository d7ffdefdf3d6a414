#!/usr/bin/env python3
"""Bounds on a single agent's costs (issue 10): a Python model of the ASP agent's policy
(apps/wumpus/asp/agent.lp: the same inference, goal ranking, risk and shares, turn-aware
cheapest ways; ties broken differently), played on the worlds `wumpus_costs --worlds-json FILE`
writes, beside variants of it. The variant that matters for the goal of 23 actions is a
cheating explorer that knows where the gold is and always explores the safe cave nearest to it
first: no sound exploration order can beat it by much, so it shows how far ordering alone can
bring the mean down. Another shows the selection in the mean: an agent that is never brave
solves only the worlds that need no brave move, and needs fewer actions on those.

  python3 policy_bounds.py worlds1.json [worlds2.json ...]
"""
import json, sys, heapq, itertools
from collections import deque

DIRS = ['up', 'right', 'down', 'left']
DELTA = {'up': (0, 1), 'right': (1, 0), 'down': (0, -1), 'left': (-1, 0)}
def left(h): return DIRS[(DIRS.index(h) + 3) % 4]
def right(h): return DIRS[(DIRS.index(h) + 1) % 4]
def turns(a, b):
    d = (DIRS.index(b) - DIRS.index(a)) % 4
    return [0, 1, 2, 1][d]

class World:
    def __init__(self, j):
        self.n = j['size']; self.traps = {tuple(c) for c in j['traps']}
        self.wumpi = {tuple(c) for c in j['wumpi']}; self.gold = tuple(j['gold'])
        self.spawn = tuple(j['spawn']); self.heading = j['heading']
    def inside(self, c): return 0 <= c[0] < self.n and 0 <= c[1] < self.n
    def adj(self, c):
        return [(c[0]+dx, c[1]+dy) for dx, dy in DELTA.values() if self.inside((c[0]+dx, c[1]+dy))]
    def senses(self, c):
        return (any(a in self.wumpi for a in self.adj(c)), any(a in self.traps for a in self.adj(c)))

class Knowledge:
    def __init__(self, w):
        self.w = w; self.visited = {}; self.nowumpus = set(); self.glitter = set()
    def infer(self):
        w = self.w; n = w.n
        cells = [(x, y) for x in range(n) for y in range(n)]
        now = set(self.visited) | self.nowumpus; notrap = set(self.visited)
        for c, (st, br) in self.visited.items():
            for a in w.adj(c):
                if not st: now.add(a)
                if not br: notrap.add(a)
        self.no_wumpus = now; self.no_trap = notrap
        self.safe = {c for c in cells if c in now and c in notrap}
        self.kw = set(); self.kt = set(); self.share = {}
        for c, (st, br) in self.visited.items():
            if st:
                s = [a for a in w.adj(c) if a not in now]
                if len(s) == 1: self.kw.add(s[0])
                for a in s: self.share[a] = self.share.get(a, 0) + 60 // len(s)
            if br:
                s = [a for a in w.adj(c) if a not in notrap]
                if len(s) == 1: self.kt.add(s[0])
                for a in s: self.share[a] = self.share.get(a, 0) + 60 // len(s)
        self.frontier = {c for c in cells if c not in self.visited and any(a in self.visited for a in w.adj(c))}
    def risk(self, c): return (c not in self.no_wumpus) + (c not in self.no_trap)

def dijkstra(w, start, heading, open_):
    # cost to each (cell, heading) through open cells
    dist = {(start, heading): 0}; pq = [(0, start, heading)]; prev = {}
    while pq:
        d, c, h = heapq.heappop(pq)
        if dist.get((c, h)) != d: continue
        nx = [((c, left(h)), d+1), ((c, right(h)), d+1)]
        f = (c[0]+DELTA[h][0], c[1]+DELTA[h][1])
        if f in open_: nx.append(((f, h), d+1))
        for s, nd in nx:
            if nd < dist.get(s, 1 << 30):
                dist[s] = nd; prev[s] = (c, h); heapq.heappush(pq, (nd, s[0], s[1]))
    return dist, prev

def path_actions(prev, start, end):
    acts = []; s = end
    while s != start:
        p = prev[s]
        if p[0] != s[0]: acts.append('move')
        elif right(p[1]) == s[1]: acts.append('turn_right')
        else: acts.append('turn_left')
        s = p
    return acts[::-1]

def play(w, policy, trace=False):
    k = Knowledge(w); pos = w.spawn; h = w.heading; gold = False; arrow = True
    actions = 0; log = []
    def perceive():
        k.visited[pos] = w.senses(pos)
        if pos == w.gold: k.glitter.add(pos)
    perceive()
    alive = True; wumpi = set(w.wumpi)
    plan = []
    while actions < 250:
        k.infer()
        if not plan:
            plan, mode = policy(k, pos, h, gold, arrow)
            if trace: log.append((actions, pos, h, mode, list(plan)))
        a = plan.pop(0); actions += 1
        changed = False
        if a == 'turn_left': h = left(h)
        elif a == 'turn_right': h = right(h)
        elif a == 'move':
            f = (pos[0]+DELTA[h][0], pos[1]+DELTA[h][1])
            if w.inside(f):
                pos = f
                if pos in w.traps or pos in wumpi: return dict(gold=False, died=True, actions=actions, log=log)
                before = k.visited.get(pos)
                k.visited[pos] = (any(x in wumpi for x in w.adj(pos)), any(x in w.traps for x in w.adj(pos)))
                if pos == w.gold and pos not in k.glitter: k.glitter.add(pos); changed = True
                if before != k.visited[pos]: changed = True
        elif a == 'shoot':
            if arrow:
                arrow = False; c = pos
                while True:
                    c = (c[0]+DELTA[h][0], c[1]+DELTA[h][1])
                    if not w.inside(c): break
                    wumpi.discard(c); k.nowumpus.add(c)
                k.visited[pos] = (any(x in wumpi for x in w.adj(pos)), k.visited[pos][1])
            changed = True
        elif a == 'grab':
            if pos == w.gold: gold = True
            changed = True
        elif a == 'climb':
            if pos == w.spawn: return dict(gold=gold, died=False, actions=actions, log=log)
        if changed: plan = []
    return dict(gold=False, died=False, actions=actions, log=log)

def baseline(k, pos, h, gold, arrow, explore_key=None, brave_key=None, shoot_mode='useful',
             never_brave=False, brave_below=None):
    w = k.w
    if pos in k.glitter and not gold: return ['grab'], 'grab'
    if gold and pos == w.spawn: return ['climb'], 'climb'
    dist, prev = dijkstra(w, pos, h, k.safe)
    def best(cells, final=None, face=None):
        # cheapest arrival (cell in cells) with optional facing
        cands = []
        for (c, hh), d in dist.items():
            if c in cells:
                cands.append((d, c, hh))
        return cands
    def go(c, hh, extra):
        return path_actions(prev, (pos, h), (c, hh)) + extra
    reached = {c for (c, _) in dist}
    if not gold:
        g = [c for c in k.glitter if c in reached]
        if g:
            d, c, hh = min(best(g)); return go(c, hh, ['grab']), 'gold'
    if gold:
        d, c, hh = min(best({w.spawn})); return go(c, hh, ['climb']), 'home'
    brave = [c for c in k.frontier if c not in k.safe and c not in k.kw and c not in k.kt]
    least = min([k.risk(c) for c in brave], default=None)
    useful = {c for c in k.frontier if c not in k.no_wumpus and (c in k.no_trap or (c not in k.kt and least is not None and k.risk(c) <= least))}
    def shot_opts(useful):
        opts = []
        for (c, hh), d in dist.items():
            x = c; hit = False
            while True:
                x = (x[0]+DELTA[hh][0], x[1]+DELTA[hh][1])
                if not w.inside(x): break
                if x in useful: hit = True
            if hit: opts.append((d, c, hh))
        return opts
    if shoot_mode.startswith('first') and arrow:
        lim = int(shoot_mode[5:])
        opts = [o for o in shot_opts({c for c in useful if c in k.no_trap}) if o[0] <= lim]
        if opts:
            d, c, hh = min(opts); return go(c, hh, ['shoot']), 'shoot'
    ex = [c for c in k.safe if c not in k.visited and c in reached]
    if ex:
        cands = best(ex)
        if explore_key: d, c, hh = min(cands, key=lambda t: explore_key(k, pos, h, t))
        else: d, c, hh = min(cands)
        return go(c, hh, []), 'explore'
    if shoot_mode == 'safe_only': useful = {c for c in useful if c in k.no_trap}
    if shoot_mode == 'never': useful = set()
    if arrow and useful:
        opts = []
        for (c, hh), d in dist.items():
            # shoot along hh from c
            x = c; hit = False
            while True:
                x = (x[0]+DELTA[hh][0], x[1]+DELTA[hh][1])
                if not w.inside(x): break
                if x in useful: hit = True
            if hit: opts.append((d, c, hh))
        if opts:
            d, c, hh = min(opts); return go(c, hh, ['shoot']), 'shoot'
    if brave and brave_below is not None:
        # Brave only while the least dangerous cave is likely enough to be empty; else climb out.
        never_brave = min(by_danger(k, f, 0)[0] for f in brave) >= brave_below
    if brave and not never_brave:
        opts = []
        for (c, hh), d in dist.items():
            f = (c[0]+DELTA[hh][0], c[1]+DELTA[hh][1])
            if f in brave:
                opts.append(((k.risk(f), k.share.get(f, 0), d) if not brave_key else brave_key(k, f, d), c, hh))
        key, c, hh = min(opts)
        return go(c, hh, ['move']), 'brave'
    d, c, hh = min(best({w.spawn})); return go(c, hh, ['climb']), 'leave'

def run(policy, worlds, verbose=False):
    res = [play(w, policy) for w in worlds]
    solved = [r for r in res if r['gold']]
    m = sum(r['actions'] for r in solved) / max(1, len(solved))
    return len(solved), m, sum(r['died'] for r in res), res

def manhattan(a, b): return abs(a[0] - b[0]) + abs(a[1] - b[1])

def unknown_neighbours(k, c):
    return sum(1 for a in k.w.adj(c) if a not in k.visited and a not in k.safe)

def nearest_other(k, c):
    others = [x for x in k.safe if x not in k.visited and x != c]
    return min([manhattan(c, x) for x in others], default=0)

# The probability that a frontier cave holds a trap or a wumpus, by enumerating the assignments
# of the frontier that explain every breeze and stench (priors: 2.5 traps and 3.5 wumpi in 25).
P_TRAP, P_WUMPUS = 2.5 / 25, 3.5 / 25
def danger(k):
    w = k.w
    front = [c for c in k.frontier if c not in k.safe]
    cons = []
    for c, (st, br) in k.visited.items():
        if st and not k.nowumpus:  # after a shot a stench may be stale: not used
            cons.append(('w', [a for a in w.adj(c) if a not in k.no_wumpus]))
        if br:
            cons.append(('t', [a for a in w.adj(c) if a not in k.no_trap]))
    vt = [c for c in front if c not in k.no_trap]
    vw = [c for c in front if c not in k.no_wumpus]
    total = 0; pd = {c: 0 for c in front}
    for ts in itertools.product([0, 1], repeat=len(vt)):
        T = {c for c, b in zip(vt, ts) if b}
        if not all(any(a in T for a in l) for kind, l in cons if kind == 't'): continue
        pt = 1
        for b in ts: pt *= P_TRAP if b else 1 - P_TRAP
        for ws in itertools.product([0, 1], repeat=len(vw)):
            W = {c for c, b in zip(vw, ws) if b}
            if T & W or not all(any(a in W for a in l) for kind, l in cons if kind == 'w'): continue
            p = pt
            for b in ws: p *= P_WUMPUS if b else 1 - P_WUMPUS
            total += p
            for c in front:
                if c in T or c in W: pd[c] += p
    if total == 0: return {c: k.risk(c) for c in front}
    return {c: v / total for c, v in pd.items()}

_danger_cache = {}
def by_danger(k, f, d):
    key = (k.w.spawn, k.w.gold, frozenset(k.visited.items()), frozenset(k.nowumpus))
    if key not in _danger_cache:
        _danger_cache.clear(); _danger_cache[key] = danger(k)
    return (round(_danger_cache[key][f], 3), d)

def with_keys(**kw): return lambda k, p, h, g, a: baseline(k, p, h, g, a, **kw)

POLICIES = {
    'model of agent.lp': with_keys(),
    'brave: risk, then share + 2 x cost': with_keys(
        brave_key=lambda k, f, d: (k.risk(f), k.share.get(f, 0) + 2 * d)),
    'shoot first when it makes a cave safe': with_keys(shoot_mode='first1'),
    'explore: unknown neighbours first': with_keys(
        explore_key=lambda k, p, h, t: (t[0], -unknown_neighbours(k, t[1]), t)),
    'explore: unknown neighbours last': with_keys(
        explore_key=lambda k, p, h, t: (t[0], unknown_neighbours(k, t[1]), t)),
    'explore: cost + distance home / 2': with_keys(
        explore_key=lambda k, p, h, t: (t[0] + 0.5 * manhattan(t[1], k.w.spawn), t)),
    'explore: one-step look-ahead': with_keys(
        explore_key=lambda k, p, h, t: (t[0] + 0.5 * nearest_other(k, t[1]), t)),
    'brave: by probability of danger': with_keys(brave_key=by_danger),
    'brave only below P(danger) 0.5, else out': with_keys(brave_key=by_danger, brave_below=0.5),
    'never brave: climbs out instead': with_keys(never_brave=True),
    'CHEAT: explore nearest to the gold first': with_keys(
        explore_key=lambda k, p, h, t: (manhattan(t[1], k.w.gold), t[0], t)),
}

if __name__ == '__main__':
    sets = [[World(json.loads(l)) for l in open(f)] for f in sys.argv[1:]]
    for name, policy in POLICIES.items():
        solved = total = 0; per = []
        for worlds in sets:
            n, m, d, _ = run(policy, worlds); per.append(f'{n} solved, {m:.1f}')
            solved += n; total += m * n
        print(f'{name:42s} {solved} solved, mean {total / max(1, solved):.2f} actions  | ' + ' | '.join(per))
