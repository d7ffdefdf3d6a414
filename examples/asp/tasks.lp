% Task assignment example of the thesis (Listing 7.1): three tasks, three service robots.
#program tasks.
task(t1).
type(t1, search).
task(t2).
type(t2, transport).
task(t3).
can(X, move) :- can(X, transport).
-can(X, transport) :- -can(X, move).

#program robots.
robot(sr1).
can(sr1, move).
robot(sr2).
can(sr2, transport).
robot(sr3).
-can(sr3, move).

#program query.
{ assign(X,R) : robot(R) } = 1 :- task(X).
{ assign(X,R) : task(X) } = 1 :- robot(R).
:- assign(X,R), type(X, transport), -can(R, transport).
:- assign(X,R), type(X, search), -can(R, move).
