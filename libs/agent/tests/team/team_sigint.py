#!/usr/bin/env python3
"""agent.team_sigint: SIGINT ends each agent of a running team with exit 0 and
`agent NAME stopped`, and its journal is flushed: each one, restarted, still knows the lesson
alice taught it, and the three agree on an allocation again.

usage: team_sigint.py KNOWTEAM LIBTIDYUP EXAMPLE_FOLDER   (examples/teams/tidyup)
"""
import os
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import teamharness as th  # noqa: E402

LESSONS = {"alpha": "belongs(cup1, kitchen).", "beta": "belongs(cup2, hall).",
           "gamma": "belongs(book1, office)."}


def taught(team, name):
    return (team.agents[name].state or {}).get("taught", 0)


def scenario(team):
    names = list(th.ROBOTS)
    team.start_all()
    team.wait_allocation("allocation of three", names)

    for n in names:
        team.teach(n, LESSONS[n])
    team.wait_for("every agent to report its lesson", lambda: all(taught(team, n) >= 1 for n in names))

    # One after the other: each ends on SIGINT with exit 0 and says so.
    for n in names:
        team.interrupt(n)

    # Restarted on the same configurations and journals: each knows its lesson again.
    team.start_all(fresh=False)
    for n in names:
        line = team.agents[n].announced
        if "; 0 taught informs in force" in line:
            raise th.TestFailure(f"{n} restarted without its taught inform: {line}")
    team.wait_allocation("allocation of three after the restart", names,
                         extra=lambda n, s: s.get("taught", 0) >= 1)
    for n in names:
        team.knows(n, LESSONS[n])

    for n in names:
        team.interrupt(n)


if __name__ == "__main__":
    sys.exit(th.main(scenario))
