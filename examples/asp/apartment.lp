% The apartment with the fewest dark rooms (thesis Listing 4.9): a1 and a3 are both optimal.
{apartment(a1); apartment(a2); apartment(a3)} = 1.
room(r1;r2;r3;r4;r5;r6;r7).

contains(a1,r1).
contains(a1,r2).
contains(a2,r3).
contains(a2,r4).
contains(a2,r5).
contains(a3,r6).
contains(a3,r7).

is(r1,dark).
is(r3,dark).
is(r5,dark).
is(r7,dark).

darkness(X,Z) :- #count{ Y : contains(X,Y), is(Y,dark) } = Z;
  apartment(X).

#minimize{ Z@2, X : darkness(X,Z), apartment(X) }.

#show apartment/1.
