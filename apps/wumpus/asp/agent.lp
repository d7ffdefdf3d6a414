% The Wumpus agent's knowledge base (thesis §12.1): the only decision maker. Everything the agent
% perceives, or hears from teammates, is an external; every action is deduced here and read back
% as do/1. Section world(n) is grounded once per agent for an n x n world.
#program world(n).

dim(0..n-1).
cell(X,Y) :- dim(X), dim(Y).
dir(up). dir(right). dir(down). dir(left).
dindex(up,0). dindex(right,1). dindex(down,2). dindex(left,3).
delta(up,0,1). delta(right,1,0). delta(down,0,-1). delta(left,-1,0).
turn(up,turn_left,left). turn(left,turn_left,down). turn(down,turn_left,right). turn(right,turn_left,up).
turn(D1,turn_right,D2) :- turn(D2,turn_left,D1).
fwd(X,Y,D,X+DX,Y+DY) :- cell(X,Y), delta(D,DX,DY), cell(X+DX,Y+DY).
adj(X,Y,X2,Y2) :- fwd(X,Y,_,X2,Y2).
ahead(X,Y,D,X2,Y2) :- fwd(X,Y,D,X2,Y2).
ahead(X,Y,D,X3,Y3) :- ahead(X,Y,D,X2,Y2), fwd(X2,Y2,D,X3,Y3).
% A shortest way visits no cave twice.
step(0..n*n).

% --- what the agent knows: perceptions (own and shared) and its own state -------------------
#external visited(X,Y) : cell(X,Y).   % someone stood here alive: no trap, no living wumpus
#external stench(X,Y) : cell(X,Y).    % the latest perception in a visited cave
#external breeze(X,Y) : cell(X,Y).
#external glitter(X,Y) : cell(X,Y).   % the gold is here
#external nowumpus(X,Y) : cell(X,Y).  % an arrow flew through: no living wumpus here
#external deadly(X,Y) : cell(X,Y).    % an agent died here
#external at(X,Y,D) : cell(X,Y), dir(D).
#external home(X,Y) : cell(X,Y).      % the agent's own ladder
#external has_gold.
#external has_arrow.

% --- inference: safe caves, possible and known wumpi and traps ------------------------------
no_wumpus(X,Y) :- visited(X,Y).
no_wumpus(X,Y) :- nowumpus(X,Y).
no_wumpus(X2,Y2) :- visited(X,Y), not stench(X,Y), adj(X,Y,X2,Y2).
no_trap(X,Y) :- visited(X,Y).
no_trap(X2,Y2) :- visited(X,Y), not breeze(X,Y), adj(X,Y,X2,Y2).
safe(X,Y) :- no_wumpus(X,Y), no_trap(X,Y).
possible_wumpus(X,Y) :- cell(X,Y), not no_wumpus(X,Y).
possible_trap(X,Y) :- cell(X,Y), not no_trap(X,Y).

wumpus_suspect(X,Y,X2,Y2) :- visited(X,Y), stench(X,Y), adj(X,Y,X2,Y2), possible_wumpus(X2,Y2).
known_wumpus(X2,Y2) :- wumpus_suspect(X,Y,X2,Y2), #count{ X3,Y3 : wumpus_suspect(X,Y,X3,Y3) } = 1.
known_wumpus(X,Y) :- deadly(X,Y), no_trap(X,Y), not nowumpus(X,Y).
trap_suspect(X,Y,X2,Y2) :- visited(X,Y), breeze(X,Y), adj(X,Y,X2,Y2), possible_trap(X2,Y2).
known_trap(X2,Y2) :- trap_suspect(X,Y,X2,Y2), #count{ X3,Y3 : trap_suspect(X,Y,X3,Y3) } = 1.
known_trap(X,Y) :- deadly(X,Y), no_wumpus(X,Y), not nowumpus(X,Y).
frontier(X,Y) :- cell(X,Y), not visited(X,Y), adj(X,Y,X2,Y2), visited(X2,Y2).

% --- where the agent can go safely: breadth-first over the caves known to be safe -----------
here(X,Y) :- at(X,Y,_).
heading(D) :- at(_,_,D).
reach(X,Y,0) :- here(X,Y).
reach(X2,Y2,K+1) :- reach(X,Y,K), adj(X,Y,X2,Y2), safe(X2,Y2), step(K+1), not seen(X2,Y2,K).
seen(X,Y,K) :- reach(X,Y,K).
seen(X,Y,K+1) :- seen(X,Y,K), step(K+1).
reached(X,Y) :- reach(X,Y,_).

% --- goals, in order: gold, home with gold, explore, shoot, brave move, leave without gold ---
% cand(Mode, X, Y, Final, Facing): go to (X,Y), face Facing (any: as you arrive), do Final.
can_grab :- here(X,Y), glitter(X,Y), not has_gold.
can_climb :- here(X,Y), home(X,Y), has_gold.
immediate :- can_grab.
immediate :- can_climb.

cand(gold,X,Y,grab,any) :- glitter(X,Y), not has_gold, reached(X,Y).
cand(home,X,Y,climb,any) :- home(X,Y), has_gold, reached(X,Y).
cand(explore,X,Y,none,any) :- safe(X,Y), not visited(X,Y), reached(X,Y), not has_gold.
% A shot is worth its actions when it can make a cave safe (one without a trap), or when it
% lowers the risk of a cave among the least risky ones for a brave move.
useful_shot(X,Y) :- frontier(X,Y), possible_wumpus(X,Y), no_trap(X,Y).
useful_shot(X,Y) :- frontier(X,Y), possible_wumpus(X,Y), not known_trap(X,Y), risk(X,Y,R),
                    least_risk(L), R <= L.
