# The tidy-up team: three robots on this machine (docs/formats/team-launch.md).
#   knowteam launch examples/teams/tidyup/team.yaml
team: tidyup
agents:
  - {name: alpha, config: alpha.yaml, respawn: true}
  - {name: beta, config: beta.yaml, respawn: true}
  - {name: gamma, config: gamma.yaml, respawn: true}
