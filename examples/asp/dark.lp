% Classical negation (thesis Listing 4.6): r1 has no window, so it is dark, but -is(r1,dark)
% says it is not; the program has no answer set.
room(r1).
window(w1).
-is(r1,dark).
is(X,dark) :- room(X), not contains(X,Y), window(Y).
