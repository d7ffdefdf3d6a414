% The tidy-up team's knowledge: the flat, the things in it, and when a thing is misplaced.
% People teach the rest at run time (knowteam teach ... inform 'belongs(cup1, kitchen).').
room(kitchen; hall; bedroom; office).
thing(cup1; cup2; book1).

% From the world model (worldModel.nodes in each agent's configuration):
#external seen(T, R) : thing(T), room(R).      % a patrolling robot saw T in room R, lately
#external delivered(T) : thing(T).             % this robot carried T where it belongs
#external wanted(T, R) : thing(T), room(R).    % a Command: carry T to R

% Where a thing is: seen there, or told so (at/2, taught).
at(T, R) :- seen(T, R).
belongs(T, R) :- wanted(T, R).
misplaced(T) :- at(T, R), belongs(T, P), R != P, not delivered(T).
% Where a misplaced thing goes (read by the plugin's Carry behaviour).
destination(T, P) :- misplaced(T), belongs(T, P).
