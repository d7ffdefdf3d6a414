% Three-colouring of a small graph: the first program `make demo` solves.
node(1..4).
edge(1,2). edge(2,3). edge(3,4). edge(4,1). edge(1,3).
colour(red; green; blue).

1 { assign(N, C) : colour(C) } 1 :- node(N).
:- edge(N, M), assign(N, C), assign(M, C).

#show assign/2.
