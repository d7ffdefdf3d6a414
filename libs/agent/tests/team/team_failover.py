#!/usr/bin/env python3
"""agent.team_failover: three agents as three processes over tcp agree on an allocation; the
Carry holder, killed with SIGKILL, is noticed and its task re-allocated; restarted with the same
configuration, it rejoins with the lesson it was taught before (from its journal).

usage: team_failover.py KNOWTEAM LIBTIDYUP EXAMPLE_FOLDER   (examples/teams/tidyup)
"""
import os
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import teamharness as th  # noqa: E402

LESSON = "belongs(cup1, kitchen)."


def scenario(team):
    names = list(th.ROBOTS)
    team.start_all()

    # Allocation: a team of three, one armed Carry holder, two patrollers; every report agrees.
    allocation = team.wait_allocation("allocation of three", names)
    victim = next(n for n, t in allocation.items() if t == "Carry")

    # The victim learns something from alice (the real CLI), and it is in its knowledge base.
    team.teach(victim, LESSON)
    team.wait_for(f"{victim} to report the lesson",
                  lambda: (team.agents[victim].state or {}).get("taught", 0) >= 1)

    # SIGKILL: the others notice (a team of two) and the other armed robot takes Carry.
    team.kill(victim)
    survivors = [n for n in names if n != victim]
    allocation = team.wait_allocation(f"re-allocation without {victim}", survivors)
    heir = next(n for n, t in allocation.items() if t == "Carry")
    if heir == victim or not th.ROBOTS[heir]:
        raise th.TestFailure(f"Carry went to {heir}")

    # Restarted, it rejoins with its lesson from the journal, and the team agrees again.
    team.restart(victim)
    team.wait_allocation(f"allocation of three after {victim} rejoined", names,
                         extra=lambda n, s: n != victim or s.get("taught", 0) >= 1)
    # The lesson is the one it was taught.
    team.knows(victim, LESSON)

    # Everyone stops cleanly.
    for n in names:
        team.interrupt(n)


if __name__ == "__main__":
    sys.exit(th.main(scenario))