brave_risk(R) :- brave_ok(X,Y), risk(X,Y,R).
least_risk(R) :- brave_risk(R), not brave_risk(R2) : brave_risk(R2), R2 < R.
cand(shoot,X,Y,shoot,D) :- has_arrow, not has_gold, reached(X,Y), dir(D),
                           ahead(X,Y,D,X2,Y2), useful_shot(X2,Y2).
brave_ok(X,Y) :- frontier(X,Y), not safe(X,Y), not known_wumpus(X,Y), not known_trap(X,Y), not deadly(X,Y).
% A brave move: stand next to the unsafe cave, face it, move in.
cand(brave,X,Y,move,D) :- not has_gold, reached(X,Y), fwd(X,Y,D,X2,Y2), brave_ok(X2,Y2).
cand(leave,X,Y,climb,any) :- home(X,Y), reached(X,Y).

rank(gold,1). rank(home,2). rank(explore,3). rank(shoot,4). rank(brave,5). rank(leave,6).
open(R) :- cand(M,_,_,_,_), rank(M,R).
mode(M) :- rank(M,R), open(R), not open(R2) : rank(_,R2), R2 < R.

% One target, chosen by optimisation: least risk, then fewest actions, then a fixed order.
{ target(X,Y,F,D) : cand(M,X,Y,F,D) } = 1 :- mode(M), not immediate.
% The risk of a cave (in 60ths): for each kind of danger, the shares it has among the suspects of
% the visited caves that perceive it, added up (a breeze with two suspect caves gives each 30).
suspects(X,Y,trap,S) :- visited(X,Y), breeze(X,Y), S = #count{ X2,Y2 : trap_suspect(X,Y,X2,Y2) }, S > 0.
suspects(X,Y,wumpus,S) :- visited(X,Y), stench(X,Y), S = #count{ X2,Y2 : wumpus_suspect(X,Y,X2,Y2) }, S > 0.
share(X2,Y2,trap,X,Y,60/S) :- suspects(X,Y,trap,S), trap_suspect(X,Y,X2,Y2).
share(X2,Y2,wumpus,X,Y,60/S) :- suspects(X,Y,wumpus,S), wumpus_suspect(X,Y,X2,Y2).
risk(X,Y,R) :- cell(X,Y), R = #count{ trap : possible_trap(X,Y); wumpus : possible_wumpus(X,Y) }.
#minimize { R@4 : target(X,Y,move,D), fwd(X,Y,D,X2,Y2), risk(X2,Y2,R) }.
#minimize { R@3,T,X3,Y3 : target(X,Y,move,D), fwd(X,Y,D,X2,Y2), share(X2,Y2,T,X3,Y3,R) }.
% Every action costs one (thesis Fig. 12.3), turns included: a step costs one, a bend of the way
% one more (a reversal two), and so does facing the target's direction.
#minimize { K@2,steps : target(X,Y,_,_), reach(X,Y,K) }.
#minimize { C@2,bend,K : bend(K,C) }.
#minimize { C@2,face : target(X,Y,_,D), D != any, lastdir(D2), turns(D2,D,C) }.
#minimize { (X*n+Y)*5+I@1 : target(X,Y,_,D), dindex(D,I) }.
dindex(any,4).

% The shortest way to it, traced back from the target: one cave per step, bending as little as
% possible. The agent follows it until it learns something new.
on(X,Y,K) :- target(X,Y,_,_), reach(X,Y,K).
on(X,Y,K) :- on(X2,Y2,K+1), adj(X,Y,X2,Y2), reach(X,Y,K).
way(X,Y,K) :- target(X,Y,_,_), reach(X,Y,K), K > 0.
{ way(X,Y,K) : on(X,Y,K), adj(X,Y,X2,Y2) } = 1 :- way(X2,Y2,K+1), K > 0.
wdir(0,D) :- heading(D).
wdir(1,D) :- here(X,Y), way(X2,Y2,1), fwd(X,Y,D,X2,Y2).
wdir(K+1,D) :- way(X,Y,K), way(X2,Y2,K+1), fwd(X,Y,D,X2,Y2).
turns(D,D,0) :- dir(D).
turns(D,D2,1) :- turn(D,_,D2).
turns(D,D2,2) :- dir(D), dir(D2), D != D2, not turn(D,turn_left,D2), not turn(D,turn_right,D2).
bend(K,C) :- wdir(K,D), wdir(K+1,D2), turns(D,D2,C), C > 0.
lastwdir(K) :- wdir(K,_), not wdir(K+1,_) : step(K+1).
lastdir(D) :- wdir(K,D), lastwdir(K).
% Among equally good ways the one whose earliest caves come first: the optimum is unique, so an
% agent that has solved before (clingo keeps what it learned) plans exactly as a fresh one.
#minimize { X*n+Y@-K,K : way(X,Y,K) }.
straight :- wdir(1,D), heading(D).
lefty :- wdir(1,D), heading(H), turn(H,turn_left,D).
going :- wdir(1,_).

arrived :- target(X,Y,_,_), here(X,Y).
facing :- arrived, target(_,_,_,any).
facing :- arrived, target(_,_,_,D), heading(D).

do(grab) :- can_grab.
do(climb) :- can_climb.
do(F) :- target(_,_,F,_), arrived, facing, F != none.
do(turn_left) :- arrived, not facing, target(_,_,_,D), heading(H), turn(H,turn_left,D).
do(turn_right) :- arrived, not facing, target(_,_,_,D), heading(H), not turn(H,turn_left,D).
do(move) :- not immediate, not arrived, straight.
do(turn_left) :- not immediate, not arrived, not straight, lefty.
do(turn_right) :- not immediate, not arrived, not straight, not lefty, going.

#show do/1.
#show mode/1.
#show target/4.
#show way/3.
#show safe/2.
#show known_wumpus/2.
#show known_trap/2.
