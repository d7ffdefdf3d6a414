% A deliberately broken program: the CLI must report file, line and clingo's message.
fine(1).
broken(X :- fine(X).
