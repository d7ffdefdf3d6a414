# The ASP knowledge base as a solver (thesis ch. 7): knowteam::solvers_asp, built up in the next commits.
